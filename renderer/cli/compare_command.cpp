// `mapray compare`: a scene and its reference, their images, error heatmap and report; the
// reference's bands as parts (--reference-tile) or as a Slurm job (--slurm).
#include <cstdio>
#include <string>
#include <vector>

#include "renderer/cli/command.h"
#include "renderer/cli/common_options.h"
#include "renderer/cli/option_forms.h"
#include "renderer/cli/slurm_flags.h"
#include "renderer/commands/compare.h"
#include "renderer/integrator/render_unit.h"
#include "renderer/pipeline/approximations.h"
#include "renderer/pipeline/memory_budget.h"
#include "renderer/pipeline/scene_loader.h"

namespace mapray::cli {

namespace {

class CompareCommand final : public Command {
 public:
  explicit CompareCommand(CLI::App& app);
  bool chosen() const override { return bool(*app_); }
  int run() override;

 private:
  int submit(const CompareOptions& options) const;

  CLI::App* app_;
  CommonOptions common_;
  ReferenceOptions reference_;
  SlurmFlags slurm_;
  std::string scene_path_, output_;
  std::string reference_tile_;  // --reference-tile I/N
  bool merge_ = false;          // --merge
  int tiles_ = 0;               // --slurm --tiles N
  bool error_sources_ = false;
};

CompareCommand::CompareCommand(CLI::App& parent)
    : app_(parent.add_subcommand("compare",
                                 "Render the scene and its reference; write images, error "
                                 "heatmap and report")) {
  CLI::App& c = *app_;
  c.add_option("scene", scene_path_, "Scene file (.toml)")->required();
  c.add_option("-o,--output", output_, "Output folder")->required();
  reference_.add_to(c);
  CLI::Option* reference_tile =
      c.add_option("--reference-tile", reference_tile_,
                   "Render only band I of N of the reference, as OUT/parts/reference-I.exr for "
                   "--merge")
          ->type_name("I/N")
          ->check(band_form());
  CLI::Option* merge =
      c.add_flag("--merge", merge_,
                 "Take the reference from the parts in OUT/parts instead of rendering it")
          ->excludes(reference_tile);
  CLI::Option* tiles =
      c.add_option("--tiles", tiles_,
                   "With --slurm, split the reference into N bands, a task each (default 1)")
          ->check(CLI::Range(1, 100000));
  slurm_.add_to(c);
  // --slurm runs every band and the merge itself.
  tiles->needs(slurm_.slurm_option);
  slurm_.slurm_option->excludes(reference_tile)->excludes(merge);
  c.add_flag("--error-sources", error_sources_,
             "Also render the reference with shadows from the undisplaced surfaces and report "
             "the error's shares: silhouettes, self-shadowing, the rest");
  common_.add_to(c);
}

int CompareCommand::run() {
  CompareOptions options;
  options.out_dir = output_;
  options.reference_spp = reference_.reference_spp;
  options.region = reference_.pixel_region();
  options.only = reference_.only;
  options.error_sources = error_sources_;
  options.render = common_.render_options("compare");
  if (slurm_.slurm) return submit(options);
  if (!reference_tile_.empty()) options.reference_tile = band_of(reference_tile_);
  options.reference_from_parts = merge_;
  CompareResult result = run_compare(scene_path_, common_.overrides(), options);
  if (options.reference_tile) {
    if (!common_.quiet)
      std::printf("compare: reference tile %s -> %s/parts\n", reference_tile_.c_str(),
                  output_.c_str());
    return 0;
  }
  if (!common_.quiet) {
    const ImageMetrics& m = result.comparison.image;
    std::printf(
        "compare: rmse %.6g, psnr %.2f dB, ssim %.4f, approx %.2f s, reference "
        "%.2f s -> %s\n",
        m.rmse, m.psnr_db, m.ssim, result.approx_s, result.reference_s,
        result.report_html_path.c_str());
  }
  return 0;
}

// --slurm: the reference's bands as tasks; the merge job renders the approximation and writes
// the report.
int CompareCommand::submit(const CompareOptions& options) const {
  const int tiles = tiles_ > 0 ? tiles_ : 1;
  const SceneDesc scene = load_scene(scene_path_, common_.overrides());
  const SceneDesc reference = to_reference(scene, reference_.reference_spp, reference_.only);
  check_render_unit(RenderUnit{0, tiles, {}}, reference.render.height, reference.render.spp);
  check_region(options.region, scene.render.width, scene.render.height);
  // The merge job holds what a one-process compare holds.
  check_memory_budget(scene, options.render.max_memory_bytes,
                      kFilmsHeldByComparisons + (options.error_sources ? 1 : 0));
  const std::string out = absolute_path(output_);
  SlurmJob job;
  job.name = "compare";
  job.dir = out + "/slurm";
  job.parts_dir = out + "/parts";
  job.units = tiles;
  job.task_command = {mapray_executable(),
                      "compare",
                      absolute_path(scene_path_),
                      "-o",
                      out,
                      "--reference-tile",
                      "{task}/" + std::to_string(tiles)};
  // The reference's bands need neither the region its metrics use nor the error sources.
  append(job.task_command,
         slurm_.task_options(*app_, {"--output", "--tiles", "--region", "--error-sources"}));
  job.merge_command = {
      mapray_executable(), "compare", absolute_path(scene_path_), "-o", out, "--merge"};
  append(job.merge_command, slurm_.task_options(*app_, {"--output", "--tiles"}));
  slurm_.print_submitted(submit_slurm_job(job, slurm_.options), tiles, out + "/report.html",
                         common_.quiet);
  return 0;
}

}  // namespace

std::unique_ptr<Command> add_compare_command(CLI::App& app) {
  return std::make_unique<CompareCommand>(app);
}

}  // namespace mapray::cli
