// Whole files in and out, for the fuzzers' inputs.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace mapray::fuzz {

inline std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

inline void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

}  // namespace mapray::fuzz
