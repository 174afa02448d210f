// The `mapray` command: render, compare, sweep, bench, report.
// Exit codes: 0 success, 1 runtime failure, 2 usage or scene error.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "renderer/bench.h"
#include "renderer/compare.h"
#include "renderer/core/errors.h"
#include "renderer/core/image.h"
#include "renderer/core/warnings.h"
#include "renderer/frame.h"
#include "renderer/heatmap.h"
#include "renderer/homework.h"
#include "renderer/progress.h"
#include "renderer/render.h"
#include "renderer/scene/scene_loader.h"
#include "renderer/sweep.h"

// Where `mapray bench` finds its default scene: the source tree's scenes/ (set by CMake), so
// the default does not depend on the folder the command is run from.
#ifndef MAPRAY_SCENES_DIR
#define MAPRAY_SCENES_DIR "scenes"
#endif

namespace {

using namespace mapray;

// Options every subcommand takes.
struct CommonOptions {
  std::vector<std::string> sets;
  int threads = 0;
  bool quiet = false;
  bool progress = false;

  void add_to(CLI::App& command) {
    command.add_option("--set", sets, "Override a scene value: PATH=VALUE (TOML), repeatable")
        ->type_name("PATH=VALUE");
    command.add_option("--threads", threads, "Worker threads (0: all cores)")
        ->check(CLI::Range(0, 1024));
    command.add_flag("--quiet,-q", quiet, "No progress bar and no summary line");
    command.add_flag("--progress", progress,
                     "Show the progress bar even when stderr is not a terminal");
  }

  std::vector<Override> overrides() const {
    std::vector<Override> out;
    for (const auto& s : sets) out.push_back(parse_override(s));
    return out;
  }

  RenderOptions render_options(const std::string& label) const {
    RenderOptions options;
    options.threads = threads;
    options.progress = !quiet && (progress || stderr_is_terminal());
    options.progress_label = label;
    return options;
  }
};

std::string megabytes(uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  return text;
}

int run_render(const std::string& scene_path, std::string output, std::optional<int> spp,
               const std::string& lod_png, const CommonOptions& common) {
  if (output.empty()) output = std::filesystem::path(scene_path).stem().string() + ".exr";
  if (!is_supported_output(output))
    throw UsageError("-o " + output + ": the output must end in .exr or .png");
  if (!lod_png.empty() && std::filesystem::path(lod_png).extension() != ".png")
    throw UsageError("--lod-png " + lod_png + ": the file must end in .png");
  std::vector<Override> overrides = common.overrides();
  if (spp) overrides.push_back({"render.spp", std::to_string(*spp)});
  SceneDesc scene = load_scene(scene_path, overrides);
  RenderResult result = render_scene(scene, common.render_options("render"));
  // Created only now, so a scene error leaves nothing behind.
  std::filesystem::path parent = std::filesystem::path(output).parent_path();
  std::error_code ignored;
  if (!parent.empty()) std::filesystem::create_directories(parent, ignored);
  write_image(result.film, output);
  if (!lod_png.empty()) write_heatmap(result.film.select({"lod"}), lod_png);
  if (!common.quiet) {
    double rays_per_s = result.render_s > 0 ? result.total_rays() / result.render_s : 0.0;
    std::printf(
        "%s: %dx%d, %d spp, render %.2f s (build %.2f s), %.2f Mrays/s, peak memory %s, "
        "structures %s\n",
        output.c_str(), scene.render.width, scene.render.height, scene.render.spp, result.render_s,
        result.build_s, rays_per_s * 1e-6, megabytes(result.peak_rss_bytes).c_str(),
        megabytes(result.total_memory_bytes()).c_str());
  }
  return 0;
}

}  // namespace

// Prints the warnings the command's builds reported (scene problems that make a technique
// wrong somewhere), whether it succeeded or not.
struct WarningPrinter {
  ~WarningPrinter() {
    for (const std::string& warning : take_warnings())
      std::fprintf(stderr, "warning: %s\n", warning.c_str());
  }
};

