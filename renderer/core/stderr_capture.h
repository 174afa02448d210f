// Libraries that print to stderr themselves (libpng's "libpng error: ..." from inside
// OpenImageIO) would put their line before mapray's own `file:line:col` message. While a
// capture is alive, whatever the process writes to stderr goes to a temporary file instead;
// the caller decides what of it to show (as a warning, or inside its own error).
#pragma once

#include <string>

namespace mapray {

// The redirection is process-wide: it is meant for reads that run while no other thread writes
// to stderr (images and meshes are read while the scene is built, before the frame's threads
// and progress bar start).
class StderrCapture {
 public:
  StderrCapture();   // captures nothing when stderr cannot be redirected
  ~StderrCapture();  // restores stderr
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  // Restores stderr and returns what was written meanwhile, as one line (text.h one_line).
  std::string finish();

 private:
  int saved_fd_ = -1;
  int capture_fd_ = -1;
};

}  // namespace mapray
