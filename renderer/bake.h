// `mapray bake SCENE -o DIR`: every baked solid texture of the scene (`bake = { voxel_size }`),
// made as a render would make it, written as DIR/NAME.vdb, a float grid named NAME with
// string metadata (mapray.scene, mapray.texture, mapray.voxel_size, mapray.sampling), so
// that other VDB tools open it and `type = "vdb"` reads it back.
#pragma once

#include <string>
#include <vector>

#include "renderer/render.h"
#include "renderer/scene/overrides.h"

namespace mapray {

struct BakeResult {
  std::vector<std::string> files;  // written, one per baked texture
  std::string summary;             // a line per grid
};

// Throws SceneError for the scene, UsageError when it bakes no texture, IoError (or
// VdbFileError) for a file that cannot be written.
// options: its threads and memory budget.
BakeResult run_bake(const std::string& scene_path, const std::vector<Override>& overrides,
                    const std::string& out_dir, const RenderOptions& options);

}  // namespace mapray
