#include "renderer/core/stderr_capture.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdio>

#include "renderer/core/text.h"

namespace mapray {

StderrCapture::StderrCapture() {
  std::fflush(stderr);
  capture_fd_ = memfd_create("mapray-stderr", MFD_CLOEXEC);  // a file in memory only
  if (capture_fd_ < 0) return;
  saved_fd_ = dup(STDERR_FILENO);
  if (saved_fd_ < 0 || dup2(capture_fd_, STDERR_FILENO) < 0) {
    if (saved_fd_ >= 0) close(saved_fd_);
    close(capture_fd_);
    saved_fd_ = capture_fd_ = -1;
  }
}

StderrCapture::~StderrCapture() {
  finish();
}

std::string StderrCapture::finish() {
  if (capture_fd_ < 0) return "";
  std::fflush(stderr);
  dup2(saved_fd_, STDERR_FILENO);
  close(saved_fd_);
  std::string text;
  char buffer[4096];
  lseek(capture_fd_, 0, SEEK_SET);
  for (ssize_t n; (n = read(capture_fd_, buffer, sizeof(buffer))) > 0 && text.size() < 65536;) {
    text.append(buffer, size_t(n));
  }
  close(capture_fd_);
  saved_fd_ = capture_fd_ = -1;
  return one_line(text);
}

}  // namespace mapray
