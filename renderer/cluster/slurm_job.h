// Work handed to Slurm: a job array whose task K runs one unit (`mapray ... --unit K`, a tile,
// a sweep configuration), and a merge job that starts only when every task has ended well
// (`--dependency=afterok`). mapray schedules nothing itself.
//
// A task whose mapray fails at run time (not on bad input, exit 2) or is killed asks Slurm to
// requeue it (`scontrol requeue`), at most kMaxRequeues times; `--requeue` lets Slurm itself
// re-run one that a node failure or a preemption took. Parts are written atomically, so a
// killed task leaves none that looks complete, and the merge names what is missing.
#pragma once

#include <string>
#include <vector>

namespace mapray {

inline constexpr int kMaxRequeues = 3;

struct SlurmOptions {
  bool dry_run = false;   // write the scripts, submit nothing
  std::string partition;  // empty: the cluster's default
  std::string time;       // per task, as sbatch takes it ("30", "1:00:00"); empty: default
  int cpus_per_task = 1;  // and mapray's --threads in each task
};

// A word of a command line; `{task}` stands for the array task's index, `{first}` and `{end}`
// for the units it runs, first .. end - 1 (units_per_task of them, fewer in the last task).
struct SlurmJob {
  std::string name;       // "render", "sweep", "compare"
  std::string dir;        // scripts and logs go here (made when missing)
  std::string parts_dir;  // emptied of .exr files on submission
  int units = 0;
  int units_per_task = 1;                 // array tasks 0 .. ceil(units / units_per_task) - 1
  std::vector<std::string> task_command;  // absolute paths; `{task}` is the task index
  std::vector<std::string> merge_command;
};

struct SubmittedJob {
  std::string array_script, merge_script;
  std::string array_id, merge_id;  // empty with dry_run
};

// The scripts' text (for tests and --dry-run).
std::string array_script(const SlurmJob& job, const SlurmOptions& options);
std::string merge_script(const SlurmJob& job, const SlurmOptions& options);

// Writes job.dir/array.sh and job.dir/merge.sh and, unless dry_run, empties job.parts_dir of
// an earlier job's parts and submits them with sbatch (the merge after the array; when the
// merge cannot be submitted, the array is cancelled). Throws UsageError (bad options), IoError,
// RuntimeFailure (sbatch missing or refusing, with what it printed).
SubmittedJob submit_slurm_job(const SlurmJob& job, const SlurmOptions& options);

// The array's task count.
int slurm_tasks(const SlurmJob& job);

// A word quoted for the shell, with `{task}`, `{first}` and `{end}` left to expand.
std::string shell_word(const std::string& word);

// The running mapray's own path, for the scripts to run (the same build on every node).
std::string mapray_executable();

}  // namespace mapray
