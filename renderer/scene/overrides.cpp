#include "renderer/scene/overrides.h"

#include <algorithm>
#include <sstream>
#include <string_view>

#include "renderer/core/errors.h"
#include "renderer/scene/toml_depth.h"
#include "renderer/scene/toml_reader.h"

namespace mapray {

namespace {

// The TOML basic string that reads back as `text`.
std::string toml_quote(std::string_view text) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (byte < 0x20 || byte == 0x7f) {
      out += "\\u00";
      out += kHex[byte >> 4];
      out += kHex[byte & 0xf];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// `v = value` parsed with source "--set path"; the nodes keep that source for messages.
toml::table parse_override_value(const std::string& value, const std::string& source) {
  const std::string prefix(kOverrideValuePrefix);
  check_key_depth(value, source);
  try {
    toml::table parsed = toml::parse(prefix + value, std::string_view(source));
    if (parsed.size() == 1 && parsed.contains("v")) return parsed;
  } catch (const toml::parse_error&) {
    // Not TOML: a bare word such as `ray`, taken as a string below.
  }
  try {
    return toml::parse(prefix + toml_quote(value), std::string_view(source));
  } catch (const toml::parse_error& error) {
    throw SceneError(FileLoc{source, 1, 1},
                     "invalid --set value: " + std::string(error.description()));
  }
}

// Checked before the path names anything: every node made for it carries the whole path as
// its source, so a path of 50,000 parts would take gigabytes (and nest as deep).
void check_path_depth(const std::string& path) {
  const auto parts = std::count(path.begin(), path.end(), '.') + 1;
  if (parts <= kMaxKeyParts) return;
  throw SceneError(FileLoc{"--set " + path.substr(0, 40) + "..."},
                   "the --set path has " + std::to_string(parts) +
                       " parts; keys may nest at most " + std::to_string(kMaxKeyParts) +
                       " levels deep");
}

void apply_override(toml::table& document, const Override& override_) {
  check_path_depth(override_.path);
  const std::string source = "--set " + override_.path;
  const FileLoc at{source, 1, 1};
  std::vector<std::string> keys;
  std::stringstream path(override_.path);
  for (std::string key; std::getline(path, key, '.');) keys.push_back(key);
  if (override_.path.empty() || override_.path.back() == '.') keys.emplace_back();
  for (const std::string& key : keys) {
    if (key.empty()) throw SceneError(at, "empty key in --set path '" + override_.path + "'");
  }

  toml::table parsed = parse_override_value(override_.value, source);
  toml::node& value = *parsed.get("v");
  const toml::source_region region = value.source();

  toml::table* table = &document;
  std::string walked;
  for (size_t i = 0; i + 1 < keys.size(); ++i) {
    walked += (i > 0 ? "." : "") + keys[i];
    toml::node* node = table->get(keys[i]);
    if (!node) {
      // Made by parsing, so the new table is located at the --set argument too.
      toml::table empty =
          toml::parse(std::string(kOverrideValuePrefix) + "{}", std::string_view(source));
      table->insert(toml::key(keys[i], region), std::move(*empty.get("v")));
      node = table->get(keys[i]);
    }
    if (!node->is_table()) {
      // The scene format has no arrays of tables: a [[render]] in the file is the file's
      // mistake, not the --set path's, so the message points at its line.
      const toml::source_region& where = node->source();
      const bool file_mistake = node->is_array_of_tables() && where.path &&
                                where.path->rfind("--set ", 0) != 0;
      const FileLoc blamed =
          file_mistake ? FileLoc{*where.path, int(where.begin.line), int(where.begin.column)}
                       : at;
      throw SceneError(blamed, "'" + walked + "' is " + type_name(*node) +
                                   ", not a table, so --set " + override_.path +
                                   " cannot set a key in it");
    }
    table = node->as_table();
  }
  table->insert_or_assign(toml::key(keys.back(), region), std::move(value));
}

}  // namespace

Override parse_override(const std::string& argument) {
  const auto trim = [](std::string_view text) {
    const size_t begin = text.find_first_not_of(" \t");
    if (begin == std::string_view::npos) return std::string();
    const size_t end = text.find_last_not_of(" \t");
    return std::string(text.substr(begin, end - begin + 1));
  };
  const size_t equals = argument.find('=');
  if (equals == std::string::npos) {
    throw UsageError("--set expects path=value (e.g. render.spp=16), got '" + argument + "'");
  }
  Override result{trim(std::string_view(argument).substr(0, equals)),
                  trim(std::string_view(argument).substr(equals + 1))};
  if (result.path.empty()) {
    throw UsageError("--set expects path=value (e.g. render.spp=16), got an empty path in '" +
                     argument + "'");
  }
  return result;
}

void apply_overrides(toml::table& document, const std::vector<Override>& overrides) {
  for (const Override& override_ : overrides) apply_override(document, override_);
}

}  // namespace mapray
