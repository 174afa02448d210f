// `mapray bake SCENE -o DIR`: every baked solid texture of the scene (`bake = { voxel_size }`),
// made as a render would make it, written as DIR/NAME.vdb, a float grid named NAME with
// string metadata (mapray.scene, mapray.texture, mapray.voxel_size, mapray.sampling), so
// that other VDB tools open it and `type = "vdb"` reads it back; and every captured
// environment map (an `[envmaps.NAME]` without a file), captured as a render would capture it,
// written as DIR/NAME.exr in its layout's file form (environment_capture.h), which
// `file = "NAME.exr"` reads back: capture once, reuse without the capture's cost.
#pragma once

#include <string>
#include <vector>

#include "renderer/pipeline/render.h"
#include "renderer/scene/overrides.h"

namespace mapray {

struct BakeResult {
  std::vector<std::string> files;  // written, one per baked texture or captured map
  std::string summary;             // a line per grid or map
};

// Throws SceneError for the scene, UsageError when it bakes no texture and captures no map, IoError
// (or VdbFileError) for a file that cannot be written. options: its threads and memory budget.
BakeResult run_bake(const std::string& scene_path, const std::vector<Override>& overrides,
                    const std::string& out_dir, const RenderOptions& options);

}  // namespace mapray
