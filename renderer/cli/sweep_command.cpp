// `mapray sweep`: every combination of varied settings against one reference, as a CSV and a
// chart; one unit of it as a part (--unit), all of them as a Slurm job (--slurm), or the merge
// of the parts (--merge).
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "renderer/cli/command.h"
#include "renderer/cli/common_options.h"
#include "renderer/cli/option_forms.h"
#include "renderer/cli/slurm_flags.h"
#include "renderer/commands/sweep.h"
#include "renderer/core/errors.h"

namespace mapray::cli {

namespace {

class SweepCommand final : public Command {
 public:
  explicit SweepCommand(CLI::App& app);
  bool chosen() const override { return bool(*app_); }
  int run() override;

 private:
  int merge() const;
  int submit(const SweepOptions& options, const std::vector<Vary>& varies) const;

  CLI::App* app_;
  CommonOptions common_;
  ReferenceOptions reference_;
  SlurmFlags slurm_;
  std::string scene_path_, output_;
  std::vector<std::string> varies_;
  bool reference_row_ = false;
  int repeats_ = 1;
  std::string unit_;        // --unit K or A:B
  int units_per_task_ = 1;  // --slurm --units-per-task P
  std::string merge_dir_;   // --merge DIR
};

SweepCommand::SweepCommand(CLI::App& parent)
    : app_(parent.add_subcommand(
          "sweep", "Render every combination of varied settings against one reference")) {
  CLI::App& c = *app_;
  // Not required by CLI11: `sweep --merge DIR` takes neither (run() checks).
  CLI::Option* scene = c.add_option("scene", scene_path_, "Scene file (.toml)");
  CLI::Option* vary =
      c.add_option("--vary", varies_, "PATH=V1,V2,... (repeatable; cartesian product)")
          ->type_name("PATH=VALUES");
  CLI::Option* output = c.add_option("-o,--output", output_, "Output folder");
  reference_.add_to(c);
  c.add_flag("--reference-row", reference_row_,
             "Also time the reference and write it as the last row");
  c.add_option("--repeats", repeats_,
               "Time each configuration as the best of N renders (default 1)")
      ->check(CLI::Range(1, 100));
  CLI::Option* unit =
      c.add_option("--unit", unit_,
                   "Run only unit K (0: the reference, K: configuration K), or units A..B-1, "
                   "writing OUT/parts/unit-K.exr for --merge")
          ->type_name("K|A:B")
          ->check(unit_range_form());
  CLI::Option* units_per_task =
      c.add_option("--units-per-task", units_per_task_,
                   "With --slurm, run P units one after another in each task (default 1)")
          ->check(CLI::Range(1, 100000));
  // The parts say what they are.
  CLI::Option* merge =
      c.add_option("--merge", merge_dir_,
                   "Write DIR/sweep.csv and sweep.png from the parts in DIR/parts")
          ->type_name("DIR")
          ->excludes(scene)
          ->excludes(vary)
          ->excludes(output)
          ->excludes(unit);
  slurm_.add_to(c);
  // --slurm runs every unit as tasks.
  units_per_task->needs(slurm_.slurm_option);
  slurm_.slurm_option->excludes(unit)->excludes(merge);
  common_.add_to(c);
}

int SweepCommand::run() {
  if (!merge_dir_.empty()) return merge();
  if (scene_path_.empty() || varies_.empty() || output_.empty())
    throw UsageError("sweep needs a scene, at least one --vary and -o (or --merge DIR)");
  std::vector<Vary> parsed;
  for (const auto& v : varies_) parsed.push_back(parse_vary(v));
  SweepOptions options;
  options.out_dir = output_;
  options.reference_spp = reference_.reference_spp;
  options.region = reference_.pixel_region();
  options.repeats = repeats_;
  options.only = reference_.only;
  options.reference_row = reference_row_;
  options.render = common_.render_options("sweep");
  if (!unit_.empty()) options.units = unit_range_of(unit_);
  if (slurm_.slurm) return submit(options, parsed);
  if (!common_.quiet) options.log = &std::cout;
  SweepResult result = run_sweep(scene_path_, common_.overrides(), parsed, options);
  if (options.units) {
    if (!common_.quiet) std::printf("sweep: unit %s -> %s/parts\n", unit_.c_str(), output_.c_str());
    return 0;
  }
  if (!common_.quiet)
    std::printf("sweep: %d configurations -> %s, %s\n", result.configurations,
                result.csv_path.c_str(), result.plot_path.c_str());
  return 0;
}

int SweepCommand::merge() const {
  const SweepResult result =
      merge_sweep(merge_dir_, common_.threads, common_.quiet ? nullptr : &std::cout);
  if (!common_.quiet)
    std::printf("sweep: merged %d configurations -> %s, %s\n", result.configurations,
                result.csv_path.c_str(), result.plot_path.c_str());
  return 0;
}

// --slurm: every configuration checked here, then a task per unit and a merge.
int SweepCommand::submit(const SweepOptions& options, const std::vector<Vary>& varies) const {
  const int units = check_sweep(scene_path_, common_.overrides(), varies, options);
  const std::string out = absolute_path(output_);
  SlurmJob job;
  job.name = "sweep";
  job.dir = out + "/slurm";
  job.parts_dir = out + "/parts";
  job.units = units;
  job.units_per_task = units_per_task_;
  job.task_command = {mapray_executable(), "sweep", absolute_path(scene_path_), "-o", out,
                      "--unit", "{first}:{end}"};
  append(job.task_command, slurm_.task_options(*app_, {"--output", "--units-per-task"}));
  job.merge_command = {mapray_executable(), "sweep", "--merge", out, "-q"};
  slurm_.print_submitted(submit_slurm_job(job, slurm_.options), slurm_tasks(job),
                         out + "/sweep.csv", common_.quiet);
  return 0;
}

}  // namespace

std::unique_ptr<Command> add_sweep_command(CLI::App& app) {
  return std::make_unique<SweepCommand>(app);
}

}  // namespace mapray::cli
