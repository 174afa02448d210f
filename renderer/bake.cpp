#include "renderer/bake.h"

#include <filesystem>

#include "renderer/core/errors.h"
#include "renderer/core/text.h"
#include "renderer/frame.h"
#include "renderer/memory_budget.h"
#include "renderer/scene/build.h"
#include "renderer/scene/scene_loader.h"

namespace mapray {

BakeResult run_bake(const std::string& scene_path, const std::vector<Override>& overrides,
                    const std::string& out_dir, const RenderOptions& options) {
  const SceneDesc scene = load_scene(scene_path, overrides);
  std::vector<std::string> baked;
  for (const auto& [name, texture] : scene.textures)
    if (texture.bake) baked.push_back(name);
  if (baked.empty()) {
    throw UsageError(
        scene_path +
        ": the scene bakes no texture (give a solid texture bake = { voxel_size = S })");
  }
  check_memory_budget(scene, options.max_memory_bytes);
  const std::unique_ptr<BuiltScene> built = build_scene(scene, resolve_threads(options.threads));
  // Made only now, so that a scene error leaves nothing behind.
  create_output_folder(out_dir);
  BakeResult result;
  for (const std::string& name : baked) {
    const auto found = built->grid_textures.find(name);
    if (found == built->grid_textures.end() || !found->second->grid() ||
        found->second->grid()->active_voxel_count() == 0) {
      result.summary += name + ": not baked (no object's material uses it)\n";
      continue;
    }
    const VdbGrid& grid = *found->second->grid();
    const SolidBakeDesc& bake = *scene.textures.at(name).bake;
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
  return result;
}

}  // namespace mapray
