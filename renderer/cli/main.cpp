// The `mapray` command: render, compare, sweep, bench, report.
// Exit codes: 0 success, 1 runtime failure, 2 usage or scene error.
#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "renderer/commands/bake.h"
#include "renderer/commands/bench.h"
#include "renderer/cluster/slurm_job.h"
#include "renderer/commands/compare.h"
#include "renderer/core/errors.h"
#include "renderer/core/image.h"
#include "renderer/core/image_file_module.h"
#include "renderer/core/temporary_file.h"
#include "renderer/core/text.h"
#include "renderer/core/warnings.h"
#include "renderer/integrator/frame.h"
#include "renderer/commands/frames.h"
#include "renderer/analysis/heatmap.h"
#include "renderer/commands/homework.h"
#include "renderer/commands/memory_budget.h"
#include "renderer/parts/part_file.h"
#include "renderer/parts/render_unit.h"
#include "renderer/commands/progress.h"
#include "renderer/commands/render.h"
#include "renderer/scene/scene_loader.h"
#include "renderer/scene/toml_reader.h"
#include "renderer/commands/sweep.h"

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
  std::string max_memory;  // empty: default_memory_budget()

  void add_to(CLI::App& command) {
    command
        .add_option("--max-memory", max_memory,
                    "Refuse a render estimated to hold more memory (e.g. 8G, 512M; default: "
                    "half of the physical memory)")
        ->type_name("SIZE");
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
    options.max_memory_bytes =
        max_memory.empty() ? default_memory_budget() : parse_byte_size(max_memory, "--max-memory");
    return options;
  }
};

std::string megabytes(uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  return text;
}

// Whether two paths name the same file (through "..", "." and links to folders).
bool same_file_path(const std::string& a, const std::string& b) {
  const auto resolved = [](const std::string& path) {
    std::error_code error;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, error);
    return error ? std::filesystem::absolute(path).lexically_normal() : canonical;
  };
  return resolved(a) == resolved(b);
}

// The folder an output goes in, made with its parents when missing. Throws IoError.
void create_parent_folder(const std::string& output) {
  const std::filesystem::path parent = std::filesystem::path(output).parent_path();
  if (!parent.empty()) create_output_folder(parent.string());
}

// A render of one unit (--tile, --samples): its part, for `mapray merge`.
int run_render_unit(const std::string& scene_path, const std::string& output,
                    const std::vector<Override>& overrides, const RenderUnit& unit,
                    const CommonOptions& common) {
  if (std::filesystem::path(output).extension() != ".exr")
    throw UsageError("-o " + output + ": a part of a render (--tile, --samples) is an .exr file");
  const SceneDesc scene = load_scene(scene_path, overrides);
  check_render_unit(unit, scene.render.height, scene.render.spp);
  RenderOptions options = common.render_options("render " + unit_name(unit));
  options.unit = unit;
  const RenderResult result = render_scene(scene, options);
  create_parent_folder(output);
  write_part(render_part_header("render", scene, "", result, unit), result, output);
  if (!common.quiet)
    std::printf("%s: %s of %dx%d, render %.2f s (build %.2f s)\n", output.c_str(),
                unit_name(unit).c_str(), scene.render.width, scene.render.height, result.render_s,
                result.build_s);
  return 0;
}

