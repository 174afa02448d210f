#include "renderer/scene/toml_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include <glm/gtc/type_ptr.hpp>

namespace mapray {

FileLoc SourceMap::loc(const toml::source_region& region) const {
  FileLoc out{region.path ? *region.path : scene_path_, static_cast<int>(region.begin.line),
              static_cast<int>(region.begin.column)};
  if (out.file != scene_path_ && out.line == 1) {
    out.column = std::max(1, out.column - static_cast<int>(kOverrideValuePrefix.size()));
  }
  return out;
}

bool Range::contains(double x) const {
  if (nonzero && x == 0.0) return false;
  if (std::abs(x) < min_magnitude) return false;
  if (lo_open ? !(x > lo) : !(x >= lo)) return false;
  if (hi_open ? !(x < hi) : !(x <= hi)) return false;
  return true;
}

std::string Range::str() const {
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (min_magnitude > 0 && has_lo && has_hi && lo == -hi) {
    return "in [" + exact_decimal(lo) + ", " + exact_decimal(-min_magnitude) + "] or [" +
           exact_decimal(min_magnitude) + ", " + exact_decimal(hi) + "]";
  }
  if (has_lo && has_hi) {
    return std::string("in ") + (lo_open ? "(" : "[") + exact_decimal(lo) + ", " +
           exact_decimal(hi) + (hi_open ? ")" : "]");
  }
  if (has_lo) return (lo_open ? "> " : ">= ") + exact_decimal(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + exact_decimal(hi);
  return nonzero ? "nonzero" : "a number";
}

namespace {

// Levenshtein distance where swapping two neighbours also counts as one edit ("optimal string
// alignment"), so "rya" is one typo away from "ray".
size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t substitution = d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, substitution});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

}  // namespace

std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates) {
  const size_t limit = std::max<size_t>(2, word.size() / 3);
  std::optional<std::string> best;
  size_t best_distance = limit + 1;
  for (const std::string& candidate : candidates) {
    const size_t distance = edit_distance(word, candidate);
    // A "match" that rewrites half the word ("map" for "ray") is no hint at all.
    if (2 * distance > std::max(word.size(), candidate.size())) continue;
    if (distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  const std::optional<std::string> match = closest_match(word, candidates);
  return match ? "; did you mean '" + *match + "'?" : "";
}

std::string join(const std::vector<std::string>& items, std::string_view separator) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += separator;
    out += items[i];
  }
  return out;
}

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "table";
    case toml::node_type::array:
      return "array";
    case toml::node_type::string:
      return "string";
    case toml::node_type::integer:
      return "integer";
    case toml::node_type::floating_point:
      return "float";
    case toml::node_type::boolean:
      return "boolean";
    case toml::node_type::date:
      return "date";
    case toml::node_type::time:
      return "time";
    case toml::node_type::date_time:
      return "date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

std::string exact_decimal(double x) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return std::string(buffer, result.ptr);
}

TableReader::TableReader(const toml::table& table, std::string name, const SourceMap& sources,
                         FileLoc fallback)
    : table_(table), name_(std::move(name)), sources_(sources), loc_(std::move(fallback)) {
  if (table.source().begin.line > 0) loc_ = sources_.loc(table.source());
}

FileLoc TableReader::loc_of(std::string_view key) const {
  const toml::node* node = table_.get(key);
  return node ? loc_of(*node) : loc_;
}

void TableReader::note_key(std::string_view key) {
  if (std::find(known_keys_.begin(), known_keys_.end(), key) == known_keys_.end()) {
    known_keys_.emplace_back(key);
  }
}

const toml::node* TableReader::get(std::string_view key) {
  note_key(key);
  return table_.get(key);
}

