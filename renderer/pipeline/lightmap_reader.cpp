#include "renderer/pipeline/lightmap_reader.h"

#include <algorithm>

#include "renderer/lights/light_desc.h"
#include "renderer/scene/value_checks.h"
#include "renderer/shapes/shape_desc.h"

namespace mapray {

namespace {

// The `lights` array: every name a light of the scene's that a map can hold, none twice (the
// build keeps the scene's order). Absent: every light but projectors.
std::vector<std::string> read_lights(TableReader& r, const LightTable& lights) {
  std::vector<std::string> names;
  const toml::node* node = r.get("lights");
  if (!node) {
    for (const auto& [name, light] : lights)
      if (!light->projects_slide()) names.push_back(name);
    if (names.empty()) r.fail(r.loc(), "a light map needs a light, and the scene has none to bake");
    return names;
  }
  const toml::array* array = node->as_array();
  if (!array) r.fail(*node, "expected an array of light names for 'lights'");
  if (array->empty()) r.fail(*node, "'lights' names no light");
  std::vector<std::string> known;
  for (const auto& [name, light] : lights) known.push_back(name);
  for (const toml::node& item : *array) {
    const std::string& name = r.as_string(item, "'lights' entries");
    const auto found = lights.find(name);
    if (found == lights.end())
      r.fail(item, "no light named '" + name + "' in [lights]" + did_you_mean(name, known));
    if (found->second->projects_slide())
      r.fail(item, "light '" + name +
                       "' is a projector, whose slide is filtered per pixel; a light map cannot "
                       "hold it");
    if (std::find(names.begin(), names.end(), name) != names.end())
      r.fail(item, "light '" + name + "' is named twice");
    names.push_back(name);
  }
  return names;
}

}  // namespace

LightMapDesc read_lightmap(TableReader& r, const LightTable& lights,
                           const ShapeType& type) {
  LightMapDesc map;
  map.enabled = true;
  map.loc = r.loc();
  if (type.uniform_scale) {  // spheres and cylinders: Embree intersects them, no triangle does
    r.fail(r.loc(), "a light map lies on a mesh's triangles; a " + std::string(type.name) +
                        " is an analytic surface (use a plane, a box or a mesh)");
  }
  const bool has_size = r.get("luxel_size") != nullptr;
  const bool has_resolution = r.get("resolution") != nullptr;
  if (has_size == has_resolution) {
    r.fail(has_size ? r.loc_of("resolution") : r.loc(),
           "give the light map 'luxel_size' (world units) or 'resolution' (luxels along the "
           "object's largest side), one of them");
  }
  map.luxel_size =
      static_cast<float>(r.number("luxel_size", 0.0, Range::above_up_to(0, kMaxCoordinate)));
  map.resolution = static_cast<int>(r.integer("resolution", 0, 1, kMaxResolution));
  map.lights = read_lights(r, lights);
  map.samples = static_cast<int>(r.integer("samples", map.samples, 1, kMaxLightMapSamples));
  map.filter = r.choice("filter", map.filter, LightMap::filter_names());
  static const NamedValues<LightMapDesc::Charts> kCharts{
      {"auto", LightMapDesc::Charts::kAuto}, {"generated", LightMapDesc::Charts::kGenerated}};
  map.charts = r.choice("charts", map.charts, kCharts);
  r.finish();
  return map;
}

}  // namespace mapray
