#include "renderer/cli/option_forms.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "renderer/core/errors.h"
#include "renderer/pipeline/memory_budget.h"

namespace mapray::cli {

namespace {

// Each reads a whole text or gives nothing: a trailing character after the form fails sscanf's
// count.
std::optional<RenderUnit> read_band(const std::string& text) {
  RenderUnit unit;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &unit.tile, &unit.tiles, &tail) != 2 ||
      unit.tiles < 1 || unit.tile < 0 || unit.tile >= unit.tiles)
    return std::nullopt;
  return unit;
}

std::optional<SampleRange> read_sample_range(const std::string& text) {
  SampleRange range;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d:%d%c", &range.begin, &range.end, &tail) != 2 ||
      range.begin < 0 || range.end <= range.begin)
    return std::nullopt;
  return range;
}

std::optional<SweepOptions::Units> read_unit_range(const std::string& text) {
  SweepOptions::Units units;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d%c", &units.first, &tail) == 1 && units.first >= 0)
    return SweepOptions::Units{units.first, units.first + 1};
  const std::optional<SampleRange> range = read_sample_range(text);
  if (!range) return std::nullopt;
  return SweepOptions::Units{range->begin, range->end};
}

std::optional<PixelRegion> read_region(const std::string& text) {
  PixelRegion r;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d,%d,%d,%d%c", &r.x0, &r.y0, &r.x1, &r.y1, &tail) != 4 ||
      r.x0 < 0 || r.y0 < 0 || r.x1 <= r.x0 || r.y1 <= r.y0)
    return std::nullopt;
  return r;
}

// A validator refusing what `read` does not read, with "TEXT: expected EXPECTED" (CLI11 puts
// the option's name in front).
template <typename T>
CLI::Validator form(std::optional<T> (*read)(const std::string&), const std::string& expected) {
  return CLI::Validator(
      [read, expected](std::string& text) {
        return read(text) ? std::string() : text + ": expected " + expected;
      },
      "");
}

template <typename T>
T value_of_form(std::optional<T> (*read)(const std::string&), const std::string& text) {
  const std::optional<T> value = read(text);
  if (!value) throw std::logic_error("an option value its validator should have refused: " + text);
  return *value;
}

}  // namespace

CLI::Validator band_form() { return form(read_band, "I/N with 0 <= I < N"); }

CLI::Validator sample_range_form() { return form(read_sample_range, "A:B with 0 <= A < B"); }

CLI::Validator unit_range_form() {
  return form(read_unit_range, "K or A:B with 0 <= A < B (units A..B-1)");
}

CLI::Validator region_form() {
  return form(read_region, "X0,Y0,X1,Y1 in pixels with 0 <= X0 < X1 and 0 <= Y0 < Y1");
}

CLI::Validator byte_size_form() {
  return CLI::Validator(
      [](std::string& text) {
        try {
          parse_byte_size(text);
          return std::string();
        } catch (const UsageError& e) {
          return text + ": " + e.what();
        }
      },
      "");
}

CLI::Validator file_ending(const std::string& extension) {
  return CLI::Validator(
      [extension](std::string& path) {
        return std::filesystem::path(path).extension() == extension
                   ? std::string()
                   : path + ": the file must end in " + extension;
      },
      "");
}

RenderUnit band_of(const std::string& text) { return value_of_form(read_band, text); }

SampleRange sample_range_of(const std::string& text) {
  return value_of_form(read_sample_range, text);
}

SweepOptions::Units unit_range_of(const std::string& text) {
  return value_of_form(read_unit_range, text);
}

PixelRegion region_of(const std::string& text) { return value_of_form(read_region, text); }

}  // namespace mapray::cli
