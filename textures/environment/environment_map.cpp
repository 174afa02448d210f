// Filtered lookups in an environment map; see environment_map.h.
#include "textures/environment/environment_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mapray {

const NamedValues<EnvironmentMap::Filter>& EnvironmentMap::filter_names() {
  static const NamedValues<Filter> names = {{"trilinear", Filter::kTrilinear},
                                            {"bilinear", Filter::kBilinear}};
  return names;
}

EnvironmentMap::EnvironmentMap(EnvironmentLayout layout, int resolution,
                               const std::vector<Image>& faces, Filter filter)
    : layout_(layout), resolution_(resolution), filter_(filter) {
  const glm::ivec2 size = face_size(layout, resolution);
  if (resolution < 1 || int(faces.size()) != face_count(layout)) {
    throw std::invalid_argument("EnvironmentMap: wrong number of faces or resolution");
  }
  const auto levels =
      filter == Filter::kTrilinear ? MipPyramid::Levels::kAll : MipPyramid::Levels::kBaseOnly;
  for (const Image& face : faces) {
    if (face.width() != size.x || face.height() != size.y) {
      throw std::invalid_argument("EnvironmentMap: a face of the wrong size");
    }
    faces_.emplace_back(face, levels);
  }
}

size_t EnvironmentMap::memory_bytes() const {
  size_t bytes = 0;
  for (const MipPyramid& face : faces_) bytes += face.memory_bytes();
  return bytes;
}

glm::vec3 EnvironmentMap::tap(int level, int face, int x, int y) const {
  const MipPyramid& pyramid = faces_[size_t(face)];
  const int w = pyramid.width(level), h = pyramid.height(level);
  if (x >= 0 && x < w && y >= 0 && y < h) return pyramid.texel(level, x, y);
  switch (layout_) {
    case EnvironmentLayout::kLatLong:  // around in u; over a pole, clamped
      return pyramid.texel(level, ((x % w) + w) % w, std::clamp(y, 0, h - 1));
    case EnvironmentLayout::kSphere:
      return pyramid.texel(level, std::clamp(x, 0, w - 1), std::clamp(y, 0, h - 1));
    case EnvironmentLayout::kCube: {  // the texel centre's direction, on the face it lies on
      const glm::vec2 uv((float(x) + 0.5f) / float(w), (float(y) + 0.5f) / float(h));
      const CubeFace& f = cube_faces()[size_t(face)];
      const glm::vec2 ab = 2.0f * uv - 1.0f;
      const MapPoint there = to_map(layout_, f.forward + ab.x * f.right + ab.y * f.down);
      const MipPyramid& other = faces_[size_t(there.face)];
      const int ox = std::clamp(int(there.uv.x * float(w)), 0, w - 1);
      const int oy = std::clamp(int(there.uv.y * float(h)), 0, h - 1);
      return other.texel(level, ox, oy);
    }
  }
  return glm::vec3(0.0f);
}

glm::vec3 EnvironmentMap::bilinear(int level, const MapPoint& point) const {
  const MipPyramid& pyramid = faces_[size_t(point.face)];
  const float x = point.uv.x * float(pyramid.width(level)) - 0.5f;
  const float y = point.uv.y * float(pyramid.height(level)) - 0.5f;
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const float fx = x - float(x0), fy = y - float(y0);
  const glm::vec3 top =
      glm::mix(tap(level, point.face, x0, y0), tap(level, point.face, x0 + 1, y0), fx);
  const glm::vec3 bottom =
      glm::mix(tap(level, point.face, x0, y0 + 1), tap(level, point.face, x0 + 1, y0 + 1), fx);
  return glm::mix(top, bottom, fy);
}

glm::vec3 EnvironmentMap::lookup(const glm::vec3& d, float angle) const {
  if (!std::isfinite(d.x + d.y + d.z)) return glm::vec3(0.0f);  // a degenerate reflection
  const MapPoint point = to_map(layout_, d);
  const int last = faces_[size_t(point.face)].levels() - 1;
  if (filter_ == Filter::kBilinear || last == 0 || !(angle > 0.0f)) return bilinear(0, point);
  const float texel = std::sqrt(texel_solid_angle(layout_, point, resolution_));
  const float level = std::clamp(std::log2(angle / texel), 0.0f, float(last));
  const int fine = std::min(int(level), last - 1);
  const float blend = level - float(fine);
  return glm::mix(bilinear(fine, point), bilinear(fine + 1, point), blend);
}

}  // namespace mapray
