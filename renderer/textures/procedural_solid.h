// `type = "fbm"`, `"turbulence"`, `"marble"`, `"wood"`: a procedural solid texture, a pattern
// evaluated in 3D (textures/solid/procedural_solid.h), keys `space`, `transform`, `seed`,
// `octaves`, `lacunarity`, `gain`, `bands` (marble), `rings` (wood), `distortion` (both),
// `colors`, and `filter` or `bake = { voxel_size, sampling }` (the approximation; the exact
// function, every octave at every lookup, is the reference).
#pragma once

#include <memory>
#include <optional>

#include "renderer/textures/texture_desc.h"
#include "textures/solid/procedural_solid.h"

namespace mapray {

struct ProceduralSolidTextureDesc final : TextureDesc {
  ProceduralSolidTexture::Params solid;
  ProceduralSolidTexture::Filter filter = ProceduralSolidTexture::Filter::kClamp;
  std::optional<SolidBakeDesc> grid_bake;  // none: evaluated at every lookup

  std::shared_ptr<Texture> make(const TextureContext& context) const override;
  void declare_approximation(bool in_use, std::vector<Approximation>& out) const override;
  const SolidBakeDesc* bake() const override { return grid_bake ? &*grid_bake : nullptr; }
  static std::shared_ptr<TextureDesc> read(TextureReading& reading);
};

}  // namespace mapray
