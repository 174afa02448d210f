// Rays and their differentials (Igehy 1999, "Tracing Ray Differentials").
//
// A differential is the first-order change of a ray's origin and direction per pixel step in
// x and y. It travels with the ray, is transferred to each hit's tangent plane, and through
// perfect mirror reflection, so every hit knows the size of its pixel footprint.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/glm.hpp>

namespace mapray {

inline constexpr float kInfinity = std::numeric_limits<float>::infinity();

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit length
  float tmin = 0.0f;
  float tmax = kInfinity;
};

struct RayDifferential {
  glm::vec3 dorigin_dx{0.0f}, dorigin_dy{0.0f};
  glm::vec3 ddirection_dx{0.0f}, ddirection_dy{0.0f};
  bool valid = false;  // false: no footprint known (lookups fall back to a point sample)
};

// A ray cone (Akenine-Moller et al., "Texture Level of Detail Strategies for Real-Time Ray
// Tracing", Ray Tracing Gems 2019, ch. 20): the pixel's footprint as one width that grows by
// `spread` per unit distance. Cheaper than a differential and isotropic across the ray.
struct RayCone {
  float width = 0.0f;   // at the ray's origin
  float spread = 0.0f;  // angle (radians) the width grows by per unit distance
  bool valid = false;
};

// Derivatives of the hit point with respect to pixel x and y, on the surface's tangent plane.
struct HitDifferential {
  glm::vec3 dp_dx{0.0f}, dp_dy{0.0f};
};

// Transfers a differential to a hit at distance t on a surface with unit normal n:
// dt/dx = -((dP + t dD) . n) / (D . n);  dP'/dx = dP + t dD + (dt/dx) D.
// At grazing angles D . n -> 0; the result is clamped rather than made infinite.
HitDifferential transfer_to_hit(const Ray& ray, const RayDifferential& diff, float t,
                                const glm::vec3& n);

// The footprint of a cone at a hit at distance t on a surface with unit normal n, as two
// tangent vectors: the cone's width stretched by 1/|cos| along the ray's projection (the
// major axis) and the width across it. Clamped at grazing angles like transfer_to_hit.
HitDifferential cone_footprint(const Ray& ray, const RayCone& cone, float t, const glm::vec3& n);

// The cone leaving a mirror at the hit: the width it reached, and a spread changed by twice
// the normal's turn across it (curvature times width): wider off convex surfaces (curvature
// > 0), narrower, even converging, off concave ones (< 0); unchanged off flat ones.
RayCone reflect_cone(const RayCone& cone, float t, float curvature);

// The differential of the mirror-reflected ray leaving the hit (Igehy eq. 14):
// R = D - 2 (D.n) n;  dR = dD - 2 [ (D.n) dn + (dD.n + D.dn) n ].
// dn_dx/dn_dy are the derivatives of the unit shading normal across the footprint.
RayDifferential reflect_differential(const Ray& ray, const RayDifferential& diff,
                                     const HitDifferential& hit, const glm::vec3& n,
                                     const glm::vec3& dn_dx, const glm::vec3& dn_dy);

// The largest of a vector's components in magnitude.
inline float max_abs(const glm::vec3& v) {
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

// How far a ray leaving a hit at point p, reached at distance t, must start off the surface
// to clear it: float spacing grows with |p|, and the hit point's own error grows with t.
inline float spawn_offset(const glm::vec3& p, float t) {
  float magnitude = std::max({1.0f, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  return 1e-4f * magnitude + 4e-6f * t;
}

// The origin of a ray leaving p in direction d: moved by offset along n, to d's side.
inline glm::vec3 spawn_origin(const glm::vec3& p, const glm::vec3& n, const glm::vec3& d,
                              float offset) {
  return p + (glm::dot(n, d) < 0.0f ? -offset : offset) * n;
}

// No component is infinite or NaN.
inline bool all_finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// A unit axis not parallel to the unit vector d (to build a frame around d).
inline glm::vec3 axis_not_parallel_to(const glm::vec3& d) {
  return std::abs(d.y) < 0.999f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
}

inline glm::vec3 reflect(const glm::vec3& d, const glm::vec3& n) {
  return d - 2.0f * glm::dot(d, n) * n;
}

}  // namespace mapray
