#include "renderer/core/input_file.h"

#include <filesystem>
#include <fstream>

#include "renderer/core/errors.h"

namespace mapray {

namespace fs = std::filesystem;

namespace {

const char* special_file_name(fs::file_type type) {
  switch (type) {
    case fs::file_type::fifo:
      return "a FIFO";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a file";
  }
}

}  // namespace

std::optional<std::string> not_a_regular_file(const std::string& path) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);  // follows symbolic links
  if (!fs::exists(status)) return std::string("no such file");
  if (fs::is_directory(status)) return std::string("it is a directory");
  if (!fs::is_regular_file(status)) {
    return "it is not a regular file (" + std::string(special_file_name(status.type())) + ")";
  }
  return std::nullopt;
}

std::vector<unsigned char> read_regular_file(const std::string& path, uint64_t max_bytes) {
  if (const auto reason = not_a_regular_file(path)) throw IoError(path, "cannot read: " + *reason);
  std::error_code error;
  const uint64_t size = fs::file_size(path, error);
  if (error) throw IoError(path, "cannot read: " + error.message());
  if (size > max_bytes) {
    throw IoError(path, "cannot read: the file has " + std::to_string(size) +
                            " bytes, more than the limit of " + std::to_string(max_bytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path, "cannot open the file");
  std::vector<unsigned char> bytes(size);
  in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size));
  if (uint64_t(in.gcount()) != size) throw IoError(path, "cannot read the whole file");
  return bytes;
}

}  // namespace mapray
