// Scene format 1 (every key is listed in the README's scene file reference).
//
// The file is parsed by toml++, `--set` overrides are spliced into the parsed document
// (overrides.h), and only then is anything validated, so an override is checked exactly like
// the line it replaces. Every table is read through a TableReader, which makes each key nobody
// asked for an error. This file reads the sections and the camera, render and transform
// tables; each other table's reader sits beside the type it configures (each texture type's
// file in textures/, each material type's in materials/, each light type's in lights/ and
// each shape type's in shapes/).
#include "renderer/pipeline/scene_loader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

#include <toml++/toml.h>
#include <glm/glm.hpp>

#include "renderer/core/digest.h"
#include "renderer/core/errors.h"
#include "renderer/lights/light_desc.h"
#include "renderer/materials/material_desc.h"
#include "renderer/pipeline/lightmap_reader.h"
#include "renderer/scene/envmap_reader.h"
#include "renderer/scene/toml_depth.h"
#include "renderer/scene/toml_reader.h"
#include "renderer/scene/value_checks.h"
#include "renderer/shapes/shape_desc.h"
#include "renderer/textures/texture_desc.h"

namespace mapray {
namespace {

// Every distance texture measured from an object names one of the scene's objects, and is no
// displacement height (heights displace a mesh before the objects it measures from exist).
void check_distance_objects(const SceneDesc& scene) {
  std::vector<std::string> names;
  for (const auto& [name, object] : scene.objects) names.push_back(name);
  for (const auto& [name, object] : scene.objects) {
    const auto height = scene.textures.find(object.displacement.texture);
    if (height != scene.textures.end() && !height->second->measured_object().empty()) {
      throw SceneError(object.displacement.loc,
                       "texture '" + object.displacement.texture +
                           "' measures a distance from an object; it cannot displace one");
    }
  }
  for (const auto& [name, texture] : scene.textures) {
    FileLoc where;
    const std::string measured = texture->measured_object(&where);
    if (!measured.empty() && !scene.objects.count(measured)) {
      throw SceneError(where, "no object named '" + measured + "' in [objects]" +
                                  did_you_mean(measured, names));
    }
  }
}

const NamedValues<SubdivisionScheme> kSchemes = {
    {"loop", SubdivisionScheme::kLoop}, {"catmull-clark", SubdivisionScheme::kCatmullClark}};

// Who refines a displacement map and by which rules, refusing what they cannot do: Embree
// subdivides by Catmull-Clark only.
void read_displacement_method(TableReader& r, DisplacementDesc& displacement) {
  displacement.method = r.choice("method", DisplacementMethod::kOpenSubdiv,
                                 {{"opensubdiv", DisplacementMethod::kOpenSubdiv},
                                  {"embree_subdiv", DisplacementMethod::kEmbreeSubdiv}});
  const bool embree = displacement.method == DisplacementMethod::kEmbreeSubdiv;
  if (embree && r.get("flat_stretch"))
    r.fail(r.loc_of("flat_stretch"), "'flat_stretch' applies to method = \"opensubdiv\" only");
  if (!r.get("scheme")) {
    if (embree) displacement.scheme = SubdivisionScheme::kCatmullClark;
    return;
  }
  displacement.scheme = r.choice("scheme", SubdivisionScheme::kLoop, kSchemes);
  if (embree && displacement.scheme == SubdivisionScheme::kLoop) {
    r.fail(r.loc_of("scheme"),
           "method = \"embree_subdiv\" subdivides by Catmull-Clark only: drop scheme = \"loop\"");
  }
}

namespace fs = std::filesystem;

constexpr int64_t kFormatVersion = 1;

// Scene files are a few kilobytes; meshes and images are separate files.
constexpr size_t kMaxSceneBytes = size_t(64) << 20;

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
  ObjectDesc read_object(TableReader& table) const;
  DisplacementDesc read_displacement(TableReader& table) const;
  TransformDesc read_transform(TableReader& object, const ShapeType* type) const;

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
  for (const char* section : {"render", "camera", "textures", "envmaps", "environment", "materials",
                              "lights", "objects"}) {
    root.get(section);
  }
  root.finish();

