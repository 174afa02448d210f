// Outputs are written under a temporary name and renamed into place, so a reader never sees a
// half-written file; this makes the temporary go away on every path out: an exception (the
// destructor), and SIGINT, SIGTERM or SIGHUP (a handler removes every temporary in progress
// before the signal ends the process as it would have).
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace mapray {

// Installs the signal handlers (not over a signal the process ignores); the command line's
// main calls it once.
void install_interrupt_cleanup();

// A name beside `target` that no other writer uses: "out.exr" → "out.PID-N.TAG.exr" (the
// extension stays last, as image writers choose the format from it).
std::string unique_temporary_name(const std::string& target, const std::string& tag);

// One temporary file beside its target, registered for removal until it is committed.
class TemporaryFile {
 public:
  // `path` is where the temporary is written; nothing is created here.
  explicit TemporaryFile(std::string path);
  ~TemporaryFile();  // removes the file unless committed
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  const std::string& path() const { return path_; }
  // Renames the temporary to `target`. Throws IoError naming target; the temporary is then
  // removed.
  void commit(const std::string& target);

 private:
  std::string path_;
  int slot_ = -1;  // in the signal handler's registry; -1 when the registry was full
  bool committed_ = false;
};

// Files that appear together or not at all (an image and its --lod-png): each is written to
// the temporary path add() returns, and commit() renames them all into place. Until then a
// failure or an interrupt leaves none of them.
class OutputGroup {
 public:
  // The temporary to write for `target`: unique_temporary_name(target, "part").
  std::string add(const std::string& target);
  // Renames every file in the order added. Throws IoError; a file already renamed then stays
  // (renames within a folder fail only when the folder itself goes away).
  void commit();

 private:
  struct Output {
    std::string target;
    std::unique_ptr<TemporaryFile> temporary;
  };
  std::vector<Output> outputs_;
};

}  // namespace mapray
