#include "tests/fuzz/scene_mutator.h"

#include <algorithm>
#include <cctype>
#include <iterator>
#include <set>

#include "tests/fuzz/fuzz_random.h"

namespace mapray::fuzz {

namespace {

// clang-format off
// Values at the edges of what the loader accepts, and just past them.
const std::vector<std::string> kNumbers = {
    "0", "-0", "1", "-1", "0.5", "1e-45", "1e-38", "3.4e38", "3.5e38", "-3.4e38", "1e308",
    "inf", "-inf", "nan", "16384", "16385", "65536", "65537", "2147483647", "-2147483648",
    "4294967296", "9223372036854775807", "-9223372036854775808", "1e7", "1.0000001e7", "1e-7",
    "2048", "64", "[0, 0, 0]", "[1e30, 1e30]", "[3e38, 3e38, 3e38]", "[0, 1]", "[1, 0, 0]",
    "[]", "{}", "true", "\"\""};

// Structure the parser must reject (or survive).
const std::vector<std::string> kFragments = {
    "[", "]", "[[", "]]", "{", "}", "\"", "'", "\"\"\"", "'''", ".", "=", "\n", "#", "\\",
    std::string(1, '\0'), "\xff", "\xc3\x28", ",", " = ", "\\u0000", "\\u001b[31m", "\r\n"};

const std::vector<std::string> kOptionNames = {
    "ray", "map", "hybrid", "volume", "planar", "projective", "zpass", "zfail", "pcf", "pcss",
    "none", "nearest", "bilinear", "trilinear", "ewa", "point", "box", "cones", "differentials",
    "orthographic", "perspective", "diffuse", "mirror", "plane", "sphere", "cylinder", "mesh",
    "image", "checkerboard", "constant", "spot", "rect", "directional", "srgb", "linear", "auto",
    "clamp", "repeat", "", "a.b", "../../etc/passwd"};
// clang-format on

std::vector<std::string> collect_keys(const std::vector<SeedScene>& seeds) {
  std::set<std::string> keys;
  for (const SeedScene& seed : seeds) {
    size_t start = 0;
    while (start < seed.text.size()) {
      size_t end = seed.text.find('\n', start);
      if (end == std::string::npos) end = seed.text.size();
      const std::string line = seed.text.substr(start, end - start);
      const size_t equals = line.find('=');
      if (equals != std::string::npos && line[0] != '#' && line[0] != '[') {
        std::string key = line.substr(0, equals);
        key.erase(key.find_last_not_of(" \t") + 1);
        if (!key.empty()) keys.insert(key);
      }
      start = end + 1;
    }
  }
  return {keys.begin(), keys.end()};
}

// Where each line of `text` starts.
std::vector<size_t> line_starts(const std::string& text) {
  std::vector<size_t> starts = {0};
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n' && i + 1 < text.size()) starts.push_back(i + 1);
  }
  return starts;
}

size_t line_end(const std::string& text, size_t start) {
  const size_t end = text.find('\n', start);
  return end == std::string::npos ? text.size() : end + 1;
}

// The spans of number-like tokens (digits, signs, dots, exponents) outside strings.
std::vector<std::pair<size_t, size_t>> number_spans(const std::string& text) {
  std::vector<std::pair<size_t, size_t>> spans;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') in_string = !in_string;
    if (in_string || !(c >= '0' && c <= '9')) continue;
    size_t begin = i;
    if (begin > 0 && (text[begin - 1] == '-' || text[begin - 1] == '+')) --begin;
    size_t end = i;
    while (end < text.size() &&
           (std::isdigit(static_cast<unsigned char>(text[end])) || text[end] == '.' ||
            text[end] == 'e' || text[end] == 'E' || text[end] == '_' ||
            ((text[end] == '-' || text[end] == '+') &&
             (text[end - 1] == 'e' || text[end - 1] == 'E')))) {
      ++end;
    }
    spans.emplace_back(begin, end);
    i = end;
  }
  return spans;
}

