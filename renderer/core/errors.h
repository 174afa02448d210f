// Typed errors of the library. Only the CLI's main turns them into messages and exit codes.
#pragma once

#include <stdexcept>
#include <string>

namespace mapray {

// `text` with every control byte (NUL, ESC, newline...) spelt as \xNN: a message may quote a
// scene's string, and such bytes would cut it short (NUL) or reach the terminal raw (escape
// sequences).
inline std::string printable(const std::string& text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte != 0x7f) {
      out += c;
    } else {
      out += "\\x";
      out += kHex[byte >> 4];
      out += kHex[byte & 0xf];
    }
  }
  return out;
}

// Where a value came from: a scene file (or a `--set` override) and its 1-based line/column.
struct FileLoc {
  std::string file;
  int line = 0;
  int column = 0;

  std::string str() const {
    if (line <= 0) return file;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
  }
};

// A scene that cannot be rendered as written: exit code 2.
class SceneError : public std::runtime_error {
 public:
  SceneError(FileLoc loc, const std::string& message)
      : std::runtime_error(printable(loc.str() + ": error: " + message)),
        loc_(std::move(loc)),
        message_(message) {}
  const FileLoc& loc() const { return loc_; }
  const std::string& message() const { return message_; }

 private:
  FileLoc loc_;
  std::string message_;
};

// Bad command-line usage: exit code 2.
class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& message) : std::runtime_error(printable(message)) {}
};

// A file that cannot be read or written, named by path: exit code 1 unless it is a scene input.
class IoError : public std::runtime_error {
 public:
  IoError(const std::string& path, const std::string& message)
      : std::runtime_error(printable(path + ": error: " + message)),
        path_(path),
        message_(message) {}
  const std::string& path() const { return path_; }
  const std::string& message() const { return message_; }

 private:
  std::string path_;
  std::string message_;
};

// Embree or another library failed at run time: exit code 1.
class RuntimeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mapray
