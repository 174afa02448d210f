// Normal mapping (glTF's normalTexture): a texture stores the shading normal in the surface's
// tangent frame, as (r, g, b) = (n + 1) / 2, and the renderer turns it into world space.
//
// Method: with N the hit's shading normal turned outwards (the side the mesh winds
// counter-clockwise around, which the map's +z means), T the interpolated vertex tangent made
// perpendicular to N and B = w N x T (glTF's TANGENT convention, mesh.h), the stored normal
// n = 2 rgb - 1 with its x and y times `scale` gives normalize(n.x T + n.y B + n.z N), turned
// back to the ray's side. The lookup is filtered like any texture (mip levels average the
// normals; the sum is renormalised), so a normal map far away flattens instead of sparkling.
// The material applies Chiang et al.'s terminator term to it as to a bump map (bump.h).
// Known failure modes: the same as bump mapping's (smooth silhouettes, no self-shadowing), plus
// a tangent frame that differs from the one the map was baked in (other tangents than the
// file's, or generated ones) tilts the normals the wrong way.
#pragma once

#include <memory>

#include "renderer/core/surface_hit.h"
#include "textures/texture.h"

namespace mapray {

struct NormalMap {
  std::shared_ptr<const Texture> texture;  // linear values
  float scale = 1.0f;                      // glTF normalTexture.scale
};

// The mapped shading normal at hit (unit, on the side of hit.shading_normal); the hit's own
// where it has no usable tangent.
glm::vec3 mapped_normal(const NormalMap& map, const SurfaceHit& hit, const TextureQuery& query);

}  // namespace mapray
