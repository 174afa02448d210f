#include "renderer/cluster/slurm_job.h"

#include <unistd.h>

#include <filesystem>
#include <sstream>

#include "renderer/core/errors.h"
#include "renderer/core/process.h"
#include "renderer/core/text.h"

namespace mapray {

namespace {

namespace fs = std::filesystem;

// Placeholders and the shell words they become.
constexpr std::pair<const char*, const char*> kPlaceholders[] = {
    {"{task}", "\"${SLURM_ARRAY_TASK_ID}\""}, {"{first}", "\"${first}\""}, {"{end}", "\"${end}\""}};

std::string single_quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string command_line(const std::vector<std::string>& words) {
  std::string line;
  for (const std::string& word : words) line += (line.empty() ? "" : " ") + shell_word(word);
  return line;
}

// The #SBATCH lines both scripts share.
std::string common_directives(const SlurmJob& job, const SlurmOptions& options,
                              const std::string& log) {
  std::ostringstream out;
  out << "#SBATCH --job-name=" << single_quoted("mapray-" + job.name) << "\n"
      << "#SBATCH --output=" << single_quoted((fs::path(job.dir) / log).string()) << "\n"
      << "#SBATCH --open-mode=append\n"
      << "#SBATCH --cpus-per-task=" << options.cpus_per_task << "\n";
  if (!options.partition.empty())
    out << "#SBATCH --partition=" << single_quoted(options.partition) << "\n";
  if (!options.time.empty()) out << "#SBATCH --time=" << single_quoted(options.time) << "\n";
  return out.str();
}

// sbatch's --parsable answer, "ID" or "ID;CLUSTER", is its last such line: a site may print
// notices before it.
std::string job_id(const std::string& output) {
  std::istringstream lines(output);
  std::string id;
  for (std::string line; std::getline(lines, line);) {
    line = trim(line);
    if (const size_t semicolon = line.find(';'); semicolon != std::string::npos)
      line.resize(semicolon);
    if (!line.empty() && line.find_first_not_of("0123456789") == std::string::npos) id = line;
  }
  if (id.empty())
    throw RuntimeFailure("sbatch answered '" + printable(trim(output)) + "', without a job id");
  return id;
}

std::string sbatch(const std::vector<std::string>& args) {
  const ProcessOutcome outcome = run_process(args);
  if (!outcome.started)
    throw RuntimeFailure("cannot run sbatch (is Slurm installed on this node?): " +
                         trim(outcome.output));
  if (outcome.exit_code != 0)
    throw RuntimeFailure("sbatch exited with " + std::to_string(outcome.exit_code) + ": " +
                         trim(outcome.output));
  return job_id(outcome.output);
}

void check_options(const SlurmOptions& options) {
  const auto plain = [](const std::string& text) {
    return text.find_first_of("\n\r'") == std::string::npos;
  };
  if (!plain(options.partition) || !plain(options.time))
    throw UsageError("--partition and --time take one line without quotes");
  if (options.cpus_per_task < 1) throw UsageError("--cpus-per-task must be at least 1");
}

}  // namespace

std::string shell_word(const std::string& word) {
  std::string out;
  size_t start = 0;
  for (;;) {
    size_t at = std::string::npos;
    const std::pair<const char*, const char*>* found = nullptr;
    for (const auto& placeholder : kPlaceholders) {
      const size_t p = word.find(placeholder.first, start);
      if (p < at) at = p, found = &placeholder;
    }
    if (!found) break;
    if (at > start) out += single_quoted(word.substr(start, at - start));
    out += found->second;
    start = at + std::string(found->first).size();
  }
  if (start < word.size() || out.empty()) out += single_quoted(word.substr(start));
  return out;
}

int slurm_tasks(const SlurmJob& job) {
  return (job.units + job.units_per_task - 1) / job.units_per_task;
}

std::string mapray_executable() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (error) throw RuntimeFailure("cannot find the mapray executable: " + error.message());
  return self.string();
}

std::string array_script(const SlurmJob& job, const SlurmOptions& options) {
  std::ostringstream out;
  out << "#!/bin/bash\n"
      << "# Written by mapray: task K of this array renders unit K of the job.\n"
      << "#SBATCH --array=0-" << slurm_tasks(job) - 1 << "\n"
      << common_directives(job, options, "task-%a.log") << "#SBATCH --requeue\n"
      << "cd " << single_quoted(fs::current_path().string()) << " || exit 1\n"
      << "first=$((SLURM_ARRAY_TASK_ID * " << job.units_per_task << "))\n"
      << "end=$((first + " << job.units_per_task << " < " << job.units << " ? first + "
      << job.units_per_task << " : " << job.units << "))\n"
      << command_line(job.task_command) << "\n"
      << "status=$?\n"
      << "# Bad input (2) fails again on every node; a run-time failure or a kill may not.\n"
      << "if [ \"$status\" -ne 0 ] && [ \"$status\" -ne 2 ] && [ \"${SLURM_RESTART_COUNT:-0}\" -lt "
      << kMaxRequeues << " ]; then\n"
      << "  echo \"mapray: task ${SLURM_ARRAY_TASK_ID} ended with $status; requeued\"\n"
      << "  scontrol requeue \"${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}\"\n"
      << "fi\n"
      << "exit \"$status\"\n";
  return out.str();
}

std::string merge_script(const SlurmJob& job, const SlurmOptions& options) {
  std::ostringstream out;
  out << "#!/bin/bash\n"
      << "# Written by mapray: merges the array's parts once every task has ended well.\n"
      << common_directives(job, options, "merge.log") << "cd "
      << single_quoted(fs::current_path().string()) << " || exit 1\n"
      << "exec " << command_line(job.merge_command) << "\n";
  return out.str();
}

SubmittedJob submit_slurm_job(const SlurmJob& job, const SlurmOptions& options) {
  check_options(options);
  create_output_folder(job.dir);
  SubmittedJob submitted;
  submitted.array_script = (fs::path(job.dir) / "array.sh").string();
  submitted.merge_script = (fs::path(job.dir) / "merge.sh").string();
  write_text_file_atomic(submitted.array_script, array_script(job, options));
  write_text_file_atomic(submitted.merge_script, merge_script(job, options));
  if (options.dry_run) return submitted;
  // An earlier job's parts would be merged with this one's (and refused).
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(job.parts_dir, error))
    if (entry.is_regular_file() && entry.path().extension() == ".exr")
      fs::remove(entry.path(), error);
  submitted.array_id = sbatch({"sbatch", "--parsable", submitted.array_script});
  try {
    submitted.merge_id =
        sbatch({"sbatch", "--parsable", "--kill-on-invalid-dep=yes",
                "--dependency=afterok:" + submitted.array_id, submitted.merge_script});
  } catch (const RuntimeFailure& e) {
    // An array nobody merges only costs the cluster: cancel it.
    const ProcessOutcome cancelled = run_process({"scancel", submitted.array_id});
    throw RuntimeFailure(std::string(e.what()) + "; the array job " + submitted.array_id +
                         (cancelled.exit_code == 0 ? " was cancelled" : " could not be cancelled"));
  }
  return submitted;
}

}  // namespace mapray
