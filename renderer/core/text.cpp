#include "renderer/core/text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "renderer/core/errors.h"
#include "renderer/core/temporary_file.h"

namespace mapray {

std::string trim(const std::string& text) {
  const char* space = " \t\r\n";
  const size_t begin = text.find_first_not_of(space);
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(space) - begin + 1);
}

std::string one_line(std::string message, const std::string& fallback, size_t max_length) {
  std::replace(message.begin(), message.end(), '\n', ' ');
  message = trim(message);
  if (message.empty()) return fallback;
  if (message.size() > max_length) message = message.substr(0, max_length) + "...";
  return message;
}

std::string format_number(double value, const char* format) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (std::isnan(value)) return "nan";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

std::string format_bytes(uint64_t bytes, int decimals) {
  static const char* kUnits[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB"};
  double value = double(bytes);
  int unit = 0;
  while (value >= 1024.0 && unit < 5) {
    value /= 1024.0;
    ++unit;
  }
  char text[64];
  if (unit == 0) {
    std::snprintf(text, sizeof(text), "%llu B", static_cast<unsigned long long>(bytes));
  } else {
    std::snprintf(text, sizeof(text), "%.*f %s", decimals, value, kUnits[unit]);
  }
  return text;
}

void create_output_folder(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw IoError(path, "cannot create the folder: " + ec.message());
}

void write_text_file_atomic(const std::string& path, const std::string& text) {
  TemporaryFile temporary(unique_temporary_name(path, "tmp"));
  {
    std::ofstream out(temporary.path(), std::ios::binary | std::ios::trunc);
    if (!out) throw IoError(path, "cannot open " + temporary.path() + " for writing");
    out.write(text.data(), std::streamsize(text.size()));
    out.flush();
    if (!out) throw IoError(path, "write failed");
  }
  temporary.commit(path);
}

}  // namespace mapray
