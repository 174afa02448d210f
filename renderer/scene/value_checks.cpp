#include "renderer/scene/value_checks.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "renderer/core/input_file.h"

namespace mapray {

namespace fs = std::filesystem;

Range coordinate_range() {
  return Range::closed(-kMaxCoordinate, kMaxCoordinate);
}
namespace {

// Smallest magnitude of a transform's scale factor: below it a unit-sized object spans only a
// few float steps at ordinary coordinates, a degenerate shape in all but name.
constexpr double kMinScale = 1e-6;

}  // namespace

TransformDesc read_transform_keys(TableReader& t) {
  TransformDesc transform;
  transform.loc = t.loc();
  transform.translate = t.vec3("translate", transform.translate, coordinate_range());
  transform.rotate_deg = t.vec3("rotate", transform.rotate_deg, Range::any());
  transform.scale =
      t.scalar_or_vec3("scale", transform.scale, Range::magnitude(kMinScale, kMaxCoordinate));
  return transform;
}

Range length_range() {
  return Range::above_up_to(0, kMaxCoordinate);
}

// `v` normalised as the renderer does it (in float), or nullopt when that is not a finite unit
// vector: `v` is zero, or its squared length overflows or underflows.
std::optional<glm::vec3> normalized(const glm::vec3& v) {
  const glm::vec3 n = glm::normalize(v);
  if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) return std::nullopt;
  if (std::abs(glm::length(n) - 1.0f) > 1e-3f) return std::nullopt;
  return n;
}

// Shortest decimal that reads back as the float `x` ("0.1", not "0.10000000149011612").
std::string format_float(float x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return std::string(buffer, result.ptr);
}

std::string format_vec3(const glm::vec3& v) {
  return "[" + format_float(v.x) + ", " + format_float(v.y) + ", " + format_float(v.z) + "]";
}

// `key` must hold a direction the renderer can normalise.
glm::vec3 require_direction(const TableReader& r, std::string_view key, const glm::vec3& v) {
  if (v == glm::vec3(0.0f)) r.fail(r.loc_of(key), "'" + std::string(key) + "' must be nonzero");
  const std::optional<glm::vec3> n = normalized(v);
  if (!n) {
    r.fail(r.loc_of(key), "'" + std::string(key) + "' " + format_vec3(v) +
                              " cannot be normalised in float (its squared length overflows or "
                              "underflows); give its components magnitudes in about 1e-18..1e18");
  }
  return *n;
}

// The direction from `position` to `look_at`; they must differ by a normalisable vector. Errors
// point at look_at if it was written, else at position.
glm::vec3 require_look_direction(TableReader& r, const glm::vec3& position,
                                 const glm::vec3& look_at) {
  const FileLoc at = r.loc_of(r.get("look_at") ? "look_at" : "position");
  if (look_at == position) {
    r.fail(at, "'position' and 'look_at' must differ, both are " + format_vec3(position));
  }
  const std::optional<glm::vec3> n = normalized(look_at - position);
  if (!n) {
    r.fail(at, "'look_at' - 'position' = " + format_vec3(look_at - position) +
                   " is too short to give a direction; move 'look_at' further from 'position'");
  }
  return *n;
}

// A length (element `index` of the array at `key`, or the number at `key` when index < 0)
// times the transform's scale along it must stay within kMaxCoordinate.
void check_scaled_length(TableReader& r, std::string_view key, int index, float length,
                         float scale) {
  const double scaled = static_cast<double>(length) * std::abs(static_cast<double>(scale));
  if (scaled <= kMaxCoordinate) return;
  // Only a written length can exceed the cap: the defaults are 1 and |scale| <= kMaxCoordinate.
  const toml::node* node = r.get(key);
  std::string what = "'" + std::string(key) + "'";
  if (index >= 0) {
    what = "'" + std::string(key) + "[" + std::to_string(index) + "]'";
    if (node && node->is_array()) node = node->as_array()->get(static_cast<size_t>(index));
  }
  const std::string message = what + " " + format_float(length) + " times the transform's scale " +
                              format_float(scale) + " is " + exact_decimal(scaled) +
                              "; the scaled length must be <= " + exact_decimal(kMaxCoordinate);
  if (node) r.fail(*node, message);
  r.fail(r.loc(), message);
}

