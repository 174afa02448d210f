#include "renderer/commands/bake.h"

#include <filesystem>

#include "renderer/core/errors.h"
#include "renderer/core/text.h"
#include "renderer/integrator/frame.h"
#include "renderer/pipeline/build.h"
#include "renderer/pipeline/environment_capture.h"
#include "renderer/pipeline/memory_budget.h"
#include "renderer/pipeline/scene_loader.h"
#include "renderer/textures/texture_desc.h"

namespace mapray {

namespace {

// The baked solid texture `name` as DIR/NAME.vdb, or a line saying why it is not there.
void write_grid(const BuiltScene& built, const SceneDesc& scene, const std::string& scene_path,
                const std::string& name, const std::string& out_dir, BakeResult& result) {
  const auto found = built.grid_textures.find(name);
  if (found == built.grid_textures.end() || !found->second->grid() ||
      found->second->grid()->active_voxel_count() == 0) {
    result.summary += name + ": not baked (no object's material uses it)\n";
    return;
  }
  const VdbGrid& grid = *found->second->grid();
  const SolidBakeDesc& bake = *scene.textures.at(name)->bake();
  const std::string path = (std::filesystem::path(out_dir) / (name + ".vdb")).string();
  grid.write(path, name,
             {{"mapray.scene", scene_path},
              {"mapray.texture", name},
              {"mapray.voxel_size", format_number(grid.voxel_size())},
              {"mapray.sampling", std::string(name_of(grid_sampling_names(), bake.sampling))}});
  result.files.push_back(path);
  result.summary += path + ": " + std::to_string(grid.active_voxel_count()) + " voxels, " +
                    std::to_string(grid.leaf_count()) + " leaves, " +
                    format_number(double(grid.memory_bytes()) / (1 << 20), "%.2f") + " MiB\n";
}

// The captured environment map `name` as DIR/NAME.exr, or a line saying why it is not there.
void write_envmap(const BuiltScene& built, const SceneDesc& scene, const std::string& name,
                  const std::string& out_dir, BakeResult& result) {
  const auto found = built.envmaps.find(name);
  if (found == built.envmaps.end()) {
    result.summary += name + ": not captured (no mirror reads it)\n";
    return;
  }
  const Image image = environment_file_image(*found->second);
  const std::string path = (std::filesystem::path(out_dir) / (name + ".exr")).string();
  write_image(image, path);
  result.files.push_back(path);
  result.summary +=
      path + ": " +
      std::string(name_of(environment_layout_names(), scene.envmaps.at(name).layout)) + ", " +
      std::to_string(image.width()) + "x" + std::to_string(image.height()) + "\n";
}

}  // namespace

BakeResult run_bake(const std::string& scene_path, const std::vector<Override>& overrides,
                    const std::string& out_dir, const RenderOptions& options) {
  const SceneDesc scene = load_scene(scene_path, overrides);
  std::vector<std::string> grids, envmaps;
  for (const auto& [name, texture] : scene.textures)
    if (texture->bake()) grids.push_back(name);
  for (const auto& [name, map] : scene.envmaps)
    if (map.file.empty()) envmaps.push_back(name);
  if (grids.empty() && envmaps.empty()) {
    throw UsageError(scene_path +
                     ": the scene bakes nothing (give a solid texture bake = { voxel_size = S }, "
                     "or an environment map without a file)");
  }
  MemoryLedger ledger = budget_ledger(scene, options.max_memory_bytes);
  const std::unique_ptr<BuiltScene> built =
      build_scene(scene, resolve_threads(options.threads), nullptr, &ledger);
  // Made only now, so that a scene error leaves nothing behind.
  create_output_folder(out_dir);
  BakeResult result;
  for (const std::string& name : grids)
    write_grid(*built, scene, scene_path, name, out_dir, result);
  for (const std::string& name : envmaps) write_envmap(*built, scene, name, out_dir, result);
  return result;
}

}  // namespace mapray
