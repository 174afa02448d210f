// Bump mapping (Blinn 1978): a height texture h, times `scale` in world units, tilts the
// shading normal as if the surface were displaced by scale * h along it, without moving the
// surface. The geometric normal, ray offsets and which side a light is on are untouched.
//
// Method: with p_u, p_v the hit's tangents (dpdu, dpdv) and n its unit shading normal turned
// outwards (the side a displacement moves towards: a mesh's counter-clockwise side), the
// displaced surface p + s h n has, to first order in s,
//   n' = n + sigma s (h_u (n x p_v) - h_v (n x p_u)) / |p_u x p_v|,
// with sigma = +1 where p_u x p_v points outwards and -1 where it points inwards (the plane's
// uv turns that way), normalised and turned back to the ray's side. A positive height raises
// the surface outwards, as displacement does (displaced_mesh.h). h_u and h_v are central
// differences, (h(u + du) - h(u - du)) / (2 du), each lookup filtered over the hit's footprint like
// any texture lookup; the step du, dv is the texture's difference_step (one texel of the mip level
// the footprint selects, or half the footprint for procedural heights), so that a bump map
// seen from afar is differentiated at the scale it is filtered at and does not sparkle.
//
// The bump terminator: a light the tilted normal faces but the smooth normal (the one before
// bumping) faces less is shadowed by Chiang, Li and Burley's 2019 term, with
// G = min(1, (n_s . l) / ((n_b . l) (n_s . n_b))) and the cosine scaled by -G^3 + G^2 + G,
// which fades light smoothly towards the smooth surface's terminator instead of cutting it
// off at the geometric one. `terminator = "none"` leaves the cosine as it is (a hard
// terminator from the geometric test) so that the term's effect can be measured.
// Known failure modes (what the reference, true displacement, shows and bump mapping cannot):
// silhouettes stay smooth, bumps do not hide each other (self-occlusion) nor cast shadows on
// each other (self-shadowing), and the first-order normal is wrong where s h is large against
// the surface's curvature radius.
#pragma once

#include <memory>

#include "renderer/core/named_values.h"
#include "renderer/core/surface_hit.h"
#include "textures/texture.h"

namespace mapray {

enum class BumpTerminator { kChiang, kNone };
const NamedValues<BumpTerminator>& bump_terminator_names();  // the default (chiang) first

struct BumpMap {
  std::shared_ptr<const Texture> height;
  float scale = 1.0f;  // world units per unit of height
  BumpTerminator terminator = BumpTerminator::kChiang;
};

// The bumped shading normal at hit (unit, on the side of hit.shading_normal). `query` is the
// hit's texture lookup (uv and footprint); hit carries dpdu and dpdv.
glm::vec3 bumped_normal(const BumpMap& bump, const SurfaceHit& hit, const TextureQuery& query);

// Chiang et al.'s factor on the cosine for light direction `wi`, given the smooth normal and
// the bumped one (both unit, same side); 1 where the bump does not tilt towards the light.
float bump_shadowing(const glm::vec3& smooth_normal, const glm::vec3& bumped_normal,
                     const glm::vec3& wi);

}  // namespace mapray