const toml::node& TableReader::require(std::string_view key, std::string_view expected) {
  if (const toml::node* node = get(key)) return *node;
  // A near-miss that is present ("fiel" for "file") explains the missing key better.
  for (auto&& [present, value] : table_) {
    if (std::find(known_keys_.begin(), known_keys_.end(), present.str()) != known_keys_.end()) {
      continue;
    }
    if (closest_match(present.str(), {std::string(key)})) {
      fail(sources_.loc(present.source()), "unknown key '" + std::string(present.str()) + "' " +
                                               where() + "; did you mean '" + std::string(key) +
                                               "'?");
    }
  }
  std::string message = "missing required key '" + std::string(key) + "' " + where();
  if (!expected.empty()) message += "; expected " + std::string(expected);
  fail(loc_, message);
}

int64_t TableReader::as_integer(const toml::node& node, std::string_view what, int64_t lo,
                                int64_t hi) const {
  const auto* value = node.as_integer();
  if (!value) {
    fail(node, "expected an integer for " + std::string(what) + ", got " + type_name(node));
  }
  const int64_t x = value->get();
  if (x < lo || x > hi) {
    fail(node, std::string(what) + " must be in " + std::to_string(lo) + ".." + std::to_string(hi) +
                   ", got " + std::to_string(x));
  }
  return x;
}

double TableReader::as_number(const toml::node& node, std::string_view what, Range range) const {
  double x = 0.0;
  if (const auto* integer = node.as_integer()) {
    x = static_cast<double>(integer->get());
  } else if (const auto* floating = node.as_floating_point()) {
    x = floating->get();
  } else {
    fail(node, "expected a number for " + std::string(what) + ", got " + type_name(node));
  }
  if (!std::isfinite(x)) {
    fail(node, "value must be finite for " + std::string(what) + ", got " + exact_decimal(x));
  }
  // Values are stored as float: a finite double beyond float range is no better than inf.
  if (std::abs(x) > std::numeric_limits<float>::max()) {
    fail(node, "value is too large for " + std::string(what) + ", got " + exact_decimal(x));
  }
  if (!range.contains(x)) {
    fail(node, std::string(what) + " must be " + range.str() + ", got " + exact_decimal(x));
  }
  return x;
}

const std::string& TableReader::as_string(const toml::node& node, std::string_view what) const {
  const auto* value = node.as_string();
  if (!value) fail(node, "expected a string for " + std::string(what) + ", got " + type_name(node));
  return value->get();
}

const toml::array& TableReader::as_array(const toml::node& node, std::string_view key, size_t size,
                                         std::string_view element) const {
  const toml::array* array = node.as_array();
  const std::string expected = "expected an array of " + std::to_string(size) + " " +
                               std::string(element) + " for " + quote(key) + ", got ";
  if (!array) fail(node, expected + type_name(node));
  if (array->size() != size) fail(node, expected + "an array of " + std::to_string(array->size()));
  return *array;
}

int64_t TableReader::integer(std::string_view key, int64_t fallback, int64_t lo, int64_t hi) {
  return optional_integer(key, lo, hi).value_or(fallback);
}

std::optional<int64_t> TableReader::optional_integer(std::string_view key, int64_t lo, int64_t hi) {
  const toml::node* node = get(key);
  if (!node) return std::nullopt;
  return as_integer(*node, quote(key), lo, hi);
}

glm::ivec2 TableReader::ivec2(std::string_view key, glm::ivec2 fallback, int64_t lo, int64_t hi) {
  const toml::node* node = get(key);
  if (!node) return fallback;
  const toml::array& array = as_array(*node, key, 2, "integers");
  glm::ivec2 out;
  for (int i = 0; i < 2; ++i) {
    const std::string what = quote(std::string(key) + "[" + std::to_string(i) + "]");
    out[i] = static_cast<int>(as_integer(array[static_cast<size_t>(i)], what, lo, hi));
  }
  return out;
}

double TableReader::number(std::string_view key, double fallback, Range range) {
  const toml::node* node = get(key);
  return node ? as_number(*node, quote(key), range) : fallback;
}