  scene_.render = read_render(root.table("render"));
  scene_.camera = read_camera(root.table("camera"));
  for_each_entry(root, "textures", "texture", [&](const std::string& name, TableReader& table) {
    scene_.textures.emplace(name, read_texture(table, name, scene_.dir));
  });
  for (const auto& [name, texture] : scene_.textures) texture->check_textures(scene_.textures);
  for_each_entry(root, "envmaps", "environment map",
                 [&](const std::string& name, TableReader& table) {
                   EnvmapDesc map = read_envmap(table, scene_.dir);
                   map.name = name;
                   scene_.envmaps.emplace(name, std::move(map));
                 });
  if (std::optional<TableReader> environment = root.table("environment"))
    scene_.environment = read_environment(*environment, scene_.envmaps);
  for_each_entry(root, "materials", "material", [&](const std::string& name, TableReader& table) {
    std::shared_ptr<const MaterialDesc> material =
        read_material(table, name, names_of(scene_.textures), names_of(scene_.envmaps));
    material->check_textures(scene_.textures);
    scene_.materials.emplace(name, std::move(material));
  });
  if (const toml::node* objects = root.get("objects"); objects && objects->as_table()) {
    for (auto&& [key, value] : *objects->as_table()) object_names_.emplace_back(key.str());
  }
  for_each_entry(root, "lights", "light", [&](const std::string& name, TableReader& table) {
    scene_.lights.emplace(name, read_light(table, name, object_names_, scene_.dir));
  });
  for_each_entry(root, "objects", "object", [&](const std::string& name, TableReader& table) {
    ObjectDesc object = read_object(table);
    object.name = name;
    scene_.objects.emplace(name, std::move(object));
  });
  if (scene_.objects.empty()) {
    root.fail(root.loc_of("objects"), "the scene has no objects; add an [objects.NAME] table");
  }
  check_distance_objects(scene_);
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

TransformDesc SceneReader::read_transform(TableReader& object, const ShapeType* type) const {
  TransformDesc transform;
  transform.loc = object.loc();
  std::optional<TableReader> table = object.table("transform");
  if (!table) return transform;
  TableReader& t = *table;
  transform = read_transform_keys(t);
  const glm::vec3 s = transform.scale;
  if (type->uniform_scale && !(s.x == s.y && s.y == s.z)) {
    t.fail(t.loc_of("scale"), "a " + std::string(type->name) +
                                  "'s transform scale must be uniform (one number), got " +
                                  format_vec3(s));
  }
  t.finish();
  return transform;
}

DisplacementDesc SceneReader::read_displacement(TableReader& r) const {
  DisplacementDesc displacement;
  displacement.loc = r.loc();
  displacement.texture = r.required_string("texture");
  check_reference(r, "texture", displacement.texture, names_of(scene_.textures), "texture");
  displacement.scale =
      static_cast<float>(r.number("scale", displacement.scale, Range::closed(-1e6, 1e6)));
  displacement.level =
      static_cast<int>(r.integer("level", displacement.level, 0, kMaxSubdivisionLevel));
  displacement.max_edge_pixels = static_cast<float>(
      r.number("max_edge_pixels", displacement.max_edge_pixels, Range::above_up_to(0, 1e6)));
  displacement.flat_stretch =
      static_cast<float>(r.number("flat_stretch", displacement.flat_stretch, Range::closed(1, 64)));
  if (r.get("flat_stretch") && !r.get("max_edge_pixels")) {
    r.fail(r.loc_of("flat_stretch"), "'flat_stretch' applies to 'max_edge_pixels' only");
  }
  if (r.get("level") && r.get("max_edge_pixels")) {
    r.fail(r.loc_of("max_edge_pixels"),
           "give 'level' (uniform refinement) or 'max_edge_pixels' (adaptive), not both");
  }
  displacement.crease_angle = glm::radians(static_cast<float>(
      r.number("crease_angle", glm::degrees(displacement.crease_angle), Range::closed(0, 180))));
  read_displacement_method(r, displacement);
  r.finish();
  return displacement;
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
  if (std::optional<TableReader> displacement = r.table("displacement"))
    object.displacement = read_displacement(*displacement);
  if (std::optional<TableReader> lightmap = r.table("lightmap")) {
    object.lightmap = read_lightmap(*lightmap, scene_.lights, *object.type);
    if (!object.displacement.texture.empty()) {
      r.fail(object.lightmap.loc,
             "a light map lies on the surface as built, and a displacement map moves it; give "
             "the object one or the other");
    }
  }
  ShapeReading reading{r, object.transform, scene_.dir};
  object.shape = object.type->read(reading);
  r.finish();
  return object;
}

// The scene file's text. A pipe is fine (`mapray render <(generate)`); a device or a socket
// is not, and no scene is larger than kMaxSceneBytes (so /dev/zero behind a link ends too).
std::string read_scene_text(const std::string& path) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) throw SceneError(FileLoc{path}, "cannot read scene file: no such file");
  if (fs::is_directory(status)) {
    throw SceneError(FileLoc{path}, "cannot read scene file: it is a directory");
  }
  if (!fs::is_regular_file(status) && status.type() != fs::file_type::fifo) {
    throw SceneError(FileLoc{path}, "cannot read scene file: it is not a regular file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(FileLoc{path}, "cannot read scene file");
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof(chunk)) || in.gcount() > 0) {
    text.append(chunk, size_t(in.gcount()));
    if (text.size() > kMaxSceneBytes) {
      throw SceneError(FileLoc{path}, "cannot read scene file: it is larger than " +
                                          std::to_string(kMaxSceneBytes >> 20) + " MiB");
    }
  }
  if (in.bad()) throw SceneError(FileLoc{path}, "cannot read scene file");
  return text;
}

}  // namespace

SceneDesc load_scene(const std::string& path, const std::vector<Override>& overrides) {
  return load_scene_from_string(read_scene_text(path), path, overrides);
}

SceneDesc load_scene_from_string(const std::string& toml_text, const std::string& path,
                                 const std::vector<Override>& overrides) {
  check_key_depth(toml_text, path);
  toml::table document;
  try {
    document = toml::parse(toml_text, std::string_view(path));
  } catch (const toml::parse_error& error) {
    const toml::source_position& at = error.source().begin;
    throw SceneError(FileLoc{path, static_cast<int>(at.line), static_cast<int>(at.column)},
                     std::string(error.description()));
  }
  apply_overrides(document, overrides);
  SceneDesc scene = SceneReader(document, path).read();
  std::ostringstream description;
  description << document;
  scene.description_digest = Digest().add(description.str()).hex();
  return scene;
}

}  // namespace mapray