// The spans of "double-quoted" strings, quotes included.
std::vector<std::pair<size_t, size_t>> string_spans(const std::string& text) {
  std::vector<std::pair<size_t, size_t>> spans;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '"') continue;
    const size_t close = text.find('"', i + 1);
    if (close == std::string::npos || text.find('\n', i) < close) continue;
    spans.emplace_back(i, close + 1);
    i = close;
  }
  return spans;
}

// A line nesting `depth` levels deep, as a dotted key, a table header, an array of tables, an
// inline table or an array.
std::string nested_line(Random& random) {
  static const int kDepths[] = {63, 64, 65, 255, 256, 257, 3000, 60000};
  const int depth = kDepths[random.below(std::size(kDepths))];
  std::string dotted = "a";
  for (int i = 1; i < depth; ++i) dotted += ".a";
  auto repeat = [](const std::string& s, int n) {
    std::string out;
    for (int i = 0; i < n; ++i) out += s;
    return out;
  };
  switch (random.below(5)) {
    case 0:
      return dotted + " = 1\n";
    case 1:
      return "[" + dotted + "]\n";
    case 2:
      return "[[" + dotted + "]]\n";
    case 3:
      return "x = " + repeat("{a = ", depth) + "1" + repeat("}", depth) + "\n";
    default:
      return "x = " + repeat("[", depth) + repeat("]", depth) + "\n";
  }
}

}  // namespace

SceneMutator::SceneMutator(std::vector<SeedScene> seeds, HostileFiles files)
    : seeds_(std::move(seeds)), keys_(collect_keys(seeds_)), strings_(kOptionNames) {
  for (const std::string& path : files.paths) strings_.push_back(path);
}

Mutant SceneMutator::mutate(uint64_t seed, uint64_t index) const {
  Random random(seed, index);
  Mutant mutant;
  mutant.seed_index = random.below(seeds_.size());
  std::string& text = mutant.text;
  text = seeds_[mutant.seed_index].text;
  const int mutations = 1 + int(random.below(4));
  for (int m = 0; m < mutations && !text.empty(); ++m) {
    const std::vector<size_t> lines = line_starts(text);
    switch (random.below(10)) {
      case 0: {  // one bit flipped
        text[random.below(text.size())] ^= char(1u << random.below(8));
        break;
      }
      case 1: {  // a fragment of TOML syntax inserted anywhere
        text.insert(random.below(text.size() + 1), random.pick(kFragments));
        break;
      }
      case 2: {  // a span deleted
        const size_t at = random.below(text.size());
        text.erase(at, 1 + random.below(std::min<size_t>(64, text.size() - at)));
        break;
      }
      case 3: {  // a line duplicated (a duplicate key or table)
        const size_t start = random.pick(lines);
        text.insert(start, text.substr(start, line_end(text, start) - start));
        break;
      }
      case 4: {  // a line removed
        const size_t start = random.pick(lines);
        text.erase(start, line_end(text, start) - start);
        break;
      }
      case 5: {  // a line spliced in from another seed
        const std::string& other = seeds_[random.below(seeds_.size())].text;
        const size_t start = random.pick(line_starts(other));
        text.insert(random.pick(lines), other.substr(start, line_end(other, start) - start));
        break;
      }
      case 6: {  // a number replaced by an edge value
        const auto spans = number_spans(text);
        if (spans.empty()) break;
        const auto [begin, end] = random.pick(spans);
        text.replace(begin, end - begin, random.pick(kNumbers));
        break;
      }
      case 7: {  // a string replaced by an option name or a hostile path
        const auto spans = string_spans(text);
        if (spans.empty()) break;
        const auto [begin, end] = random.pick(spans);
        text.replace(begin, end - begin, "\"" + random.pick(strings_) + "\"");
        break;
      }
      case 8: {  // keys or values nested around the parsers' bounds, or far past them
        text.insert(random.pick(lines), nested_line(random));
        break;
      }
      default: {  // a known key set to an edge value, where another key was
        const std::string line =
            random.pick(keys_) + " = " +
            (random.below(3) == 0 ? "\"" + random.pick(strings_) + "\"" : random.pick(kNumbers)) +
            "\n";
        text.insert(random.pick(lines), line);
        break;
      }
    }
  }
  return mutant;
}

}  // namespace mapray::fuzz
