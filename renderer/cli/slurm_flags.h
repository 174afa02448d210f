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

  void add_to(CLI::App& command);
  // Throws UsageError when an sbatch setting is given without --slurm.
  void refuse_settings() const;
  // The options a task passes on to its mapray as given here: overrides, memory cap, threads.
  std::vector<std::string> task_options(const CommonOptions& common) const;
  // The job ids (or, on a dry run, the scripts written), unless `quiet`.
  void print_submitted(const SubmittedJob& job, int tasks, const std::string& result,
                       bool quiet) const;
};

}  // namespace mapray::cli