bool TableReader::numbers(std::string_view key, int count, Range range, float* out) {
  const toml::node* node = get(key);
  if (!node) return false;
  const toml::array& array = as_array(*node, key, count, "numbers");
  for (int i = 0; i < count; ++i) {
    const std::string what = quote(std::string(key) + "[" + std::to_string(i) + "]");
    out[i] = static_cast<float>(as_number(array[static_cast<size_t>(i)], what, range));
  }
  return true;
}

glm::vec2 TableReader::vec2(std::string_view key, glm::vec2 fallback, Range range) {
  glm::vec2 out;
  return numbers(key, 2, range, glm::value_ptr(out)) ? out : fallback;
}

glm::vec3 TableReader::vec3(std::string_view key, glm::vec3 fallback, Range range) {
  if (range.lo == 0.0 && range.hi == 1.0) refuse_8bit_colour(key);
  glm::vec3 out;
  return numbers(key, 3, range, glm::value_ptr(out)) ? out : fallback;
}

void TableReader::refuse_8bit_colour(std::string_view key) {
  const toml::node* node = get(key);
  const toml::array* array = node ? node->as_array() : nullptr;
  if (!array || array->size() != 3) return;
  // Whole numbers up to 255, one of them at least 8: [1, 2, 1] is more likely a typo in a
  // linear colour than bytes, and gets the range's own error.
  double rgb[3];
  bool bytes = false;
  for (size_t i = 0; i < 3; ++i) {
    const std::optional<double> value = (*array)[i].value<double>();
    if (!value || *value < 0.0 || *value > 255.0 || *value != std::floor(*value)) return;
    rgb[i] = *value;
    bytes = bytes || *value >= 8.0;
  }
  if (!bytes) return;
  // The values a colour picker shows: sRGB-encoded bytes. The renderer's are linear.
  const auto linear = [](double byte) {
    const double c = byte / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  };
  const auto list = [](double a, double b, double c) {
    char text[96];
    std::snprintf(text, sizeof text, "[%.3g, %.3g, %.3g]", a, b, c);
    return std::string(text);
  };
  fail(*node, quote(key) + " " + list(rgb[0], rgb[1], rgb[2]) +
                  " looks like 8-bit values; colours here are linear, in [0, 1]: decoded from "
                  "sRGB that is " + list(linear(rgb[0]), linear(rgb[1]), linear(rgb[2])) +
                  " (divided by 255 without decoding: " +
                  list(rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0) + ")");
}

glm::vec4 TableReader::vec4(std::string_view key, glm::vec4 fallback, Range range) {
  glm::vec4 out;
  return numbers(key, 4, range, glm::value_ptr(out)) ? out : fallback;
}

std::vector<glm::vec3> TableReader::vec3_list(std::string_view key, size_t min_count,
                                              size_t max_count, Range range) {
  const toml::node* node = get(key);
  if (!node) return {};
  const toml::array* list = node->as_array();
  if (!list)
    fail(*node,
         "expected an array of [x, y, z] arrays for " + quote(key) + ", got " + type_name(*node));
  if (list->size() < min_count || list->size() > max_count) {
    fail(*node, quote(key) + " must have " + std::to_string(min_count) + " to " +
                    std::to_string(max_count) + " entries, got " + std::to_string(list->size()));
  }
  std::vector<glm::vec3> out;
  for (size_t i = 0; i < list->size(); ++i) {
    const std::string entry = std::string(key) + "[" + std::to_string(i) + "]";
    const toml::array& array = as_array((*list)[i], entry, 3, "numbers");
    glm::vec3 v;
    for (int k = 0; k < 3; ++k) {
      const std::string what = quote(entry + "[" + std::to_string(k) + "]");
      v[k] = static_cast<float>(as_number(array[static_cast<size_t>(k)], what, range));
    }
    out.push_back(v);
  }
  return out;
}

