// Scene format 1 (every key read here is listed in the README's scene file reference).
//
// The file is parsed by toml++, `--set` overrides are spliced into the parsed document, and only
// then is anything validated, so an override is checked exactly like the line it replaces.
// Every table is read through a TableReader, which makes each key nobody asked for an error.
#include "renderer/scene/scene_loader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>

#include <toml++/toml.h>
#include <glm/glm.hpp>

#include "renderer/core/errors.h"
#include "renderer/scene/toml_reader.h"
#include "renderer/scene/value_checks.h"
#include "shadows/shadow_factory.h"

namespace mapray {
namespace {

namespace fs = std::filesystem;

constexpr int64_t kFormatVersion = 1;

// Smallest magnitude of a transform's scale factor: below it a unit-sized object spans only a
// few float steps at ordinary coordinates, a degenerate shape in all but name.
constexpr double kMinScale = 1e-6;

bool is_valid_name(std::string_view name) {
  if (name.empty()) return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

std::vector<std::string> names_of(const auto& map) {
  std::vector<std::string> names;
  for (const auto& [name, value] : map) names.push_back(name);
  return names;
}

// Reads a validated SceneDesc out of a parsed (and overridden) document.
class SceneReader {
 public:
  SceneReader(const toml::table& root, const std::string& path)
      : root_(root), sources_(path), path_(path) {}

  SceneDesc read();

 private:
  // Calls `read(name, reader)` for every [section.NAME] table.
  template <typename Read>
  void for_each_entry(TableReader& root, std::string_view section, std::string_view kind,
                      Read&& read);

  RenderDesc read_render(std::optional<TableReader> table) const;
  CameraDesc read_camera(std::optional<TableReader> table) const;
  TextureDesc read_texture(TableReader& table) const;
  MaterialDesc read_material(TableReader& table) const;
  LightDesc read_light(TableReader& table) const;
  ShadowDesc read_shadow(TableReader& light, LightType light_type) const;
  // A string or an array of strings, each the name of an object in the scene.
  std::vector<std::string> read_object_list(TableReader& table, std::string_view key) const;
  ObjectDesc read_object(TableReader& table) const;
  TransformDesc read_transform(TableReader& object, const ShapeType* type) const;

  // `key` names an entry of `entries` (a [materials] or [textures] name).
  void check_reference(const TableReader& table, std::string_view key, const std::string& name,
                       const std::vector<std::string>& entries, std::string_view kind) const;

  const toml::table& root_;
  SourceMap sources_;
  std::string path_;
  SceneDesc scene_;
  std::vector<std::string> object_names_;  // known before lights are read (shadows name them)
};

SceneDesc SceneReader::read() {
  scene_.path = path_;
  scene_.dir = fs::path(path_).parent_path().string();
  if (scene_.dir.empty()) scene_.dir = ".";

  TableReader root(root_, "", sources_, FileLoc{path_});
  const toml::node& format = root.require("format", "format = " + std::to_string(kFormatVersion));
  if (!format.is_integer()) {
    root.fail(format, "expected an integer for 'format', got " + type_name(format));
  }
  if (format.as_integer()->get() != kFormatVersion) {
    root.fail(format, "unsupported scene format " + std::to_string(format.as_integer()->get()) +
                          "; this mapray reads format = " + std::to_string(kFormatVersion));
  }
  // Know every section before reading any, so a misspelt section is the first error.
  for (const char* section : {"render", "camera", "textures", "materials", "lights", "objects"}) {
    root.get(section);
  }
  root.finish();

  scene_.render = read_render(root.table("render"));
  scene_.camera = read_camera(root.table("camera"));
  for_each_entry(root, "textures", "texture", [&](const std::string& name, TableReader& table) {
    TextureDesc texture = read_texture(table);
    texture.name = name;
    scene_.textures.emplace(name, std::move(texture));
  });
  for_each_entry(root, "materials", "material", [&](const std::string& name, TableReader& table) {
    MaterialDesc material = read_material(table);
    material.name = name;
    scene_.materials.emplace(name, std::move(material));
  });
  if (const toml::node* objects = root.get("objects"); objects && objects->as_table()) {
    for (auto&& [key, value] : *objects->as_table()) object_names_.emplace_back(key.str());
  }
  for_each_entry(root, "lights", "light", [&](const std::string& name, TableReader& table) {
    LightDesc light = read_light(table);
    light.name = name;
    scene_.lights.emplace(name, std::move(light));
  });
  for_each_entry(root, "objects", "object", [&](const std::string& name, TableReader& table) {
    ObjectDesc object = read_object(table);
    object.name = name;
    scene_.objects.emplace(name, std::move(object));
  });
  if (scene_.objects.empty()) {
    root.fail(root.loc_of("objects"), "the scene has no objects; add an [objects.NAME] table");
  }
  return std::move(scene_);
}

template <typename Read>
void SceneReader::for_each_entry(TableReader& root, std::string_view section, std::string_view kind,
                                 Read&& read) {
  const toml::node* node = root.get(section);
  if (!node) return;
  const toml::table* entries = node->as_table();
  if (!entries) {
    root.fail(*node, "expected a table for '" + std::string(section) + "', got " +
                         type_name(*node) + "; write [" + std::string(section) + ".NAME]");
  }
  for (auto&& [key, value] : *entries) {
    const std::string name(key.str());
    const FileLoc key_loc = sources_.loc(key.source());
    if (!is_valid_name(name)) {
      root.fail(key_loc, "invalid " + std::string(kind) + " name '" + name +
                             "'; names are non-empty and use only letters, digits, '_' and '-'");
    }
    const toml::table* entry = value.as_table();
    const std::string entry_name = std::string(section) + "." + name;
    if (!entry) {
      root.fail(value, "expected a table for '" + entry_name + "', got " + type_name(value));
    }
    TableReader table(*entry, entry_name, sources_, key_loc);
    read(name, table);
  }
}

RenderDesc SceneReader::read_render(std::optional<TableReader> table) const {
  RenderDesc render;
  render.loc = FileLoc{path_};
  if (!table) return render;
  TableReader& r = *table;
  render.loc = r.loc();
  const glm::ivec2 resolution =
      r.ivec2("resolution", {render.width, render.height}, 1, kMaxResolution);
  render.width = resolution.x;
  render.height = resolution.y;
  render.spp = static_cast<int>(r.integer("spp", render.spp, 1, kMaxSpp));
  if (const auto spp = r.optional_integer("reference_spp", 1, kMaxSpp)) {
    render.reference_spp = static_cast<int>(*spp);
  }
  render.max_depth = static_cast<int>(r.integer("max_depth", render.max_depth, 0, kMaxDepth));
  render.seed = static_cast<unsigned>(
      r.integer("seed", render.seed, 0, std::numeric_limits<uint32_t>::max()));
  render.background = r.vec3("background", render.background, Range::at_least(0));
  render.lod =
      r.choice("lod", render.lod,
               {{"differentials", LodMethod::kDifferentials}, {"cones", LodMethod::kCones}});
  r.finish();
  return render;
}

CameraDesc SceneReader::read_camera(std::optional<TableReader> table) const {
  CameraDesc camera;
  camera.loc = FileLoc{path_};
  if (!table) return camera;
  TableReader& r = *table;
  camera.loc = r.loc();
  camera.type = r.choice(
      "type", camera.type,
      {{"perspective", CameraType::kPerspective}, {"orthographic", CameraType::kOrthographic}});
  camera.position = r.vec3("position", camera.position, coordinate_range());
  camera.look_at = r.vec3("look_at", camera.look_at, coordinate_range());
  camera.up = r.vec3("up", camera.up, Range::any());
  if (camera.type == CameraType::kPerspective) {
    camera.fov_deg = static_cast<float>(r.number("fov", camera.fov_deg, Range::open(0, 180)));
  } else {
    camera.height = static_cast<float>(r.number("height", camera.height, length_range()));
  }
  const glm::vec3 view = require_look_direction(r, camera.position, camera.look_at);
  const glm::vec3 up = require_direction(r, "up", camera.up);
  if (glm::length(glm::cross(view, up)) < 1e-6f) {
    r.fail(r.loc_of("up"), "'up' " + format_vec3(camera.up) +
                               " must not be parallel to the view direction (look_at - position)");
  }
  r.finish();
  return camera;
}

TextureDesc SceneReader::read_texture(TableReader& r) const {
  TextureDesc texture;
  texture.loc = r.loc();
  texture.type =
      r.required_choice<TextureType>("type", {{"image", TextureType::kImage},
                                              {"checkerboard", TextureType::kCheckerboard},
                                              {"constant", TextureType::kConstant}});
  switch (texture.type) {
    case TextureType::kImage:
      texture.file = read_asset_file(r, "file", "texture", scene_.dir, texture.file_loc);
      texture.colorspace = r.choice("colorspace", texture.colorspace,
                                    {{"auto", ColorSpace::kAuto},
                                     {"srgb", ColorSpace::kSrgb},
                                     {"linear", ColorSpace::kLinear}});
      texture.wrap = r.choice("wrap", texture.wrap,
                              {{"repeat", WrapMode::kRepeat},
                               {"clamp", WrapMode::kClamp},
                               {"mirror", WrapMode::kMirror}});
      texture.image_filter = r.choice("filter", texture.image_filter, image_filter_names());
      texture.max_anisotropy = static_cast<float>(
          r.number("max_anisotropy", texture.max_anisotropy, Range::closed(1, 64)));
      texture.lod_bias =
          static_cast<float>(r.number("lod_bias", texture.lod_bias, Range::closed(-16, 16)));
      break;
    case TextureType::kCheckerboard:
      texture.checker_filter =
          r.choice("filter", texture.checker_filter, CheckerboardTexture::filter_names());
      // Textures supply albedo, so they obey albedo's range.
      texture.color_a = r.vec3("color_a", texture.color_a, Range::closed(0, 1));
      texture.color_b = r.vec3("color_b", texture.color_b, Range::closed(0, 1));
      break;
    case TextureType::kConstant:
      texture.value = r.vec3("value", texture.value, Range::closed(0, 1));
      break;
  }
  texture.uv_scale = r.vec2("uv_scale", texture.uv_scale, Range::non_zero());
  r.finish();
  return texture;
}

void SceneReader::check_reference(const TableReader& table, std::string_view key,
                                  const std::string& name, const std::vector<std::string>& entries,
                                  std::string_view kind) const {
  if (std::find(entries.begin(), entries.end(), name) != entries.end()) return;
  std::string message = "no " + std::string(kind) + " named '" + name + "'";
  if (entries.empty()) {
    message += "; the scene has no [" + std::string(kind) + "s]";
  } else {
    message += " in [" + std::string(kind) + "s]" + did_you_mean(name, entries);
  }
  table.fail(table.loc_of(key), message);
}

MaterialDesc SceneReader::read_material(TableReader& r) const {
  MaterialDesc material;
  material.loc = r.loc();
  material.type = r.required_choice<MaterialType>(
      "type", {{"diffuse", MaterialType::kDiffuse}, {"mirror", MaterialType::kMirror}});
  switch (material.type) {
    case MaterialType::kDiffuse: {
      material.albedo.loc = r.loc_of("albedo");
      const toml::node* albedo = r.get("albedo");
      if (albedo && albedo->is_string()) {
        material.albedo.texture = albedo->as_string()->get();
        check_reference(r, "albedo", material.albedo.texture, names_of(scene_.textures), "texture");
      } else if (albedo && !albedo->is_array()) {
        r.fail(*albedo,
               "expected [r, g, b] or a texture name for 'albedo', got " + type_name(*albedo));
      } else {
        material.albedo.value = r.vec3("albedo", material.albedo.value, Range::closed(0, 1));
      }
      break;
    }
    case MaterialType::kMirror:
      material.reflectance = r.vec3("reflectance", material.reflectance, Range::closed(0, 1));
      break;
  }
  r.finish();
  return material;
}

ShadowDesc SceneReader::read_shadow(TableReader& light, LightType light_type) const {
  ShadowDesc shadow;
  shadow.loc = light.loc();
  std::optional<TableReader> table = light.table("shadow");
  if (!table) return shadow;
  shadow.loc = table->loc();
  shadow.method = table->choice("method", shadow.method, shadow_method_names());
  const ShadowMethod method = shadow.method;
  // Every method's keys are read and checked whatever the method, so that a `--set` or a
  // sweep can switch methods on a scene written for another; a method ignores the others.
  shadow.resolution = static_cast<int>(
      table->integer("resolution", shadow.resolution, 16, kMaxShadowMapResolution));
  shadow.constant_bias = static_cast<float>(
      table->number("constant_bias", shadow.constant_bias, Range::closed(0, kMaxCoordinate)));
  shadow.slope_bias =
      static_cast<float>(table->number("slope_bias", shadow.slope_bias, Range::closed(0, 1000)));
  shadow.normal_offset = static_cast<float>(
      table->number("normal_offset", shadow.normal_offset, Range::closed(0, 1000)));
  shadow.filter = table->choice("filter", shadow.filter, shadow_filter_names());
  if (shadow.filter == ShadowFilter::kPcss && light_type != LightType::kRect)
    table->fail(table->loc_of("filter"),
                "'filter' \"pcss\" sizes penumbrae by the light's area: it needs a rect light");
  shadow.pcf_size = static_cast<int>(table->integer("pcf_size", shadow.pcf_size, 1, 31));
  if (shadow.pcf_size % 2 == 0)
    table->fail(table->loc_of("pcf_size"),
                "'pcf_size' must be odd (a kernel centred on the texel), got " +
                    std::to_string(shadow.pcf_size));
  shadow.band = static_cast<float>(table->number("band", shadow.band, Range::closed(0, 100)));
  shadow.counting = table->choice("counting", shadow.counting, volume_counting_names());
  shadow.occluders = read_object_list(*table, "occluders");
  shadow.receivers = read_object_list(*table, "receivers");
  if (table->get("receiver")) {
    const std::string receiver = table->required_string("receiver");
    check_reference(*table, "receiver", receiver, object_names_, "object");
    if (method == ShadowMethod::kPlanar) shadow.receivers = {receiver};
  }
  if (method == ShadowMethod::kPlanar) {
    if (!table->get("receiver"))
      table->fail(table->loc(), "planar shadows need 'receiver': the plane they fall on");
  }
  if (method == ShadowMethod::kProjective && shadow.occluders.empty())
    table->fail(table->loc(), "projective shadows need 'occluders': the objects in the image");
  table->finish();
  return shadow;
}

std::vector<std::string> SceneReader::read_object_list(TableReader& table,
                                                       std::string_view key) const {
  const toml::node* node = table.get(key);
  if (!node) return {};
  std::vector<const toml::node*> items;
  if (const toml::array* array = node->as_array()) {
    for (const toml::node& item : *array) items.push_back(&item);
  } else {
    items.push_back(node);
  }
  if (items.empty()) table.fail(*node, "'" + std::string(key) + "' names no object");
  std::vector<std::string> names;
  for (const toml::node* item : items) {
    const std::string& name = table.as_string(*item, "'" + std::string(key) + "' entries");
    if (std::find(object_names_.begin(), object_names_.end(), name) == object_names_.end())
      table.fail(*item,
                 "no object named '" + name + "' in [objects]" + did_you_mean(name, object_names_));
    names.push_back(name);
  }
  return names;
}

LightDesc SceneReader::read_light(TableReader& r) const {
  LightDesc light;
  light.loc = r.loc();
  light.type = r.required_choice<LightType>("type", {{"point", LightType::kPoint},
                                                     {"spot", LightType::kSpot},
                                                     {"directional", LightType::kDirectional},
                                                     {"rect", LightType::kRect}});
  const Range power = Range::at_least(0);
  switch (light.type) {
    case LightType::kPoint:
      light.position = r.vec3("position", light.position, coordinate_range());
      light.intensity = r.scalar_or_vec3("intensity", light.intensity, power);
      break;
    case LightType::kSpot:
      light.position = r.vec3("position", light.position, coordinate_range());
      light.look_at = r.vec3("look_at", light.look_at, coordinate_range());
      light.intensity = r.scalar_or_vec3("intensity", light.intensity, power);
      light.inner_angle_deg =
          static_cast<float>(r.number("inner_angle", light.inner_angle_deg, Range::open(0, 90)));
      light.outer_angle_deg =
          static_cast<float>(r.number("outer_angle", light.outer_angle_deg, Range::open(0, 90)));
      require_look_direction(r, light.position, light.look_at);
      if (light.inner_angle_deg > light.outer_angle_deg) {
        r.fail(r.loc_of(r.get("inner_angle") ? "inner_angle" : "outer_angle"),
               "'inner_angle' (" + format_float(light.inner_angle_deg) +
                   ") must be <= 'outer_angle' (" + format_float(light.outer_angle_deg) + ")");
      }
      break;
    case LightType::kDirectional:
      light.direction = r.vec3("direction", light.direction, Range::any());
      require_direction(r, "direction", light.direction);
      light.irradiance = r.scalar_or_vec3("irradiance", light.irradiance, power);
      break;
    case LightType::kRect:
      light.position = r.vec3("position", light.position, coordinate_range());
      light.look_at = r.vec3("look_at", light.look_at, coordinate_range());
      light.size = r.vec2("size", light.size, length_range());
      light.radiance = r.scalar_or_vec3("radiance", light.radiance, power);
      light.samples = static_cast<int>(r.integer("samples", light.samples, 1, kMaxLightSamples));
      require_look_direction(r, light.position, light.look_at);
      break;
  }
  light.shadow = read_shadow(r, light.type);
  r.finish();
  return light;
}

TransformDesc SceneReader::read_transform(TableReader& object, const ShapeType* type) const {
  TransformDesc transform;
  transform.loc = object.loc();
  std::optional<TableReader> table = object.table("transform");
  if (!table) return transform;
  TableReader& t = *table;
  transform.loc = t.loc();
  transform.translate = t.vec3("translate", transform.translate, coordinate_range());
  transform.rotate_deg = t.vec3("rotate", transform.rotate_deg, Range::any());
  transform.scale =
      t.scalar_or_vec3("scale", transform.scale, Range::magnitude(kMinScale, kMaxCoordinate));
  const glm::vec3 s = transform.scale;
  if (type->uniform_scale && !(s.x == s.y && s.y == s.z)) {
    t.fail(t.loc_of("scale"), "a " + std::string(type->name) +
                                  "'s transform scale must be uniform (one number), got " +
                                  format_vec3(s));
  }
  t.finish();
  return transform;
}

ObjectDesc SceneReader::read_object(TableReader& r) const {
  ObjectDesc object;
  object.loc = r.loc();
  object.type = r.required_choice<const ShapeType*>("type", shape_types());
  if (object.type->own_materials) {
    object.material = r.string("material", "");
  } else {
    object.material = r.required_string("material");
  }
  object.material_loc = r.loc_of("material");
  if (r.get("material")) {
    check_reference(r, "material", object.material, names_of(scene_.materials), "material");
  }
  object.transform = read_transform(r, object.type);
  ShapeReading reading{r, object.transform, scene_.dir};
  object.shape = object.type->read(reading);
  r.finish();
  return object;
}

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

void apply_override(toml::table& document, const Override& override_) {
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
      throw SceneError(at, "cannot set '" + override_.path + "': '" + walked + "' is " +
                               type_name(*node) + ", not a table");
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

SceneDesc load_scene(const std::string& path, const std::vector<Override>& overrides) {
  std::error_code error;
  if (fs::is_directory(path, error)) {
    throw SceneError(FileLoc{path}, "cannot read scene file: it is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const bool exists = fs::exists(path, error);
    throw SceneError(FileLoc{path},
                     std::string("cannot read scene file") + (exists ? "" : ": no such file"));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SceneError(FileLoc{path}, "cannot read scene file");
  return load_scene_from_string(text.str(), path, overrides);
}

SceneDesc load_scene_from_string(const std::string& toml_text, const std::string& path,
                                 const std::vector<Override>& overrides) {
  toml::table document;
  try {
    document = toml::parse(toml_text, std::string_view(path));
  } catch (const toml::parse_error& error) {
    const toml::source_position& at = error.source().begin;
    throw SceneError(FileLoc{path, static_cast<int>(at.line), static_cast<int>(at.column)},
                     std::string(error.description()));
  }
  for (const Override& override_ : overrides) apply_override(document, override_);
  return SceneReader(document, path).read();
}

}  // namespace mapray
