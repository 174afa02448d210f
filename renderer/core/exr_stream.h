// What mapray's own EXR writers share (part files: renderer/parts/part_exr.cpp; images:
// exr_codec.cpp): slices over interleaved pixels, and an output stream that reports every
// failure.
#pragma once

#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfIO.h>
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "renderer/core/errors.h"

namespace mapray {

// Slices over interleaved pixels: channel c of pixel (x, y) at samples[(y * width + x) *
// channels + c]. OpenEXR's slices take a writable base even for writing.
template <typename Sample>
Imf::FrameBuffer interleaved(const std::vector<std::string>& channels, const Sample* samples,
                             Imf::PixelType type, int width) {
  Imf::FrameBuffer frame;
  const size_t pixel_bytes = sizeof(Sample) * channels.size();
  for (size_t c = 0; c < channels.size(); ++c) {
    char* base = reinterpret_cast<char*>(const_cast<Sample*>(samples + c));
    frame.insert(channels[c], Imf::Slice(type, base, pixel_bytes, pixel_bytes * size_t(width)));
  }
  return frame;
}

// An OpenEXR output stream on a file descriptor that keeps the first error it meets. OpenEXR
// writes the line-offset table from OutputFile's destructor and swallows what that throws, and
// std::ofstream's last buffer is flushed by its destructor unchecked: on a full disk either
// would leave a truncated file behind a successful exit. finish() reports every write, the
// fsync and the close.
class CheckedFileStream : public Imf::OStream {
 public:
  // Creates `path` (which must not exist); `target` names the file in messages, `noun` says
  // what it is ("cannot write the part: ...").
  CheckedFileStream(const std::string& path, const std::string& target,
                    const char* noun = "part")
      : Imf::OStream(path.c_str()),
        target_(target),
        noun_(noun),
        fd_(open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666)) {
    if (fd_ < 0) throw IoError(target_, "cannot create " + path + ": " + std::strerror(errno));
    buffer_.reserve(kBufferBytes);
  }
  ~CheckedFileStream() override {
    if (fd_ >= 0) close(fd_);
  }

  void write(const char c[], int n) override {
    check();
    buffer_.insert(buffer_.end(), c, c + n);
    position_ += uint64_t(n);
    if (buffer_.size() >= kBufferBytes) flush();
    check();
  }
  uint64_t tellp() override { return position_; }
  void seekp(uint64_t pos) override {
    flush();
    if (error_.empty() && lseek(fd_, off_t(pos), SEEK_SET) < 0) record("cannot seek");
    check();
    position_ = pos;
  }

  // Everything written (on the disk too when `sync`) and closed; throws IoError with the first
  // failure.
  void finish(bool sync = true) {
    flush();
    check();
    if (sync && fsync(fd_) != 0) record("cannot sync");
    const int fd = fd_;
    fd_ = -1;
    if (close(fd) != 0 && error_.empty()) record("cannot close");
    check();
  }

 private:
  static constexpr size_t kBufferBytes = size_t(1) << 20;

  void record(const char* what) {
    if (error_.empty()) error_ = std::string(what) + " the " + noun_ + ": " + std::strerror(errno);
  }
  void check() const {
    if (!error_.empty()) throw IoError(target_, error_);
  }
  // Writes the buffer out, short writes and interruptions included; records a failure.
  void flush() {
    size_t done = 0;
    while (error_.empty() && done < buffer_.size()) {
      const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
      if (n > 0) {
        done += size_t(n);
      } else if (n == 0 || errno != EINTR) {
        if (n == 0) errno = EIO;
        record("cannot write");
      }
    }
    buffer_.clear();
  }

  std::string target_;
  std::string noun_;
  int fd_;
  std::vector<char> buffer_;
  uint64_t position_ = 0;
  std::string error_;
};

}  // namespace mapray
