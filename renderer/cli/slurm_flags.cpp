#include "renderer/cli/slurm_flags.h"

#include <algorithm>
#include <cstdio>

namespace mapray::cli {

void SlurmFlags::add_to(CLI::App& command) {
  slurm_option = command.add_flag(
      "--slurm", slurm,
      "Run the units as a Slurm job array, merged by a dependent job; prints the job ids");
  command.add_flag("--dry-run", options.dry_run,
                   "With --slurm, write the job scripts but submit nothing")
      ->needs(slurm_option);
  command.add_option("--partition", options.partition, "With --slurm, the partition")
      ->needs(slurm_option);
  command
      .add_option("--time", options.time,
                  "With --slurm, each task's time limit (as sbatch --time takes it)")
      ->needs(slurm_option);
  command
      .add_option("--cpus-per-task", options.cpus_per_task,
                  "With --slurm, the cores of each task (and its --threads unless given; "
                  "default 1)")
      ->check(CLI::Range(1, 1024))
      ->needs(slurm_option);
}

std::vector<std::string> SlurmFlags::task_options(const CLI::App& command,
                                                  const std::vector<std::string>& kept) const {
  static const std::vector<std::string> kSubmissions = {
      "--slurm", "--dry-run", "--partition", "--time", "--cpus-per-task", "--quiet", "--progress"};
  std::vector<std::string> words;
  for (const CLI::Option* option : command.get_options()) {
    const std::string name = option->get_name();
    if (!option->nonpositional() || option->count() == 0 || name == "--help") continue;
    if (std::find(kSubmissions.begin(), kSubmissions.end(), name) != kSubmissions.end() ||
        std::find(kept.begin(), kept.end(), name) != kept.end())
      continue;
    if (option->get_expected_max() == 0) {  // a flag
      words.push_back(name);
      continue;
    }
    for (const std::string& value : option->results()) append(words, {name, value});
  }
  if (command.get_option("--threads")->count() == 0)
    append(words, {"--threads", std::to_string(options.cpus_per_task)});
  words.push_back("-q");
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