glm::vec3 TableReader::scalar_or_vec3(std::string_view key, glm::vec3 fallback, Range range) {
  const toml::node* node = get(key);
  if (!node) return fallback;
  if (node->is_array()) return vec3(key, fallback, range);
  if (!node->is_number()) {
    fail(*node, "expected a number or an array of 3 numbers for " + quote(key) + ", got " +
                    type_name(*node));
  }
  return glm::vec3(static_cast<float>(as_number(*node, quote(key), range)));
}

std::string TableReader::string(std::string_view key, std::string fallback) {
  const toml::node* node = get(key);
  return node ? as_string(*node, quote(key)) : fallback;
}

bool TableReader::boolean(std::string_view key, bool fallback) {
  const toml::node* node = get(key);
  if (!node) return fallback;
  if (!node->is_boolean())
    fail(*node, "expected true or false for " + quote(key) + ", got " + type_name(*node));
  return node->as_boolean()->get();
}

std::string TableReader::required_string(std::string_view key) {
  return as_string(require(key, "a string"), quote(key));
}

std::optional<TableReader> TableReader::table(std::string_view key) {
  const toml::node* node = get(key);
  if (!node) return std::nullopt;
  const toml::table* sub = node->as_table();
  if (!sub) fail(*node, "expected a table for " + quote(key) + ", got " + type_name(*node));
  const std::string sub_name = name_.empty() ? std::string(key) : name_ + "." + std::string(key);
  return TableReader(*sub, sub_name, sources_, loc_);
}

namespace {
thread_local KeyRecording* active_recording = nullptr;
}  // namespace

KeyRecording::KeyRecording() : outer_(active_recording) { active_recording = this; }
KeyRecording::~KeyRecording() { active_recording = outer_; }

void TableReader::finish() const {
  if (active_recording) active_recording->tables_.push_back({name_, known_keys_});
  const toml::key* first = nullptr;
  for (auto&& [key, value] : table_) {
    if (std::find(known_keys_.begin(), known_keys_.end(), key.str()) != known_keys_.end()) {
      continue;
    }
    const auto& a = key.source().begin;
    if (!first || a.line < first->source().begin.line ||
        (a.line == first->source().begin.line && a.column < first->source().begin.column)) {
      first = &key;
    }
  }
  if (!first) return;
  std::string message = "unknown key '" + std::string(first->str()) + "' " + where();
  const std::string hint = did_you_mean(first->str(), known_keys_);
  if (!hint.empty()) {
    message += hint;
  } else if (known_keys_.empty()) {
    message += "; this table takes no keys";
  } else {
    message += "; expected one of: " + join(known_keys_);
  }
  if (first->source().begin.line > 0) fail(sources_.loc(first->source()), message);
  fail(loc_of(first->str()), message);
}

std::string TableReader::quote(std::string_view key) {
  // Appended piecewise: "'" + std::string(key) trips a GCC 12 -Wrestrict false positive.
  std::string out;
  out.reserve(key.size() + 2);
  out += '\'';
  out += key;
  out += '\'';
  return out;
}

void TableReader::fail(const toml::node& node, const std::string& message) const {
  fail(loc_of(node), message);
}

void TableReader::fail(const FileLoc& loc, const std::string& message) const {
  // A node without a source (made by a `--set`) is located by its table.
  throw SceneError(loc.line > 0 ? loc : loc_, message);
}

void TableReader::fail_choice(const toml::node& node, std::string_view key, const std::string& word,
                              const std::vector<std::string>& names) const {
  std::vector<std::string> quoted;
  for (const std::string& name : names) quoted.push_back("\"" + name + "\"");
  std::string message = quote(key) + " must be one of " + join(quoted) + ", got \"" + word + "\"";
  if (const std::optional<std::string> match = closest_match(word, names)) {
    message += "; did you mean \"" + *match + "\"?";
  }
  fail(node, message);
}

}  // namespace mapray
