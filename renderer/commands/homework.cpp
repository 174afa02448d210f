#include "renderer/commands/homework.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "renderer/core/errors.h"
#include "renderer/core/text.h"
#include "renderer/integrator/light_queries.h"
#include "renderer/pipeline/build.h"
#include "renderer/pipeline/scene_loader.h"

namespace mapray {

namespace {

namespace fs = std::filesystem;

const char* const kLight = "key";  // every homework scene's one light
const int kLowResolution = 256, kHighResolution = 2048;

// The light's shadow table for `method` (TOML values for --set).
std::vector<Override> method_overrides(const std::string& method,
                                       const std::vector<std::string>& casters, int resolution) {
  const std::string shadow = std::string("lights.") + kLight + ".shadow.";
  std::vector<Override> o = {{shadow + "method", "\"" + method + "\""}};
  if (method == "planar") o.push_back({shadow + "receiver", "\"floor\""});
  if (method == "projective") {
    std::string list = "[";
    for (size_t i = 0; i < casters.size(); ++i) list += (i ? ", \"" : "\"") + casters[i] + "\"";
    o.push_back({shadow + "occluders", list + "]"});
  }
  if (method == "projective" || method == "map")
    o.push_back({shadow + "resolution", std::to_string(resolution)});
  return o;
}

struct Measurement {
  uint64_t points = 0;        // primary hits on the measured object that the light reaches
  uint64_t ray_shadowed = 0;  // of those, shadowed by exact rays
  double reproduced = 0.0;    // share of ray_shadowed the method shadows too
  double mismatch = 0.0;      // share of points where the method and rays disagree
  TechniqueStats stats;
};

// One scene with the light switched to `method`, measured on `object`'s primary hits.
Measurement measure(const std::string& scene_path, const std::string& method,
                    const std::vector<std::string>& casters, int resolution,
                    const std::string& object, int threads) {
  const SceneDesc desc = load_scene(scene_path, method_overrides(method, casters, resolution));
  const std::unique_ptr<BuiltScene> scene = build_scene(desc, threads);
  if (scene->lights.size() != 1 || scene->lights[0]->name() != kLight)
    throw SceneError(FileLoc{scene_path, 1, 1},
                     "a homework scene has exactly one light, named 'key'");
  const Light& light = *scene->lights[0];
  const std::vector<VisibilityQuery> queries = primary_hit_queries(*scene)[0];
  const QueryAnswers technique = answer_queries(light.shadow(), light, queries, threads, 1);
  const QueryAnswers exact = exact_answers(*scene, light, queries, threads, 1);
  Measurement m;
  m.stats = light.shadow().stats();
  uint64_t both = 0, disagree = 0;
  for (size_t i = 0; i < queries.size(); ++i) {
    if (scene->shapes[queries[i].point.geometry_id]->object() != object) continue;
    ++m.points;
    const bool ray_dark = shadowed(exact.visibility[i]),
               technique_dark = shadowed(technique.visibility[i]);
    m.ray_shadowed += ray_dark;
    both += ray_dark && technique_dark;
    disagree += ray_dark != technique_dark;
  }
  if (m.points == 0)
    throw SceneError(FileLoc{scene_path, 1, 1}, "the light reaches no visible point of '" + object +
                                                    "': the homework cannot measure it");
  m.reproduced = m.ray_shadowed ? double(both) / double(m.ray_shadowed) : 0.0;
  m.mismatch = double(disagree) / double(m.points);
  return m;
}

// A table cell: one decimal, three below 0.1 %.
std::string pct(double fraction) {
  char text[32];
  std::snprintf(text, sizeof(text), fraction < 0.001 && fraction > 0 ? "%.3f%%" : "%.1f%%",
                100.0 * fraction);
  return text;
}

// 25165824 -> "25,165,824"
std::string count(uint64_t n) {
  std::string digits = std::to_string(n), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

nlohmann::json to_json(const Measurement& m) {
  return {{"points", m.points},
          {"ray_shadowed", m.ray_shadowed},
          {"reproduced", m.reproduced},
          {"mismatch", m.mismatch},
          {"extra_primitives", m.stats.extra_primitives},
          {"light_view_rays", m.stats.light_view_rays},
          {"memory_bytes", m.stats.memory_bytes},
          {"warnings", m.stats.warnings}};
}

}  // namespace

std::string run_homework(const HomeworkOptions& options) {
  const fs::path dir(options.scenes_dir);
  auto scene = [&](const char* name) {
    const fs::path path = dir / name;
    if (!fs::is_regular_file(path))
      throw SceneError(FileLoc{path.string()},
                       "no such homework scene (--scenes names the folder)");
    return path.string();
  };
  const std::string self_shadow = scene("self-shadow.toml"), curved = scene("curved-receiver.toml"),
                    resolution = scene("resolution.toml");
  create_output_folder(options.out_dir);

  const std::vector<std::string> methods = {"planar", "projective", "map", "volume"};
  nlohmann::json json;
  std::ostringstream md;
  md << "| method | self-shadowing: the block's own shadow reproduced | curved receiver: the "
        "dome's shadow reproduced | renders from the light: rays at build | extra primitives "
        "(curved-receiver scene) | resolution artifacts: floor mismatch at "
     << kLowResolution << "² / " << kHighResolution << "² |\n|---|---|---|---|---|---|\n";
  for (const std::string& method : methods) {
    const Measurement self =
        measure(self_shadow, method, {"block"}, kHighResolution, "block", options.threads);
    const Measurement dome =
        measure(curved, method, {"box"}, kHighResolution, "dome", options.threads);
    const bool image_based = method == "projective" || method == "map";
    const Measurement low =
        measure(resolution, method, {"box", "ball"}, kLowResolution, "floor", options.threads);
    const Measurement high = image_based ? measure(resolution, method, {"box", "ball"},
                                                   kHighResolution, "floor", options.threads)
                                         : low;
    json[method] = {{"self_shadow", to_json(self)},
                    {"curved_receiver", to_json(dome)},
                    {"resolution_low", to_json(low)},
                    {"resolution_high", to_json(high)}};
    md << "| " << method << " | " << pct(self.reproduced) << " | " << pct(dome.reproduced)
       << " | " << count(dome.stats.light_view_rays) << " | " << count(dome.stats.extra_primitives)
       << " | "
       << (image_based ? pct(low.mismatch) + " / " + pct(high.mismatch)
                       : pct(low.mismatch) + " (no resolution)")
       << " |\n";
  }
  json["resolutions"] = {kLowResolution, kHighResolution};
  const std::string table = md.str();
  write_text_file_atomic((fs::path(options.out_dir) / "homework.json").string(),
                         json.dump(2) + "\n");
  write_text_file_atomic((fs::path(options.out_dir) / "homework.md").string(), table);
  return table;
}

}  // namespace mapray
