// `mapray render`: a scene to an image; one unit of it as a part (--tile, --samples); all its
// bands as a Slurm job (--slurm --tiles N); a sequence of frames (--frames).
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "renderer/analysis/heatmap.h"
#include "renderer/cli/command.h"
#include "renderer/cli/common_options.h"
#include "renderer/cli/option_forms.h"
#include "renderer/cli/slurm_flags.h"
#include "renderer/commands/frames.h"
#include "renderer/core/errors.h"
#include "renderer/core/image.h"
#include "renderer/core/temporary_file.h"
#include "renderer/core/text.h"
#include "renderer/integrator/render_unit.h"
#include "renderer/parts/part_file.h"
#include "renderer/pipeline/memory_budget.h"
#include "renderer/pipeline/render.h"
#include "renderer/pipeline/scene_loader.h"
#include "renderer/scene/toml_reader.h"

namespace mapray::cli {

namespace {

class RenderCommand final : public Command {
 public:
  explicit RenderCommand(CLI::App& app);
  bool chosen() const override { return bool(*app_); }
  int run() override;

 private:
  std::vector<Override> overrides() const;
  // -o, or SCENE.exr in the current folder when it is not given.
  std::string image_path() const;
  int run_unit(const RenderUnit& unit) const;
  int run_whole() const;
  int submit() const;
  int run_frames() const;

