// The options of a command that can run as a Slurm job array (--slurm and the sbatch settings),
// and what its tasks are told.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "renderer/cli/common_options.h"
#include "renderer/cluster/slurm_job.h"

namespace mapray::cli {

struct SlurmFlags {
  bool slurm = false;
  SlurmOptions options;
  CLI::Option* slurm_option = nullptr;  // --slurm, for the command's own needs and excludes

  // The sbatch settings need --slurm.
  void add_to(CLI::App& command);
  // The options given to `command` on this command line, as its tasks are to take them, then
  // -q (and --threads --cpus-per-task when no --threads is given): every option but the
  // positionals, Slurm's own, --quiet and --progress (the submission's), and `kept` (what the
  // submission makes into each task's own, such as -o). One place for every command, so that
  // no option is dropped: a new one reaches the tasks unless it is kept or refused.
  std::vector<std::string> task_options(const CLI::App& command,
                                        const std::vector<std::string>& kept) const;
  // The job ids (or, on a dry run, the scripts written), unless `quiet`.
  void print_submitted(const SubmittedJob& job, int tasks, const std::string& result,
                       bool quiet) const;
};

}  // namespace mapray::cli
