#include "renderer/cli/slurm_flags.h"

#include <cstdio>

#include "renderer/core/errors.h"

namespace mapray::cli {

void SlurmFlags::add_to(CLI::App& command) {
  command.add_flag("--slurm", slurm,
                   "Run the units as a Slurm job array, merged by a dependent job; prints the job "
                   "ids");
  command.add_flag("--dry-run", options.dry_run,
                   "With --slurm, write the job scripts but submit nothing");
  command.add_option("--partition", options.partition, "With --slurm, the partition");
  command.add_option("--time", options.time,
                     "With --slurm, each task's time limit (as sbatch --time takes it)");
  command
      .add_option("--cpus-per-task", options.cpus_per_task,
                  "With --slurm, the cores of each task (and its --threads; default 1)")
      ->check(CLI::Range(1, 1024));
}

void SlurmFlags::refuse_settings() const {
  if (options.dry_run || !options.partition.empty() || !options.time.empty() ||
      options.cpus_per_task != 1)
    throw UsageError("--dry-run, --partition, --time and --cpus-per-task go with --slurm");
}

std::vector<std::string> SlurmFlags::task_options(const CommonOptions& common) const {
  std::vector<std::string> words;
  for (const std::string& set : common.sets) append(words, {"--set", set});
  if (!common.max_memory.empty()) append(words, {"--max-memory", common.max_memory});
  append(words, {"--threads", std::to_string(options.cpus_per_task), "-q"});
  return words;
}

void SlurmFlags::print_submitted(const SubmittedJob& job, int tasks, const std::string& result,
                                 bool quiet) const {
  if (quiet) return;
  if (options.dry_run) {
    std::printf("slurm: wrote %s (%d tasks) and %s; nothing submitted\n", job.array_script.c_str(),
                tasks, job.merge_script.c_str());
    return;
  }
  std::printf("slurm: array job %s (%d tasks), merge job %s -> %s\n", job.array_id.c_str(), tasks,
              job.merge_id.c_str(), result.c_str());
}

}  // namespace mapray::cli