  CLI::App* app_;
  CommonOptions common_;
  SlurmFlags slurm_;
  std::string scene_path_, output_, lod_png_;
  std::optional<int> spp_;
  std::string frames_, rebake_;  // rebake empty: "partial"
  bool frame_reference_ = false;
  std::string tile_, samples_;  // --tile I/N, --samples A:B
  int tiles_ = 0;               // --slurm --tiles N
};

RenderCommand::RenderCommand(CLI::App& parent)
    : app_(parent.add_subcommand("render", "Render a scene file to .exr or .png")) {
  CLI::App& c = *app_;
  c.add_option("scene", scene_path_, "Scene file (.toml)")->required();
  CLI::Option* output = c.add_option("-o,--output", output_,
                                     "Output image (.exr keeps AOVs; .png is sRGB)");
  c.add_option("--spp", spp_, "Samples per pixel (overrides render.spp)")
      ->check(CLI::Range(1, kMaxSpp));
  CLI::Option* lod_png =
      c.add_option("--lod-png", lod_png_, "Also write the mip level AOV in false colour")
          ->check(file_ending(".png"));
  CLI::Option* frames =
      c.add_option("--frames", frames_,
                   "Render a sequence: FILE has a frame per line, PATH=VALUE edits separated by "
                   "';'; -o is then a folder (frame_NNNN.exr and frames.json)")
          ->needs(output)
          ->excludes(lod_png);
  c.add_option("--rebake", rebake_,
               "With --frames, what a light map re-bakes when only lights change: partial (the "
               "luxels they reach; default), full, or none (stale maps)")
      ->check(CLI::IsMember({"partial", "full", "none"}))
      ->needs(frames);
  c.add_flag("--frame-reference", frame_reference_,
             "With --frames, also render each frame's reference and report its error")
      ->needs(frames);
  CLI::Option* tile = c.add_option("--tile", tile_,
                                   "Render band I of N of the film's rows (whole 16-row tiles) "
                                   "as a part for `mapray merge`")
                          ->type_name("I/N")
                          ->check(band_form());
  CLI::Option* samples =
      c.add_option("--samples", samples_,
                   "Render samples A..B-1 of every pixel as a part of their sums for `mapray "
                   "merge` (A, B multiples of 16, or B the spp)")
          ->type_name("A:B")
          ->check(sample_range_form());
  CLI::Option* tiles =
      c.add_option("--tiles", tiles_, "With --slurm, split the film into N bands, a task each")
          ->check(CLI::Range(1, 100000));
  slurm_.add_to(c);
  common_.add_to(c);
  // A part (--tile, --samples) is an .exr of sums: no heatmap. --slurm runs every band itself.
  lod_png->excludes(tile)->excludes(samples);
  tiles->needs(slurm_.slurm_option);
  slurm_.slurm_option->needs(tiles)->needs(output)->excludes(tile)->excludes(samples)
      ->excludes(lod_png);
  frames->excludes(tile)->excludes(samples)->excludes(slurm_.slurm_option);
}

std::vector<Override> RenderCommand::overrides() const {
  std::vector<Override> overrides = common_.overrides();
  if (spp_) overrides.push_back({"render.spp", std::to_string(*spp_)});
  return overrides;
}

std::string RenderCommand::image_path() const {
  return output_.empty() ? std::filesystem::path(scene_path_).stem().string() + ".exr" : output_;
}

int RenderCommand::run() {
  if (!frames_.empty()) return run_frames();
  if (slurm_.slurm) return submit();
  if (tile_.empty() && samples_.empty()) return run_whole();
  RenderUnit unit;
  if (!tile_.empty()) unit = band_of(tile_);
  if (!samples_.empty()) unit.samples = sample_range_of(samples_);
  return run_unit(unit);
}

// One unit (--tile, --samples, even tile 0/1): its part, for `mapray merge`.
int RenderCommand::run_unit(const RenderUnit& unit) const {
  const std::string output = image_path();
  const std::vector<Override> edits = overrides();
  if (std::filesystem::path(output).extension() != ".exr")
    throw UsageError("-o " + output + ": a part of a render (--tile, --samples) is an .exr file");
  const SceneDesc scene = load_scene(scene_path_, edits);
  check_render_unit(unit, scene.render.height, scene.render.spp);
  RenderOptions options = common_.render_options("render " + unit_name(unit));
  options.unit = unit;
  const RenderResult result = render_scene(scene, options);
  create_parent_folder(output);
  write_part(render_part_header("render", scene, "", result, unit), result, output);
  if (!common_.quiet)
    std::printf("%s: %s of %dx%d, render %.2f s (build %.2f s)\n", output.c_str(),
                unit_name(unit).c_str(), scene.render.width, scene.render.height, result.render_s,
                result.build_s);
  return 0;
}

int RenderCommand::run_whole() const {
  const std::string output = image_path();
  if (!is_supported_output(output))
    throw UsageError("-o " + output + ": the output must end in .exr or .png");
  const std::vector<Override> edits = overrides();
  if (!lod_png_.empty() && same_file_path(output, lod_png_))
    throw UsageError("--lod-png " + lod_png_ + " is the -o image; give it another name");
  SceneDesc scene = load_scene(scene_path_, edits);
  RenderOptions options = common_.render_options("render");
  options.colour_only = writes_colour_only(output) && lod_png_.empty();
  RenderResult result = render_scene(scene, options);
  // Folders are made only now, so a scene error leaves nothing behind; the image and its LOD
  // heatmap appear together or not at all.
  OutputGroup outputs;
  create_parent_folder(output);
  write_image(result.film, outputs.add(output));
  if (!lod_png_.empty()) {
    create_parent_folder(lod_png_);
    write_heatmap(result.film.select({"lod"}), outputs.add(lod_png_));
  }
  outputs.commit();
  if (!common_.quiet) {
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

// --slurm --tiles N: a task per band, merged into -o.
int RenderCommand::submit() const {
  if (!is_supported_output(output_))
    throw UsageError("-o " + output_ + ": the merged image must end in .exr or .png");
  const SceneDesc scene = load_scene(scene_path_, overrides());
  check_render_unit(RenderUnit{0, tiles_, {}}, scene.render.height, scene.render.spp);
  check_memory_budget(scene, common_.render_options("render").max_memory_bytes);
  const std::string output = absolute_path(output_);
  const std::string parts = std::filesystem::path(output).replace_extension(".parts").string();
  SlurmJob job;
  job.name = "render";
  job.dir = parts + "/slurm";
  job.parts_dir = parts;
  job.units = tiles_;
  job.task_command = {mapray_executable(),
                      "render",
                      absolute_path(scene_path_),
                      "--tile",
                      "{task}/" + std::to_string(tiles_),
                      "-o",
                      parts + "/tile-{task}.exr"};
  append(job.task_command, slurm_.task_options(*app_, {"--output", "--tiles"}));
  job.merge_command = {mapray_executable(), "merge", parts, "-o", output, "-q"};
  slurm_.print_submitted(submit_slurm_job(job, slurm_.options), tiles_, output, common_.quiet);
  return 0;
}

int RenderCommand::run_frames() const {
  FramesOptions options;
  options.frames_file = frames_;
  options.out_dir = output_;
  if (!rebake_.empty()) options.rebake = value_of(rebake_names(), rebake_);
  options.reference = frame_reference_;
  options.render = common_.render_options("render");
  const std::string summary = mapray::run_frames(scene_path_, overrides(), options);
  if (!common_.quiet) std::printf("%s-> %s/frames.json\n", summary.c_str(), output_.c_str());
  return 0;
}

}  // namespace

std::unique_ptr<Command> add_render_command(CLI::App& app) {
  return std::make_unique<RenderCommand>(app);
}

}  // namespace mapray::cli
