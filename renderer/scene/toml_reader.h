// Typed, range-checked reads of one TOML table that remember which keys were asked for, so
// that a key left over at the end (a typo, a key another type would use) is a SceneError with
// a did-you-mean instead of a silently rendered default.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <toml++/toml.h>
#include <glm/glm.hpp>

#include "renderer/core/errors.h"
#include "renderer/core/named_values.h"

namespace mapray {

// A `--set path=value` is parsed as the TOML document `v = value`; columns reported for it
// are counted from the start of `value`, so this prefix is subtracted.
inline constexpr std::string_view kOverrideValuePrefix = "v = ";

// Turns toml++ source regions into FileLocs. Nodes parsed from the scene file carry its path;
// anything else came from a `--set` argument (source "--set path"), whose columns are shifted
// back by kOverrideValuePrefix.
class SourceMap {
 public:
  explicit SourceMap(std::string scene_path) : scene_path_(std::move(scene_path)) {}

  FileLoc loc(const toml::source_region& region) const;

 private:
  std::string scene_path_;
};

// The accepted interval of a number, for checks and for messages ("must be in (0, 180)").
struct Range {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;
  bool hi_open = false;
  bool nonzero = false;
  double min_magnitude = 0.0;  // |x| >= min_magnitude as well

  static Range any() { return {}; }
  static Range at_least(double lo) { return {lo, kInf, false, false, false}; }
  static Range above(double lo) { return {lo, kInf, true, false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false, false}; }
  static Range open(double lo, double hi) { return {lo, hi, true, true, false}; }
  // (lo, hi]
  static Range above_up_to(double lo, double hi) { return {lo, hi, true, false, false}; }
  static Range non_zero() { return {-kInf, kInf, false, false, true}; }
  // lo <= |x| <= hi, either sign.
  static Range magnitude(double lo, double hi) { return {-hi, hi, false, false, lo > 0, lo}; }

  bool contains(double x) const;
  // "in [0, 1]", ">= 0", "> 0", "in (0, 1]", "nonzero", "in [-2, -1] or [1, 2]"
  std::string str() const;
};

// The name among `candidates` closest to `word`, if any is close: at most 2 edits (or a third of
// the length for long words), an edit being an insertion, deletion, substitution or swap of
// neighbours, and never more edits than half the word.
std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates);
// "; did you mean 'x'?" or "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);
// "a, b, c"
std::string join(const std::vector<std::string>& items, std::string_view separator = ", ");
// "string", "integer", "float", "array", ...
std::string type_name(const toml::node& node);
// Shortest decimal that reads back as `x` (for messages).
std::string exact_decimal(double x);

// The keys one table accepted, as its reader's finish() saw them.
struct AcceptedKeys {
  std::string table;  // dotted path: "lights.key.shadow"; "" for the document root
  std::vector<std::string> keys;
};

// While one is alive, every TableReader::finish() on this thread appends its table's accepted
// keys: what the scene reference must document (tests/docs/docs_keys_test.cpp checks that it does).
class KeyRecording {
 public:
  KeyRecording();
  ~KeyRecording();
  KeyRecording(const KeyRecording&) = delete;
  KeyRecording& operator=(const KeyRecording&) = delete;

  const std::vector<AcceptedKeys>& tables() const { return tables_; }

 private:
  friend class TableReader;
  std::vector<AcceptedKeys> tables_;
  KeyRecording* outer_;
};

class TableReader {
 public:
  // `name` is the dotted path of the table ("lights.key"); `fallback` locates it when the
  // table has no source (the document root, or a table made by a `--set`).
  TableReader(const toml::table& table, std::string name, const SourceMap& sources,
              FileLoc fallback);

  const std::string& name() const { return name_; }
  // "in [lights.key]", or "at the top level" for the document root.
  std::string where() const { return name_.empty() ? "at the top level" : "in [" + name_ + "]"; }
  FileLoc loc() const { return loc_; }
  FileLoc loc_of(const toml::node& node) const { return sources_.loc(node.source()); }
  // Where `key`'s value was written, or the table's position when it is absent.
  FileLoc loc_of(std::string_view key) const;

