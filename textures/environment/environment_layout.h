// How an environment map's texels stand for directions: the lecture's three
// parameterisations, each with its own failure mode.
//
// Conventions (a viewer at the centre, facing -z with +y up, sees the map's "front"):
// - lat-long (equirectangular), one face 2N x N: u = 1/2 + phi / 2 pi with phi = atan2(x, -z)
//   (the centre column faces -z, +x lies to the right), v = theta / pi with theta the angle
//   from +y (row 0 is straight up). Its texels shrink towards the poles, where a row of them
//   stands for one direction.
// - cube, six faces N x N, in the order of a horizontal cross read row by row:
//   +y (top), -x (left), -z (front), +x (right), +z (back), -y (bottom). Each face has a
//   forward axis, a right axis and a down axis (forward = right x down, so the faces unfold
//   into the cross without mirroring); a direction goes to the face of its major axis, at
//   (a, b) = (d.right, d.down) / d.forward in [-1, 1]^2. Seams run along the cube's edges.
// - sphere (a mirror ball photographed from +z, looking towards -z), one face N x N: the ball's
//   normal n = normalize(d + (0, 0, 1)) at disc point (n.x, n.y), u = (1 + n.x) / 2,
//   v = (1 - n.y) / 2. The centre reflects +z; the rim reflects -z, one direction smeared
//   over a circle (the singularity straight behind the ball). It is equal-area: every texel
//   inside the disc stands for the same solid angle, 4 (2 / N)^2.
// u and v run over [0, 1] across a face, v down (as image rows do).
#pragma once

#include <array>

#include <glm/glm.hpp>

#include "renderer/core/named_values.h"

namespace mapray {

enum class EnvironmentLayout { kLatLong, kCube, kSphere };
const NamedValues<EnvironmentLayout>& environment_layout_names();

struct MapPoint {
  int face = 0;
  glm::vec2 uv{0.0f};
};

struct CubeFace {
  glm::vec3 forward, right, down;
};
// In face order (see the conventions above).
const std::array<CubeFace, 6>& cube_faces();

int face_count(EnvironmentLayout layout);
// A face's size in texels for a map of `resolution` (the lat-long's height, the cube's face,
// the sphere's diameter).
glm::ivec2 face_size(EnvironmentLayout layout, int resolution);

// Where the unit direction d lies on the map.
MapPoint to_map(EnvironmentLayout layout, const glm::vec3& d);
// The unit direction at a face point; for the sphere, points outside the disc take the
// rim's direction at their angle.
glm::vec3 to_direction(EnvironmentLayout layout, const MapPoint& point);
// The solid angle a texel at `point` stands for, on a map of `resolution`.
float texel_solid_angle(EnvironmentLayout layout, const MapPoint& point, int resolution);

}  // namespace mapray