std::string read_asset_file(TableReader& table, std::string_view key, std::string_view kind,
                            const std::string& scene_dir, FileLoc& loc) {
  const std::string file = table.required_string(key);
  const toml::node& node = *table.get(key);
  loc = table.loc_of(node);
  if (file.empty()) table.fail(node, "'" + std::string(key) + "' must not be empty");
  fs::path resolved(file);
  if (resolved.is_relative()) resolved = fs::path(scene_dir) / resolved;
  const std::string path = resolved.lexically_normal().string();
  // A FIFO would block the open below and a device (/dev/zero) never ends: only regular files
  // (or symbolic links to them) are assets.
  std::error_code error;
  if (!fs::exists(path, error)) {
    std::string message = std::string(kind) + " file not found: " + path;
    // The mistake of a scene run from another folder: its paths are its own folder's.
    if (!scene_dir.empty() && fs::path(file).is_relative() && fs::exists(file, error)) {
      const fs::path from_scene =
          fs::relative(fs::absolute(file, error), fs::absolute(scene_dir, error), error);
      message += " (a relative path is read from the scene's folder; " + file +
                 " is in the current folder: write \"" + from_scene.string() +
                 "\" or its absolute path)";
    }
    table.fail(node, message);
  }
  if (const auto reason = not_a_regular_file(path)) {
    table.fail(node, "cannot use " + path + " as a " + std::string(kind) + " file: " + *reason);
  }
  if (!std::ifstream(path, std::ios::binary)) {
    table.fail(node, "cannot read " + std::string(kind) + " file: " + path);
  }
  return path;
}

namespace {

// The scene table that holds the entries of `kind` ("environment map": envmaps).
std::string table_of(std::string_view kind) {
  if (kind == "environment map") return "envmaps";
  return std::string(kind) + "s";
}

// A name that is a file's: a folder in it, or an asset's extension.
bool looks_like_file(const std::string& name) {
  static const char* const kExtensions[] = {".png", ".jpg", ".jpeg", ".exr", ".hdr", ".tif",
                                            ".tiff", ".vdb", ".gltf", ".glb", ".toml"};
  if (name.find('/') != std::string::npos || name.find('\\') != std::string::npos) return true;
  std::string extension = fs::path(name).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return std::find(std::begin(kExtensions), std::end(kExtensions), extension) !=
         std::end(kExtensions);
}

// What to write instead of a file where a table's name is expected: the table that reads the
// file, and the key (in `table`) naming it.
std::string declare_file_instead(const TableReader& table, std::string_view key,
                                 const std::string& file, std::string_view kind) {
  std::string name = fs::path(file).stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  if (name.empty()) name = "file";
  const std::string entries = table_of(kind);
  std::string body = "file = \"" + file + "\"";
  if (kind == "texture") {
    const bool grid = fs::path(file).extension() == ".vdb";
    body = std::string("type = \"") + (grid ? "vdb" : "image") + "\", " + body +
           (grid ? ", grid = \"NAME\" (the grid's name in the file)" : "");
  }
  return "'" + std::string(key) + "' names an entry of [" + entries + "], not a file: read the " +
         "file in a table of its own and name that, as in [" + entries + "." + name + "] " + body +
         " with [" + table.name() + "] " + std::string(key) + " = \"" + name + "\"";
}

}  // namespace

void check_reference(const TableReader& table, std::string_view key, const std::string& name,
                     const std::vector<std::string>& entries, std::string_view kind) {
  if (std::find(entries.begin(), entries.end(), name) != entries.end()) return;
  if (looks_like_file(name) && kind != "object" && kind != "material")
    table.fail(table.loc_of(key), declare_file_instead(table, key, name, kind));
  std::string message = "no " + std::string(kind) + " named '" + name + "'";
  if (entries.empty()) {
    message += "; the scene has no [" + table_of(kind) + "]";
  } else {
    message += " in [" + table_of(kind) + "]" + did_you_mean(name, entries);
  }
  table.fail(table.loc_of(key), message);
}

}  // namespace mapray