int main(int argc, char** argv) {
  CLI::App app{"mapray: texture-mapping approximations rendered beside their ground truth"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "mapray 0.1");

  CommonOptions common;
  std::string scene_path, output, lod_png;
  std::optional<int> spp, reference_spp;
  std::vector<std::string> varies;
  std::string region;
  std::optional<std::string> only;
  int repeats = 3;
  int sweep_repeats = 1;
  bool thread_scaling = false;

  CLI::App* render = app.add_subcommand("render", "Render a scene file to .exr or .png");
  render->add_option("scene", scene_path, "Scene file (.toml)")->required();
  render->add_option("-o,--output", output, "Output image (.exr keeps AOVs; .png is sRGB)");
  render->add_option("--spp", spp, "Samples per pixel (overrides render.spp)")
      ->check(CLI::Range(1, kMaxSpp));
  render->add_option("--lod-png", lod_png, "Also write the mip level AOV in false colour");
  common.add_to(*render);

  CLI::App* compare = app.add_subcommand(
      "compare", "Render the scene and its reference; write images, error heatmap and report");
  compare->add_option("scene", scene_path, "Scene file (.toml)")->required();
  compare->add_option("-o,--output", output, "Output folder")->required();
  compare->add_option("--reference-spp", reference_spp, "Samples per pixel of the reference")
      ->check(CLI::Range(1, kMaxSpp));
  compare->add_option("--region", region, "Measure metrics over pixels X0,Y0,X1,Y1 only");
  compare->add_option("--only", only,
                      "Swap only this approximation for its reference (e.g. lights.spot.shadow)");
  common.add_to(*compare);

  CLI::App* sweep = app.add_subcommand(
      "sweep", "Render every combination of varied settings against one reference");
  sweep->add_option("scene", scene_path, "Scene file (.toml)")->required();
  sweep->add_option("--vary", varies, "PATH=V1,V2,... (repeatable; cartesian product)")
      ->required()
      ->type_name("PATH=VALUES");
  sweep->add_option("-o,--output", output, "Output folder")->required();
  sweep->add_option("--reference-spp", reference_spp, "Samples per pixel of the reference")
      ->check(CLI::Range(1, kMaxSpp));
  sweep->add_option("--region", region, "Measure metrics over pixels X0,Y0,X1,Y1 only");
  sweep->add_option("--only", only,
                    "Swap only this approximation for its reference (e.g. lights.spot.shadow)");
  sweep
      ->add_option("--repeats", sweep_repeats,
                   "Time each configuration as the best of N renders (default 1)")
      ->check(CLI::Range(1, 100));
  common.add_to(*sweep);

  CLI::App* bench = app.add_subcommand(
      "bench", "Measure the renderer against raw Embree traversal of the same rays");
  const std::string default_bench_scene = std::string(MAPRAY_SCENES_DIR) + "/bench/cornell.toml";
  scene_path = default_bench_scene;
  bench->add_option("scene", scene_path, "Scene file (default: " + default_bench_scene + ")");
  bench->add_option("-o,--output", output, "Output folder")->required();
  bench->add_option("--repeats", repeats, "Best of N timings")->check(CLI::Range(1, 100));
  bench->add_flag("--thread-scaling", thread_scaling, "Also time 1..N threads");
  common.add_to(*bench);

  CLI::App* report = app.add_subcommand("report", "Measured reports over sets of scenes");
  report->require_subcommand(1);
  CLI::App* homework = report->add_subcommand(
      "homework", "The lecture's shadow-technique table, each cell measured against exact rays");
  std::string homework_scenes = "scenes/shadows/homework";
  homework->add_option("--scenes", homework_scenes,
                       "Folder of the homework scenes (default: scenes/shadows/homework)");
  homework->add_option("-o,--output", output, "Output folder")->required();
  common.add_to(*homework);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  const WarningPrinter warning_printer;
  try {
    if (*render) return run_render(scene_path, output, spp, lod_png, common);
    if (*compare) {
      CompareOptions options;
      options.out_dir = output;
      options.reference_spp = reference_spp;
      if (!region.empty()) options.region = parse_region(region);
      options.only = only;
      options.render = common.render_options("compare");
      CompareResult result = run_compare(scene_path, common.overrides(), options);
      if (!common.quiet) {
        const ImageMetrics& m = result.comparison.image;
        std::printf(
            "compare: rmse %.6g, psnr %.2f dB, ssim %.4f, approx %.2f s, reference "
            "%.2f s -> %s\n",
            m.rmse, m.psnr_db, m.ssim, result.approx_s, result.reference_s,
            result.report_html_path.c_str());
      }
      return 0;
    }
    if (*sweep) {
      std::vector<Vary> parsed;
      for (const auto& v : varies) parsed.push_back(parse_vary(v));
      SweepOptions options;
      options.out_dir = output;
      options.reference_spp = reference_spp;
      if (!region.empty()) options.region = parse_region(region);
      options.repeats = sweep_repeats;
      options.only = only;
      options.render = common.render_options("sweep");
      if (!common.quiet) options.log = &std::cout;
      SweepResult result = run_sweep(scene_path, common.overrides(), parsed, options);
      if (!common.quiet)
        std::printf("sweep: %d configurations -> %s, %s\n", result.configurations,
                    result.csv_path.c_str(), result.plot_path.c_str());
      return 0;
    }
    if (*homework) {
      HomeworkOptions options;
      options.scenes_dir = homework_scenes;
      options.out_dir = output;
      options.threads = resolve_threads(common.render_options("homework").threads);
      const std::string table = run_homework(options);
      if (!common.quiet) std::printf("%s-> %s/homework.md\n", table.c_str(), output.c_str());
      return 0;
    }
    if (*bench) {
      BenchOptions options;
      options.out_dir = output;
      options.render = common.render_options("bench");
      options.repeats = repeats;
      options.thread_scaling = thread_scaling;
      std::string summary = run_bench(scene_path, common.overrides(), options);
      if (!common.quiet) std::printf("%s\n", summary.c_str());
      return 0;
    }
  } catch (const SceneError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "mapray: error: %s\n", e.what());
    return 2;
  } catch (const IoError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mapray: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
