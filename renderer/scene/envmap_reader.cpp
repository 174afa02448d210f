#include "renderer/scene/envmap_reader.h"

#include "renderer/scene/value_checks.h"

namespace mapray {

EnvmapDesc read_envmap(TableReader& r, const std::string& scene_dir) {
  EnvmapDesc map;
  map.loc = r.loc();
  map.layout = r.required_choice("layout", environment_layout_names());
  map.filter = r.choice("filter", map.filter, EnvironmentMap::filter_names());
  // A capture's keys are checked with a file too, and unused then (the image's size is the
  // map's), so that `--set envmaps.NAME.file=...` turns a captured map into a loaded one.
  if (r.get("file"))
    map.file = read_asset_file(r, "file", "environment map", scene_dir, map.file_loc);
  map.resolution = int(r.integer("resolution", map.resolution, 1, 4096));
  map.samples = int(r.integer("samples", map.samples, 1, 1024));
  if (r.get("position")) map.position = r.vec3("position", glm::vec3(0.0f), coordinate_range());
  r.finish();
  return map;
}

EnvironmentDesc read_environment(TableReader& r, const std::map<std::string, EnvmapDesc>& envmaps) {
  EnvironmentDesc environment;
  if (r.get("color")) {
    if (r.get("map")) r.fail(r.loc_of("color"), "give 'map' or 'color', not both");
    environment.color = r.vec3("color", glm::vec3(0.0f), Range::at_least(0));
    r.finish();
    return environment;
  }
  if (!r.get("map"))
    r.fail(r.loc(), "[environment] needs 'map' (an environment map read from a file) or 'color'");
  environment.map = r.required_string("map");
  environment.map_loc = r.loc_of("map");
  std::vector<std::string> names;
  for (const auto& [name, map] : envmaps) names.push_back(name);
  check_reference(r, "map", environment.map, names, "environment map");
  if (envmaps.at(environment.map).file.empty()) {
    r.fail(environment.map_loc, "environment map '" + environment.map +
                                    "' is captured from the scene; the background must be read "
                                    "from a file (give it 'file')");
  }
  r.finish();
  return environment;
}

}  // namespace mapray
