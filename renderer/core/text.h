// Small string helpers for messages, reports and CSV.
#pragma once

#include <cstdint>
#include <string>

namespace mapray {

// Without leading and trailing white space.
std::string trim(const std::string& text);

// Library messages (OIIO, tinygltf) can span lines or quote whole buffers; an error is one line
// of at most max_length characters. An empty message becomes `fallback`.
std::string one_line(std::string message, const std::string& fallback = "",
                     size_t max_length = 240);

// printf-formatted, with "inf", "-inf" and "nan" spelt out the same on every platform.
std::string format_number(double value, const char* format = "%.6g");

// "1.5 GiB", "640.0 MiB", "512 B": powers of 1024 with `decimals` digits after the point.
std::string format_bytes(uint64_t bytes, int decimals = 1);

// Creates the folder `path` (and its parents) unless it exists. Throws IoError naming it.
void create_output_folder(const std::string& path);

// Writes text to a temporary beside path (temporary_file.h), then renames it over path, so a
// failure or an interrupt leaves no partial file. Throws IoError.
void write_text_file_atomic(const std::string& path, const std::string& text);

}  // namespace mapray