// part: the unit of a part (--tile, --samples, even tile 0/1), or nothing for a whole render.
int run_render(const std::string& scene_path, std::string output, std::optional<int> spp,
               const std::string& lod_png, const std::optional<RenderUnit>& part,
               const CommonOptions& common) {
  if (output.empty()) output = std::filesystem::path(scene_path).stem().string() + ".exr";
  if (part) {
    const RenderUnit& unit = *part;
    if (!lod_png.empty())
      throw UsageError("--lod-png takes a whole render, not a --tile or --samples part");
    std::vector<Override> overrides = common.overrides();
    if (spp) overrides.push_back({"render.spp", std::to_string(*spp)});
    return run_render_unit(scene_path, output, overrides, unit, common);
  }
  if (!is_supported_output(output))
    throw UsageError("-o " + output + ": the output must end in .exr or .png");
  if (!lod_png.empty() && std::filesystem::path(lod_png).extension() != ".png")
    throw UsageError("--lod-png " + lod_png + ": the file must end in .png");
  std::vector<Override> overrides = common.overrides();
  if (spp) overrides.push_back({"render.spp", std::to_string(*spp)});
  if (!lod_png.empty() && same_file_path(output, lod_png))
    throw UsageError("--lod-png " + lod_png + " is the -o image; give it another name");
  SceneDesc scene = load_scene(scene_path, overrides);
  image_file::module();  // writes the image: found missing before the render, not after it
  RenderResult result = render_scene(scene, common.render_options("render"));
  // Folders are made only now, so a scene error leaves nothing behind; the image and its LOD
  // heatmap appear together or not at all.
  OutputGroup outputs;
  create_parent_folder(output);
  write_image(result.film, outputs.add(output));
  if (!lod_png.empty()) {
    create_parent_folder(lod_png);
    write_heatmap(result.film.select({"lod"}), outputs.add(lod_png));
  }
  outputs.commit();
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

// Prints the warnings the command's builds reported (scene problems that make a technique
// wrong somewhere), whether it succeeded or not.
struct WarningPrinter {
  ~WarningPrinter() {
    for (const std::string& warning : take_warnings())
      std::fprintf(stderr, "warning: %s\n", printable(warning).c_str());
  }
};

// Every option of every subcommand, filled by CLI11.
struct Arguments {
  CommonOptions common;
  std::string scene_path, output, lod_png;
  std::optional<int> spp, reference_spp;
  std::vector<std::string> varies;
  std::string region;
  std::optional<std::string> only;
  int repeats = 5;
  int sweep_repeats = 1;
  bool thread_scaling = false;
  bool error_sources = false;
  bool reference_row = false;
  std::string frames, rebake;  // rebake empty: "partial"
  bool frame_reference = false;
  std::string homework_scenes = std::string(MAPRAY_SCENES_DIR) + "/shadows/homework";
  std::string tile, samples;       // render --tile I/N, --samples A:B
  int tiles = 0;                   // render --slurm --tiles N
  std::string unit;                // sweep --unit K or A:B
  int units_per_task = 1;          // sweep --slurm --units-per-task P
  std::string merge_dir;           // sweep --merge DIR
  std::string reference_tile;      // compare --reference-tile I/N
  bool compare_merge = false;      // compare --merge
  std::vector<std::string> parts;  // merge PARTS...
  bool slurm = false;
  SlurmOptions slurm_options;
};

// The options every command that can go to Slurm takes.
void add_slurm_options(CLI::App& command, Arguments& a) {
  command.add_flag("--slurm", a.slurm,
                   "Run the units as a Slurm job array, merged by a dependent job; prints the job "
                   "ids");
  command.add_flag("--dry-run", a.slurm_options.dry_run,
                   "With --slurm, write the job scripts but submit nothing");
  command.add_option("--partition", a.slurm_options.partition, "With --slurm, the partition");
  command.add_option("--time", a.slurm_options.time,
                     "With --slurm, each task's time limit (as sbatch --time takes it)");
  command
      .add_option("--cpus-per-task", a.slurm_options.cpus_per_task,
                  "With --slurm, the cores of each task (and its --threads; default 1)")
      ->check(CLI::Range(1, 1024));
}

struct Commands {
  CLI::App *render, *compare, *sweep, *merge, *bench, *homework, *bake;
};

Commands add_commands(CLI::App& app, Arguments& a) {
  Commands c;
  c.render = app.add_subcommand("render", "Render a scene file to .exr or .png");
  c.render->add_option("scene", a.scene_path, "Scene file (.toml)")->required();
  c.render->add_option("-o,--output", a.output, "Output image (.exr keeps AOVs; .png is sRGB)");
  c.render->add_option("--spp", a.spp, "Samples per pixel (overrides render.spp)")
      ->check(CLI::Range(1, kMaxSpp));
  c.render->add_option("--lod-png", a.lod_png, "Also write the mip level AOV in false colour");
  c.render->add_option("--frames", a.frames,
                       "Render a sequence: FILE has a frame per line, PATH=VALUE edits separated "
                       "by ';'; -o is then a folder (frame_NNNN.exr and frames.json)");
  c.render
      ->add_option("--rebake", a.rebake,
                   "With --frames, what a light map re-bakes when only lights change: partial "
                   "(the luxels they reach; default), full, or none (stale maps)")
      ->check(CLI::IsMember({"partial", "full", "none"}));
  c.render->add_flag("--frame-reference", a.frame_reference,
                     "With --frames, also render each frame's reference and report its error");
  c.render
      ->add_option("--tile", a.tile,
                   "Render band I of N of the film's rows (whole 16-row tiles) as a part for "
                   "`mapray merge`")
      ->type_name("I/N");
  c.render
      ->add_option("--samples", a.samples,
                   "Render samples A..B-1 of every pixel as a part of their sums for `mapray "
                   "merge` (A, B multiples of 16, or B the spp)")
      ->type_name("A:B");
  c.render->add_option("--tiles", a.tiles, "With --slurm, split the film into N bands, a task each")
      ->check(CLI::Range(1, 100000));
  add_slurm_options(*c.render, a);
  a.common.add_to(*c.render);

  c.compare = app.add_subcommand(
      "compare", "Render the scene and its reference; write images, error heatmap and report");
  c.sweep = app.add_subcommand("sweep",
                               "Render every combination of varied settings against one reference");
  for (CLI::App* command : {c.compare, c.sweep}) {
    if (command == c.sweep) {
      // Not required by CLI11: `sweep --merge DIR` takes neither (run_sweep_command checks).
      command->add_option("scene", a.scene_path, "Scene file (.toml)");
      command->add_option("--vary", a.varies, "PATH=V1,V2,... (repeatable; cartesian product)")
          ->type_name("PATH=VALUES");
      command->add_option("-o,--output", a.output, "Output folder");
    } else {
      command->add_option("scene", a.scene_path, "Scene file (.toml)")->required();
      command->add_option("-o,--output", a.output, "Output folder")->required();
    }
    command->add_option("--reference-spp", a.reference_spp, "Samples per pixel of the reference")
        ->check(CLI::Range(1, kMaxSpp));
    command->add_option("--region", a.region, "Measure metrics over pixels X0,Y0,X1,Y1 only");
    command->add_option("--only", a.only,
                        "Swap only this approximation for its reference (e.g. lights.spot.shadow)");
  }
  c.compare
      ->add_option("--reference-tile", a.reference_tile,
                   "Render only band I of N of the reference, as OUT/parts/reference-I.exr "
                   "for --merge")
      ->type_name("I/N");
  c.compare->add_flag("--merge", a.compare_merge,
                      "Take the reference from the parts in OUT/parts instead of rendering it");
  c.compare
      ->add_option("--tiles", a.tiles,
                   "With --slurm, split the reference into N bands, a task each (default 1)")
      ->check(CLI::Range(1, 100000));
  add_slurm_options(*c.compare, a);
  c.compare->add_flag("--error-sources", a.error_sources,
                      "Also render the reference with shadows from the undisplaced surfaces and "
                      "report the error's shares: silhouettes, self-shadowing, the rest");
  c.sweep->add_flag("--reference-row", a.reference_row,
                    "Also time the reference and write it as the last row");
  c.sweep
      ->add_option("--repeats", a.sweep_repeats,
                   "Time each configuration as the best of N renders (default 1)")
      ->check(CLI::Range(1, 100));
  c.sweep
      ->add_option("--unit", a.unit,
                   "Run only unit K (0: the reference, K: configuration K), or units A..B-1, "
                   "writing OUT/parts/unit-K.exr for --merge")
      ->type_name("K|A:B");
  c.sweep
      ->add_option("--units-per-task", a.units_per_task,
                   "With --slurm, run P units one after another in each task (default 1)")
      ->check(CLI::Range(1, 100000));
  c.sweep
      ->add_option("--merge", a.merge_dir,
                   "Write DIR/sweep.csv and sweep.png from the parts in DIR/parts")
      ->type_name("DIR");
  add_slurm_options(*c.sweep, a);
  a.common.add_to(*c.compare);
  a.common.add_to(*c.sweep);

  c.merge = app.add_subcommand("merge", "Merge render parts (--tile, --samples) into one image");
  c.merge->add_option("parts", a.parts, "Part files, or folders of them")->required();
  c.merge->add_option("-o,--output", a.output, "Output image (.exr or .png)")->required();
  c.merge->add_flag("--quiet,-q", a.common.quiet, "No summary line");

  c.bench = app.add_subcommand(
      "bench", "Measure the renderer against raw Embree traversal of the same rays");
  const std::string default_bench_scene = std::string(MAPRAY_SCENES_DIR) + "/bench/cornell.toml";
  c.bench->add_option("scene", a.scene_path, "Scene file (default: " + default_bench_scene + ")");
  c.bench->add_option("-o,--output", a.output, "Output folder")->required();
  c.bench->add_option("--repeats", a.repeats, "Median of N timings")->check(CLI::Range(1, 100));
  c.bench->add_flag("--thread-scaling", a.thread_scaling, "Also time 1..N threads");
  a.common.add_to(*c.bench);

  c.bake = app.add_subcommand("bake",
                              "Write every baked solid texture's grid as a .vdb file and every "
                              "captured environment map as an .exr file");
  c.bake->add_option("scene", a.scene_path, "Scene file (.toml)")->required();
  c.bake
      ->add_option("-o,--output", a.output,
                   "Output folder (NAME.vdb per texture, NAME.exr per environment map)")
      ->required();
  a.common.add_to(*c.bake);

  CLI::App* report = app.add_subcommand("report", "Measured reports over sets of scenes");
  report->require_subcommand(1);
  c.homework = report->add_subcommand(
      "homework", "The lecture's shadow-technique table, each cell measured against exact rays");
  c.homework->add_option("--scenes", a.homework_scenes,
                         "Folder of the homework scenes (default: " + a.homework_scenes + ")");
  c.homework->add_option("-o,--output", a.output, "Output folder")->required();
  a.common.add_to(*c.homework);
  return c;
}

std::string absolute_path(const std::string& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

// Adds `words` to the end of a command line.
void append(std::vector<std::string>& command, const std::vector<std::string>& words) {
  command.insert(command.end(), words.begin(), words.end());
}

// The options a task passes on to its mapray as given here: overrides, memory cap, threads.
std::vector<std::string> task_options(const Arguments& a) {
  std::vector<std::string> words;
  for (const std::string& set : a.common.sets) append(words, {"--set", set});
  if (!a.common.max_memory.empty()) append(words, {"--max-memory", a.common.max_memory});
  append(words, {"--threads", std::to_string(a.slurm_options.cpus_per_task), "-q"});
  return words;
}

void print_submitted(const SubmittedJob& job, int tasks, const std::string& result,
                     const Arguments& a) {
  if (a.common.quiet) return;
  if (a.slurm_options.dry_run) {
    std::printf("slurm: wrote %s (%d tasks) and %s; nothing submitted\n", job.array_script.c_str(),
                tasks, job.merge_script.c_str());
    return;
  }
  std::printf("slurm: array job %s (%d tasks), merge job %s -> %s\n", job.array_id.c_str(), tasks,
              job.merge_id.c_str(), result.c_str());
}

void refuse_slurm_options(const Arguments& a) {
  if (a.slurm_options.dry_run || !a.slurm_options.partition.empty() ||
      !a.slurm_options.time.empty() || a.slurm_options.cpus_per_task != 1)
    throw UsageError("--dry-run, --partition, --time and --cpus-per-task go with --slurm");
}

// `sweep --slurm`: every configuration checked here, then a task per unit and a merge.
int submit_sweep(const Arguments& a, const SweepOptions& options, const std::vector<Vary>& varies) {
  const int units = check_sweep(a.scene_path, a.common.overrides(), varies, options);
  const std::string out = absolute_path(a.output);
  SlurmJob job;
  job.name = "sweep";
  job.dir = out + "/slurm";
  job.parts_dir = out + "/parts";
  job.units = units;
  job.units_per_task = a.units_per_task;
  job.task_command = {mapray_executable(), "sweep", absolute_path(a.scene_path)};
  for (const std::string& vary : a.varies) append(job.task_command, {"--vary", vary});
  append(job.task_command, {"-o", out, "--unit", "{first}:{end}"});
  if (a.reference_spp)
    append(job.task_command, {"--reference-spp", std::to_string(*a.reference_spp)});
  if (!a.region.empty()) append(job.task_command, {"--region", a.region});
  if (a.only) append(job.task_command, {"--only", *a.only});
  if (a.sweep_repeats != 1)
    append(job.task_command, {"--repeats", std::to_string(a.sweep_repeats)});
  if (a.reference_row) job.task_command.push_back("--reference-row");
  const std::vector<std::string> passed = task_options(a);
  append(job.task_command, passed);
  job.merge_command = {mapray_executable(), "sweep", "--merge", out, "-q"};
  print_submitted(submit_slurm_job(job, a.slurm_options), slurm_tasks(job), out + "/sweep.csv", a);
  return 0;
}

// `compare --slurm`: the reference's bands as tasks; the merge job renders the approximation
// and writes the report.
int submit_compare(const Arguments& a, const CompareOptions& options) {
  if (!a.reference_tile.empty() || a.compare_merge)
    throw UsageError("compare --slurm runs every --reference-tile and the --merge itself");
  const int tiles = a.tiles > 0 ? a.tiles : 1;
  const SceneDesc scene = load_scene(a.scene_path, a.common.overrides());
  const SceneDesc reference = to_reference(scene, a.reference_spp, a.only);
  check_render_unit(RenderUnit{0, tiles, {}}, reference.render.height, reference.render.spp);
  check_region(options.region, scene.render.width, scene.render.height);
  // The merge job holds what a one-process compare holds.
  check_memory_budget(scene, options.render.max_memory_bytes,
                      kFilmsHeldByComparisons + (options.error_sources ? 1 : 0));
  const std::string out = absolute_path(a.output);
  std::vector<std::string> shared;
  if (a.reference_spp) append(shared, {"--reference-spp", std::to_string(*a.reference_spp)});
  if (a.only) append(shared, {"--only", *a.only});
  const std::vector<std::string> passed = task_options(a);
  append(shared, passed);
  SlurmJob job;
  job.name = "compare";
  job.dir = out + "/slurm";
  job.parts_dir = out + "/parts";
  job.units = tiles;
  job.task_command = {mapray_executable(),
                      "compare",
                      absolute_path(a.scene_path),
                      "-o",
                      out,
                      "--reference-tile",
                      "{task}/" + std::to_string(tiles)};
  append(job.task_command, shared);
  job.merge_command = {
      mapray_executable(), "compare", absolute_path(a.scene_path), "-o", out, "--merge"};
  if (!a.region.empty()) append(job.merge_command, {"--region", a.region});
  if (a.error_sources) job.merge_command.push_back("--error-sources");
  append(job.merge_command, shared);
  print_submitted(submit_slurm_job(job, a.slurm_options), tiles, out + "/report.html", a);
  return 0;
}

int run_compare_command(const Arguments& a) {
  CompareOptions options;
  options.out_dir = a.output;
  options.reference_spp = a.reference_spp;
  if (!a.region.empty()) options.region = parse_region(a.region);
  options.only = a.only;
  options.error_sources = a.error_sources;
  options.render = a.common.render_options("compare");
  if (a.slurm) return submit_compare(a, options);
  refuse_slurm_options(a);
  if (a.tiles)
    throw UsageError(
        "--tiles N splits the reference for --slurm; one band is --reference-tile I/N");
  if (!a.reference_tile.empty() && a.compare_merge)
    throw UsageError("--reference-tile renders a part; --merge uses the parts");
  if (!a.reference_tile.empty()) {
    RenderUnit unit;
    parse_tile(a.reference_tile, "--reference-tile", unit);
    options.reference_tile = unit;
  }
  options.reference_from_parts = a.compare_merge;
  CompareResult result = run_compare(a.scene_path, a.common.overrides(), options);
  if (options.reference_tile) {
    if (!a.common.quiet)
      std::printf("compare: reference tile %s -> %s/parts\n", a.reference_tile.c_str(),
                  a.output.c_str());
    return 0;
  }
  if (!a.common.quiet) {
    const ImageMetrics& m = result.comparison.image;
    std::printf(
        "compare: rmse %.6g, psnr %.2f dB, ssim %.4f, approx %.2f s, reference "
        "%.2f s -> %s\n",
        m.rmse, m.psnr_db, m.ssim, result.approx_s, result.reference_s,
        result.report_html_path.c_str());
  }
  return 0;
}

// --unit K or A:B.
SweepOptions::Units parse_units(const std::string& text) {
  SweepOptions::Units units;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d:%d%c", &units.first, &units.end, &tail) == 2) return units;
  if (std::sscanf(text.c_str(), "%d%c", &units.first, &tail) == 1)
    return {units.first, units.first + 1};
  throw UsageError("--unit " + text + ": expected K or A:B (units A..B-1)");
}

int run_sweep_command(const Arguments& a) {
  if (!a.merge_dir.empty()) {
    if (!a.scene_path.empty() || !a.varies.empty() || !a.output.empty() || a.slurm ||
        !a.unit.empty())
      throw UsageError(
          "sweep --merge DIR takes no scene, --vary, -o, --unit or --slurm: the parts say what "
          "they are");
    const SweepResult result =
        merge_sweep(a.merge_dir, a.common.threads, a.common.quiet ? nullptr : &std::cout);
    if (!a.common.quiet)
      std::printf("sweep: merged %d configurations -> %s, %s\n", result.configurations,
                  result.csv_path.c_str(), result.plot_path.c_str());
    return 0;
  }
  if (a.scene_path.empty() || a.varies.empty() || a.output.empty())
    throw UsageError("sweep needs a scene, at least one --vary and -o (or --merge DIR)");
  if (a.slurm && !a.unit.empty())
    throw UsageError("--unit runs units here; --slurm runs them all as tasks");
  if (!a.slurm && a.units_per_task != 1) throw UsageError("--units-per-task goes with --slurm");
  if (!a.slurm) refuse_slurm_options(a);
  std::vector<Vary> parsed;
  for (const auto& v : a.varies) parsed.push_back(parse_vary(v));
  SweepOptions options;
  options.out_dir = a.output;
  options.reference_spp = a.reference_spp;
  if (!a.region.empty()) options.region = parse_region(a.region);
  options.repeats = a.sweep_repeats;
  options.only = a.only;
  options.reference_row = a.reference_row;
  options.render = a.common.render_options("sweep");
  if (!a.unit.empty()) options.units = parse_units(a.unit);
  if (a.slurm) return submit_sweep(a, options, parsed);
  if (!a.common.quiet) options.log = &std::cout;
  SweepResult result = run_sweep(a.scene_path, a.common.overrides(), parsed, options);
  if (options.units) {
    if (!a.common.quiet)
      std::printf("sweep: unit %s -> %s/parts\n", a.unit.c_str(), a.output.c_str());
    return 0;
  }
  if (!a.common.quiet)
    std::printf("sweep: %d configurations -> %s, %s\n", result.configurations,
                result.csv_path.c_str(), result.plot_path.c_str());
  return 0;
}

// `render --slurm --tiles N`: a task per band, merged into -o.
int submit_render(const Arguments& a) {
  if (a.tiles < 1) throw UsageError("render --slurm needs --tiles N, the number of tasks");
  if (!a.tile.empty() || !a.samples.empty() || !a.lod_png.empty())
    throw UsageError(
        "render --slurm --tiles N runs every tile; it takes no --tile, --samples or --lod-png");
  if (a.output.empty() || !is_supported_output(a.output))
    throw UsageError("render --slurm needs -o, an .exr or .png file for the merged image");
  std::vector<Override> overrides = a.common.overrides();
  if (a.spp) overrides.push_back({"render.spp", std::to_string(*a.spp)});
  const SceneDesc scene = load_scene(a.scene_path, overrides);
  check_render_unit(RenderUnit{0, a.tiles, {}}, scene.render.height, scene.render.spp);
  check_memory_budget(scene, a.common.render_options("render").max_memory_bytes);
  const std::string output = absolute_path(a.output);
  const std::string parts = std::filesystem::path(output).replace_extension(".parts").string();
  SlurmJob job;
  job.name = "render";
  job.dir = parts + "/slurm";
  job.parts_dir = parts;
  job.units = a.tiles;
  job.task_command = {mapray_executable(),
                      "render",
                      absolute_path(a.scene_path),
                      "--tile",
                      "{task}/" + std::to_string(a.tiles),
                      "-o",
                      parts + "/tile-{task}.exr"};
  if (a.spp) append(job.task_command, {"--spp", std::to_string(*a.spp)});
  const std::vector<std::string> passed = task_options(a);
  append(job.task_command, passed);
  job.merge_command = {mapray_executable(), "merge", parts, "-o", output, "-q"};
  print_submitted(submit_slurm_job(job, a.slurm_options), a.tiles, output, a);
  return 0;
}

// The .exr files PARTS names: files as given, folders' parts in name order.
std::vector<std::string> part_files(const std::vector<std::string>& parts) {
  std::vector<std::string> files;
  for (const std::string& part : parts) {
    if (!std::filesystem::is_directory(part)) {
      files.push_back(part);
      continue;
    }
    const std::vector<std::string> found = part_files_in(part);
    if (found.empty()) throw UsageError(part + ": a folder without .exr parts");
    append(files, found);
  }
  return files;
}

// merge_film_parts, whose missing bands, in a `render --slurm` job's parts folder, come with
// the command that runs only their tasks again (its array script, task K rendering band K).
MergedFilm merge_with_resubmit_hint(const std::vector<std::string>& files, const Arguments& a) {
  try {
    return merge_film_parts(files, "render");
  } catch (const MissingUnits& e) {
    const auto script = std::filesystem::path(a.parts.front()) / "slurm" / "array.sh";
    if (a.parts.size() != 1 || e.empty_tiles.empty() || !std::filesystem::is_regular_file(script))
      throw;
    std::string tasks;
    for (const int tile : e.empty_tiles) tasks += (tasks.empty() ? "" : ",") + std::to_string(tile);
    throw UsageError(std::string(e.what()) + "; to render only them again: sbatch --array=" +
                     tasks + " " + shell_word(absolute_path(script.string())) +
                     ", then merge again");
  }
}

int run_merge_command(const Arguments& a) {
  if (!is_supported_output(a.output))
    throw UsageError("-o " + a.output + ": the output must end in .exr or .png");
  const std::vector<std::string> files = part_files(a.parts);
  for (const std::string& file : files)
    if (same_file_path(file, a.output)) throw UsageError("-o " + a.output + " is one of the parts");
  const Image film = merge_with_resubmit_hint(files, a).film;
  create_parent_folder(a.output);
  write_image(film, a.output);
  if (!a.common.quiet)
    std::printf("merge: %zu parts -> %s (%dx%d)\n", files.size(), a.output.c_str(), film.width(),
                film.height());
  return 0;
}

int run_homework_command(const Arguments& a) {
  HomeworkOptions options;
  options.scenes_dir = a.homework_scenes;
  options.out_dir = a.output;
  options.threads = resolve_threads(a.common.render_options("homework").threads);
  const std::string table = run_homework(options);
  if (!a.common.quiet) std::printf("%s-> %s/homework.md\n", table.c_str(), a.output.c_str());
  return 0;
}

int run_frames_command(const Arguments& a) {
  if (a.output.empty()) throw UsageError("--frames needs -o, the folder the frames go in");
  if (!a.lod_png.empty())
    throw UsageError("--lod-png writes one frame's; it does not take --frames");
  if (!a.tile.empty() || !a.samples.empty() || a.tiles || a.slurm)
    throw UsageError(
        "--frames renders whole frames in one process; it takes no --tile, --samples, "
        "--tiles or --slurm");
  refuse_slurm_options(a);
  FramesOptions options;
  options.frames_file = a.frames;
  options.out_dir = a.output;
  if (!a.rebake.empty()) options.rebake = value_of(rebake_names(), a.rebake);
  options.reference = a.frame_reference;
  options.render = a.common.render_options("render");
  std::vector<Override> overrides = a.common.overrides();
  if (a.spp) overrides.push_back({"render.spp", std::to_string(*a.spp)});
  const std::string summary = run_frames(a.scene_path, overrides, options);
  if (!a.common.quiet) std::printf("%s-> %s/frames.json\n", summary.c_str(), a.output.c_str());
  return 0;
}

int run_bake_command(const Arguments& a) {
  const BakeResult result =
      run_bake(a.scene_path, a.common.overrides(), a.output, a.common.render_options("bake"));
  if (!a.common.quiet) std::printf("%s", result.summary.c_str());
  return 0;
}

int run_bench_command(const Arguments& a) {
  const std::string scene_path =
      a.scene_path.empty() ? std::string(MAPRAY_SCENES_DIR) + "/bench/cornell.toml" : a.scene_path;
  BenchOptions options;
  options.out_dir = a.output;
  options.render = a.common.render_options("bench");
  options.repeats = a.repeats;
  options.thread_scaling = a.thread_scaling;
  std::string summary = run_bench(scene_path, a.common.overrides(), options);
  if (!a.common.quiet) std::printf("%s\n", summary.c_str());
  return 0;
}

// Whether the command may write images (bake writes captured environment maps): a missing
// image-file module is then found before the work, not after it. Bench writes none; a part, a
// sweep's unit or its merged CSV neither (parts are OpenEXR's alone, part_exr.h), so a cluster
// task does not load OpenImageIO unless its scene reads an image. A plain render loads it
// once its scene has loaded (run_render): a bad scene is reported without the 0.3 s it takes.
bool writes_images(const Commands& c, const Arguments& a) {
  if (*c.bench) return false;
  if (*c.render) return a.slurm || !a.frames.empty();
  if (*c.sweep) return a.slurm || (a.unit.empty() && a.merge_dir.empty());
  if (*c.compare) return a.slurm || a.reference_tile.empty();
  return true;
}

// Runs the parsed command; typed errors become messages and exit codes.
int run_command(const Commands& c, const Arguments& a) {
  try {
    if (writes_images(c, a)) image_file::module();
    if (*c.render && !a.frames.empty()) return run_frames_command(a);
    if (*c.render) {
      if (!a.rebake.empty() || a.frame_reference)
        throw UsageError("--rebake and --frame-reference need --frames");
      if (a.slurm) return submit_render(a);
      refuse_slurm_options(a);
      if (a.tiles)
        throw UsageError("--tiles N splits a render for --slurm; one band is --tile I/N");
      std::optional<RenderUnit> part;
      if (!a.tile.empty() || !a.samples.empty()) part.emplace();
      if (!a.tile.empty()) parse_tile(a.tile, "--tile", *part);
      if (!a.samples.empty()) part->samples = parse_samples(a.samples);
      return run_render(a.scene_path, a.output, a.spp, a.lod_png, part, a.common);
    }
    if (*c.merge) return run_merge_command(a);
    if (*c.compare) return run_compare_command(a);
    if (*c.sweep) return run_sweep_command(a);
    if (*c.homework) return run_homework_command(a);
    if (*c.bench) return run_bench_command(a);
    if (*c.bake) return run_bake_command(a);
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

}  // namespace

// CLI11 answers an unknown first word with only "A subcommand is required"; name it instead.
bool is_unknown_command(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return false;
  std::vector<std::string> names;
  for (const CLI::App* command : app.get_subcommands({})) names.push_back(command->get_name());
  const std::string word = argv[1];
  if (std::find(names.begin(), names.end(), word) != names.end()) return false;
  std::fprintf(stderr, "mapray: error: unknown command '%s'; the commands are %s%s\n",
               printable(word).c_str(), join(names, ", ").c_str(),
               did_you_mean(word, names).c_str());
  return true;
}

int main(int argc, char** argv) {
  // Films of tens of megabytes are made and dropped again and again (a sweep, its merge): kept
  // in the heap rather than mapped and unmapped each time, they fault their pages in once.
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  CLI::App app{"mapray: texture-mapping approximations rendered beside their ground truth"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "mapray 0.1");
  Arguments arguments;
  const Commands commands = add_commands(app, arguments);
  if (is_unknown_command(app, argc, argv)) return 2;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  install_interrupt_cleanup();
  const WarningPrinter warning_printer;
  return run_command(commands, arguments);
}
