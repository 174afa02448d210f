// Bakes a solid texture (`bake = { voxel_size }`, textures/solid/baked_solid.h) around the
// surfaces whose materials use it, once the scene's shapes exist: their triangles in the
// texture's space, how far the true surfaces may stray from them, the voxel size ("auto":
// from the camera), the memory check, the grid, and its figures.
#pragma once

#include <string>
#include <vector>

#include "renderer/core/camera.h"
#include "renderer/core/shape.h"
#include "renderer/scene/figures.h"
#include "renderer/scene/memory_ledger.h"
#include "renderer/scene/scene_desc.h"
#include "renderer/textures/texture_desc.h"
#include "textures/solid/baked_solid.h"

namespace mapray {

// Bakes `texture` around `users` and returns its grid's figures, its lookups timed against
// the exact function's. voxel_size "auto" (0): one voxel per pixel where the camera sees the
// surfaces finest (their vertices and points at 1/32 of their longest edge, in view), coarsened
// with a warning to fit kMaxBakeBytes. Throws SceneError (at desc.loc) for a surface the bake
// cannot see (made inside Embree), an explicit voxel size whose band is estimated past
// kMaxBakeBytes (before anything is allocated), a band `ledger` (when given) cannot hold
// beside what it holds already, and "auto" with no surface in view.
GridFigures bake_texture(const std::string& name, const SolidBakeDesc& desc,
                         const std::vector<const Shape*>& users, const Camera& camera,
                         BakedSolidTexture& texture, MemoryLedger* ledger = nullptr);

// A grid's size: active voxels, leaves, a dense grid's bytes.
GridFigures grid_figures(const VdbGrid& grid);

}  // namespace mapray
