// Where a ray meets a surface, with everything shading and texturing need. Shapes fill it
// (shape.h); only the fields a hit's material asks for are computed.
#pragma once

#include <glm/glm.hpp>

#include "renderer/core/ray.h"

namespace mapray {

class Shape;

// Optional parts of a hit, as a bit set. The point, normals, t, and (when the ray carries a
// differential or a cone) the footprint dp, dn_dx, dn_dy are always filled.
enum HitField : unsigned {
  kHitUv = 1u << 0,           // uv, and with a footprint duv_dx / duv_dy
  kHitTangents = 1u << 1,     // dpdu, dpdv, dndu, dndv
  kHitObjectPoint = 1u << 2,  // object_point (solid textures that follow their object)
};
using HitFields = unsigned;

struct SurfaceHit {
  float t = 0.0f;
  glm::vec3 position{0.0f};
  glm::vec3 object_point{0.0f};      // position in the shape's object space (kHitObjectPoint)
  glm::vec3 geometric_normal{0.0f};  // unit, facing the incoming ray
  glm::vec3 shading_normal{0.0f};    // unit, same side as geometric_normal
  glm::vec2 uv{0.0f};
  HitDifferential dp;                    // footprint on the tangent plane
  glm::vec2 duv_dx{0.0f}, duv_dy{0.0f};  // footprint in uv (least squares)
  glm::vec3 dn_dx{0.0f}, dn_dy{0.0f};    // change of the shading normal across it
  // Derivatives of the point and of the shading normal (as filled, facing the ray) along u and
  // v (kHitTangents); where uv does not parameterise the surface, an arbitrary tangent frame.
  glm::vec3 dpdu{0.0f}, dpdv{0.0f}, dndu{0.0f}, dndv{0.0f};
  // Whether the ray met the side the surface's outward normal faces (a mesh's: the side its
  // triangles wind counter-clockwise around), which displacement moves towards (kHitTangents).
  bool front_face = true;
  // The mesh's interpolated TANGENT (mesh.h; kHitTangents on meshes that have them, else
  // zero): the frame a normal map is read in.
  glm::vec4 tangent{0.0f};
  const Shape* shape = nullptr;  // its object_from_world() places object_point
  unsigned geometry_id = 0;
  int material = 0;
  glm::vec3 ray_origin{0.0f};  // of the ray that found the hit (the eye for camera rays)
};

}  // namespace mapray
