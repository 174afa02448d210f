// The lat-long, cube and sphere parameterisations; see environment_layout.h.
#include "textures/environment/environment_layout.h"

#include <algorithm>
#include <cmath>

namespace mapray {

namespace {

constexpr float kPi = 3.14159265358979f;

MapPoint to_latlong(const glm::vec3& d) {
  const float phi = std::atan2(d.x, -d.z);
  const float theta = std::acos(std::clamp(d.y, -1.0f, 1.0f));
  return {0, {0.5f + phi / (2.0f * kPi), theta / kPi}};
}

glm::vec3 from_latlong(glm::vec2 uv) {
  const float phi = (uv.x - 0.5f) * 2.0f * kPi, theta = uv.y * kPi;
  return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

MapPoint to_cube(const glm::vec3& d) {
  const glm::vec3 m = glm::abs(d);
  const int axis = (m.x >= m.y && m.x >= m.z) ? 0 : (m.y >= m.z ? 1 : 2);
  const bool positive = d[axis] > 0.0f;
  // Faces by axis and sign, in the order of cube_faces().
  static constexpr int kFace[3][2] = {{1, 3}, {5, 0}, {2, 4}};
  const int face = kFace[axis][positive ? 1 : 0];
  const CubeFace& f = cube_faces()[size_t(face)];
  const float along = glm::dot(d, f.forward);
  const glm::vec2 ab(glm::dot(d, f.right) / along, glm::dot(d, f.down) / along);
  return {face, 0.5f * (ab + 1.0f)};
}

glm::vec3 from_cube(const MapPoint& p) {
  const CubeFace& f = cube_faces()[size_t(p.face)];
  const glm::vec2 ab = 2.0f * p.uv - 1.0f;
  return glm::normalize(f.forward + ab.x * f.right + ab.y * f.down);
}

MapPoint to_sphere(const glm::vec3& d) {
  const glm::vec3 half = d + glm::vec3(0.0f, 0.0f, 1.0f);
  const float length = glm::length(half);
  // Straight behind: any point of the rim; the bottom one.
  const glm::vec3 n = length > 1e-12f ? half / length : glm::vec3(0.0f, -1.0f, 0.0f);
  return {0, {0.5f * (1.0f + n.x), 0.5f * (1.0f - n.y)}};
}

glm::vec3 from_sphere(glm::vec2 uv) {
  glm::vec2 disc(2.0f * uv.x - 1.0f, 1.0f - 2.0f * uv.y);
  const float r2 = glm::dot(disc, disc);
  if (r2 > 1.0f) disc /= std::sqrt(r2);
  const glm::vec3 n(disc, std::sqrt(std::max(0.0f, 1.0f - glm::dot(disc, disc))));
  // The view ray (0, 0, -1) mirrored about n.
  return glm::normalize(glm::vec3(0.0f, 0.0f, -1.0f) + 2.0f * n.z * n);
}

}  // namespace

const NamedValues<EnvironmentLayout>& environment_layout_names() {
  static const NamedValues<EnvironmentLayout> names = {{"latlong", EnvironmentLayout::kLatLong},
                                                       {"cube", EnvironmentLayout::kCube},
                                                       {"sphere", EnvironmentLayout::kSphere}};
  return names;
}

const std::array<CubeFace, 6>& cube_faces() {
  static const std::array<CubeFace, 6> faces = {{
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},    // +y, top: above the front
      {{-1, 0, 0}, {0, 0, -1}, {0, -1, 0}},  // -x, left
      {{0, 0, -1}, {1, 0, 0}, {0, -1, 0}},   // -z, front
      {{1, 0, 0}, {0, 0, 1}, {0, -1, 0}},    // +x, right
      {{0, 0, 1}, {-1, 0, 0}, {0, -1, 0}},   // +z, back
      {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},    // -y, bottom: below the front
  }};
  return faces;
}

int face_count(EnvironmentLayout layout) {
  return layout == EnvironmentLayout::kCube ? 6 : 1;
}

glm::ivec2 face_size(EnvironmentLayout layout, int resolution) {
  return layout == EnvironmentLayout::kLatLong ? glm::ivec2(2 * resolution, resolution)
                                               : glm::ivec2(resolution);
}

MapPoint to_map(EnvironmentLayout layout, const glm::vec3& d) {
  switch (layout) {
    case EnvironmentLayout::kLatLong:
      return to_latlong(d);
    case EnvironmentLayout::kCube:
      return to_cube(d);
    case EnvironmentLayout::kSphere:
      return to_sphere(d);
  }
  return {};
}

glm::vec3 to_direction(EnvironmentLayout layout, const MapPoint& point) {
  switch (layout) {
    case EnvironmentLayout::kLatLong:
      return from_latlong(point.uv);
    case EnvironmentLayout::kCube:
      return from_cube(point);
    case EnvironmentLayout::kSphere:
      return from_sphere(point.uv);
  }
  return {};
}

float texel_solid_angle(EnvironmentLayout layout, const MapPoint& point, int resolution) {
  const float n = float(resolution);
  switch (layout) {
    case EnvironmentLayout::kLatLong:  // (pi / N) rows times (2 pi / 2N) sin(theta) columns
      return (kPi / n) * (kPi / n) * std::max(std::sin(point.uv.y * kPi), 0.5f / n);
    case EnvironmentLayout::kCube: {  // (2 / N)^2 on the face plane, seen at distance and slant
      const glm::vec2 ab = 2.0f * point.uv - 1.0f;
      const float slant = 1.0f + glm::dot(ab, ab);
      return (2.0f / n) * (2.0f / n) / (slant * std::sqrt(slant));
    }
    case EnvironmentLayout::kSphere:
      return 4.0f * (2.0f / n) * (2.0f / n);
  }
  return 0.0f;
}

}  // namespace mapray
