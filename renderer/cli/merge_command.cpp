// `mapray merge`: render parts (--tile, --samples) into one image.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "renderer/cli/command.h"
#include "renderer/cli/common_options.h"
#include "renderer/cluster/slurm_job.h"
#include "renderer/core/errors.h"
#include "renderer/core/image.h"
#include "renderer/parts/part_file.h"

namespace mapray::cli {

namespace {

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
MergedFilm merge_with_resubmit_hint(const std::vector<std::string>& files,
                                    const std::vector<std::string>& parts) {
  try {
    return merge_film_parts(files, "render");
  } catch (const MissingUnits& e) {
    const auto script = std::filesystem::path(parts.front()) / "slurm" / "array.sh";
    if (parts.size() != 1 || e.empty_tiles.empty() || !std::filesystem::is_regular_file(script))
      throw;
    std::string tasks;
    for (const int tile : e.empty_tiles) tasks += (tasks.empty() ? "" : ",") + std::to_string(tile);
    throw UsageError(std::string(e.what()) + "; to render only them again: sbatch --array=" +
                     tasks + " " + shell_word(absolute_path(script.string())) +
                     ", then merge again");
  }
}

class MergeCommand final : public Command {
 public:
  explicit MergeCommand(CLI::App& parent)
      : app_(parent.add_subcommand("merge",
                                   "Merge render parts (--tile, --samples) into one image")) {
    app_->add_option("parts", parts_, "Part files, or folders of them")->required();
    app_->add_option("-o,--output", output_, "Output image (.exr or .png)")->required();
    app_->add_flag("--quiet,-q", quiet_, "No summary line");
  }
  bool chosen() const override { return bool(*app_); }
  int run() override;

 private:
  CLI::App* app_;
  std::vector<std::string> parts_;
  std::string output_;
  bool quiet_ = false;
};

int MergeCommand::run() {
  if (!is_supported_output(output_))
    throw UsageError("-o " + output_ + ": the output must end in .exr or .png");
  const std::vector<std::string> files = part_files(parts_);
  for (const std::string& file : files)
    if (same_file_path(file, output_)) throw UsageError("-o " + output_ + " is one of the parts");
  const Image film = merge_with_resubmit_hint(files, parts_).film;
  create_parent_folder(output_);
  write_image(film, output_);
  if (!quiet_)
    std::printf("merge: %zu parts -> %s (%dx%d)\n", files.size(), output_.c_str(), film.width(),
                film.height());
  return 0;
}

}  // namespace

std::unique_ptr<Command> add_merge_command(CLI::App& app) {
  return std::make_unique<MergeCommand>(app);
}

}  // namespace mapray::cli