  // The value at `key` (nullptr when absent); marks the key as known.
  const toml::node* get(std::string_view key);
  // Same, but a missing key is an error at the table's position; `expected` says what to write.
  const toml::node& require(std::string_view key, std::string_view expected = {});

  int64_t integer(std::string_view key, int64_t fallback, int64_t lo, int64_t hi);
  std::optional<int64_t> optional_integer(std::string_view key, int64_t lo, int64_t hi);
  glm::ivec2 ivec2(std::string_view key, glm::ivec2 fallback, int64_t lo, int64_t hi);
  double number(std::string_view key, double fallback, Range range);
  glm::vec2 vec2(std::string_view key, glm::vec2 fallback, Range range);
  // A colour (`range` [0, 1]) written as 8-bit values ([200, 120, 40]) is refused with its
  // linear values.
  glm::vec3 vec3(std::string_view key, glm::vec3 fallback, Range range);
  glm::vec4 vec4(std::string_view key, glm::vec4 fallback, Range range);
  // An array of min_count..max_count 3-arrays (a colour ramp); empty when absent.
  std::vector<glm::vec3> vec3_list(std::string_view key, size_t min_count, size_t max_count,
                                   Range range);
  // A scalar (all three components equal: grey, uniform) or a 3-array.
  glm::vec3 scalar_or_vec3(std::string_view key, glm::vec3 fallback, Range range);
  std::string string(std::string_view key, std::string fallback);
  std::string required_string(std::string_view key);
  bool boolean(std::string_view key, bool fallback);

  // A string that must be one of `choices` (by name), as its value.
  template <typename T>
  using Choices = NamedValues<T>;
  template <typename T>
  T choice(std::string_view key, T fallback, const Choices<T>& choices) {
    const toml::node* node = get(key);
    if (!node) return fallback;
    return pick(*node, key, choices);
  }
  template <typename T>
  T required_choice(std::string_view key, const Choices<T>& choices) {
    return pick(require(key, "one of: " + quoted_names(choices)), key, choices);
  }

  // The sub-table at `key`, inline (`k = { ... }`) or not (`[name.k]`); nullopt when absent.
  std::optional<TableReader> table(std::string_view key);

  // Throws on the first key (in document order) that was never asked for.
  void finish() const;

  // Checks of one node, named `what` in messages ("'size[1]'").
  int64_t as_integer(const toml::node& node, std::string_view what, int64_t lo, int64_t hi) const;
  double as_number(const toml::node& node, std::string_view what, Range range) const;
  const std::string& as_string(const toml::node& node, std::string_view what) const;

  [[noreturn]] void fail(const toml::node& node, const std::string& message) const;
  [[noreturn]] void fail(const FileLoc& loc, const std::string& message) const;

 private:
  template <typename T>
  static std::string quoted_names(const Choices<T>& choices) {
    std::vector<std::string> names;
    for (const auto& [name, value] : choices) names.push_back("\"" + std::string(name) + "\"");
    return join(names);
  }
  template <typename T>
  T pick(const toml::node& node, std::string_view key, const Choices<T>& choices) const {
    const std::string& word = as_string(node, quote(key));
    std::vector<std::string> names;
    for (const auto& [name, value] : choices) {
      if (name == word) return value;
      names.emplace_back(name);
    }
    fail_choice(node, key, word, names);
  }
  [[noreturn]] void fail_choice(const toml::node& node, std::string_view key,
                                const std::string& word,
                                const std::vector<std::string>& names) const;
  static std::string quote(std::string_view key);
  const toml::array& as_array(const toml::node& node, std::string_view key, size_t size,
                              std::string_view element) const;
  void note_key(std::string_view key);
  // The array of `count` numbers at `key` into out (each checked against range); false when the
  // key is absent.
  bool numbers(std::string_view key, int count, Range range, float* out);
  void refuse_8bit_colour(std::string_view key);

  const toml::table& table_;
  std::string name_;
  const SourceMap& sources_;
  FileLoc loc_;
  std::vector<std::string> known_keys_;
};

}  // namespace mapray
