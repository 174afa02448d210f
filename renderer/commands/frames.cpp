#include "renderer/commands/frames.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "renderer/commands/compare.h"
#include "renderer/core/errors.h"
#include "renderer/core/image.h"
#include "renderer/core/temporary_file.h"
#include "renderer/core/text.h"
#include "renderer/pipeline/approximations.h"
#include "renderer/pipeline/scene_loader.h"

namespace mapray {

namespace fs = std::filesystem;

namespace {

constexpr size_t kMaxFrames = 10000;  // frame_0000 .. frame_9999 sort as they are numbered

// The frame's edits as path → value (a later edit of a path wins, as --set applies them).
std::map<std::string, std::string> edit_map(const FrameEdits& frame) {
  std::map<std::string, std::string> out;
  for (const Override& o : frame.sets) out[o.path] = o.value;
  return out;
}

// The lights whose settings differ between two frames, when nothing but lights and render
// settings does (and every such light is one of the scenes'); nullopt otherwise.
std::optional<std::set<std::string>> changed_lights(const FrameEdits& before,
                                                    const FrameEdits& after,
                                                    const SceneDesc& before_scene,
                                                    const SceneDesc& after_scene) {
  const std::map<std::string, std::string> a = edit_map(before), b = edit_map(after);
  std::set<std::string> paths;
  for (const auto& [path, value] : a)
    if (!b.count(path) || b.at(path) != value) paths.insert(path);
  for (const auto& [path, value] : b)
    if (!a.count(path)) paths.insert(path);
  std::set<std::string> lights;
  for (const std::string& path : paths) {
    if (path.rfind("render.", 0) == 0) continue;
    if (path.rfind("lights.", 0) != 0) return std::nullopt;
    const size_t end = path.find('.', 7);
    const std::string name = path.substr(7, end == std::string::npos ? end : end - 7);
    if (end == std::string::npos ||
        (!before_scene.lights.count(name) && !after_scene.lights.count(name)))
      return std::nullopt;
    lights.insert(name);
  }
  return lights;
}

std::string frame_file_name(size_t index, const std::string& extension) {
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%04zu", index);
  return name + extension;
}

}  // namespace

std::vector<FrameEdits> read_frames_file(const std::string& path) {
  std::ifstream in(path);
  if (!in || fs::is_directory(path)) throw IoError(path, "cannot read the frames file");
  std::vector<FrameEdits> frames;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    if (!text.empty() && text.back() == '\r') text.pop_back();  // CRLF
    const size_t first = text.find_first_not_of(" \t");
    if (first != std::string::npos && text[first] == '#') continue;
    FrameEdits frame;
    frame.line = line;
    size_t start = 0;
    while (start <= text.size()) {
      size_t end = text.find(';', start);
      if (end == std::string::npos) end = text.size();
      const std::string edit = text.substr(start, end - start);
      if (edit.find_first_not_of(" \t") != std::string::npos) {
        try {
          frame.sets.push_back(parse_override(edit));
        } catch (const UsageError& e) {
          throw SceneError(FileLoc{path, line, int(start) + 1},
                           "expected PATH=VALUE edits separated by ';', got '" + edit + "'");
        }
      }
      start = end + 1;
    }
    frames.push_back(std::move(frame));
    if (frames.size() > kMaxFrames)
      throw SceneError(FileLoc{path, line}, "more than " + std::to_string(kMaxFrames) + " frames");
  }
  if (in.bad()) throw IoError(path, "cannot read the frames file");
  if (frames.empty()) throw SceneError(FileLoc{path}, "the frames file holds no frame");
  return frames;
}

std::string run_frames(const std::string& scene_path, const std::vector<Override>& overrides,
                       const FramesOptions& options) {
  const std::vector<FrameEdits> frames = read_frames_file(options.frames_file);
  std::vector<SceneDesc> scenes;
  for (const FrameEdits& frame : frames) {
    std::vector<Override> sets = overrides;
    sets.insert(sets.end(), frame.sets.begin(), frame.sets.end());
    try {
      scenes.push_back(load_scene(scene_path, sets));
    } catch (const SceneError& e) {
      // An edit of the frame's own is reported at its line; the scene's errors stay the scene's.
      for (const Override& o : frame.sets) {
        if (e.loc().file != "--set " + o.path) continue;
        throw SceneError(
            FileLoc{options.frames_file, frame.line, 1},
            "frame " + std::to_string(scenes.size()) + ", edit '" + o.path + "': " + e.message());
      }
      throw;
    }
  }

  LightMapHistory history;
  history.rebake = options.rebake;
  RenderOptions render = options.render;
  render.lightmaps = &history;
  nlohmann::json report = {{"scene", scene_path},
                           {"rebake", std::string(name_of(rebake_names(), options.rebake))},
                           {"frames", nlohmann::json::array()}};
  std::vector<Image> films;
  std::ostringstream summary;
  for (size_t k = 0; k < scenes.size(); ++k) {
    history.changed_lights =
        k == 0 ? std::nullopt : changed_lights(frames[k - 1], frames[k], scenes[k - 1], scenes[k]);
    render.progress_label = "frame " + std::to_string(k + 1) + "/" + std::to_string(scenes.size());
    RenderResult result = render_scene(scenes[k], render);
    nlohmann::json entry = {{"frame", k},
                            {"line", frames[k].line},
                            {"build_s", result.build_s},
                            {"render_s", result.render_s},
                            {"partial", history.changed_lights.has_value()}};
    nlohmann::json sets = nlohmann::json::array();
    for (const Override& o : frames[k].sets) sets.push_back(o.path + "=" + o.value);
    entry["sets"] = sets;
    summary << "frame " << k << ": render " << format_number(result.render_s, "%.3f") << " s";
    for (const auto& [name, figures] : result.figures) {
      if (!figures.lightmap) continue;
      const LightMapFigures& m = *figures.lightmap;
      entry["lightmaps"][name] = {{"luxels", m.luxels},
                                  {"baked_luxels", m.baked_luxels},
                                  {"shadow_rays", m.shadow_rays},
                                  {"bake_s", m.bake_s}};
      summary << ", " << name << " baked " << m.baked_luxels << "/" << m.luxels << " luxels in "
              << format_number(m.bake_s, "%.3f") << " s";
    }
    if (options.reference) {
      RenderOptions plain = options.render;
      plain.progress_label = "reference " + std::to_string(k + 1);
      const RenderResult reference =
          render_scene(to_reference(scenes[k], scenes[k].render.spp), plain);
      const Comparison comparison = compare_renders(result, reference, std::nullopt);
      entry["rmse"] = comparison.image.rmse;
      entry["psnr_db"] = comparison.image.psnr_db;
      entry["reference_render_s"] = reference.render_s;
      summary << ", rmse " << format_number(comparison.image.rmse, "%.4g");
    }
    summary << "\n";
    report["frames"].push_back(entry);
    films.push_back(std::move(result.film));
  }

  create_output_folder(options.out_dir);
  OutputGroup outputs;
  for (size_t k = 0; k < films.size(); ++k) {
    const std::string target =
        (fs::path(options.out_dir) / frame_file_name(k, options.extension)).string();
    write_image(films[k], outputs.add(target));
  }
  outputs.commit();
  write_text_file_atomic((fs::path(options.out_dir) / "frames.json").string(),
                         report.dump(1) + "\n");
  return summary.str();
}

}  // namespace mapray
