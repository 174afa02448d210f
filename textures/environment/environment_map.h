// An environment map: what a mirror would reflect, looked up along the reflected direction
// instead of traced (the lecture: "compute the intersection of the reflected ray with a
// surrounding sphere and take its parameters as texture coordinates"; Blinn and Newell 1976).
//
// Method: the faces of one of three layouts (environment_layout.h), each a mip pyramid
// (mip_pyramid.h). A lookup takes the footprint of the reflected ray as an angle (its cone's
// spread, or its differential's largest change of direction per pixel) and reads the level
// whose texels stand for that angle: log2(angle / sqrt(texel solid angle)) at the point, with
// bilinear taps in the two levels around it (`trilinear`), or level 0 alone (`bilinear`).
// Taps that fall off a cube face are read from the neighbouring face, where the same
// direction lies, so filtering crosses seams; lat-long taps wrap around in u and clamp at the
// poles; sphere taps clamp to the image.
// Known failure modes: a map is right only at the point it was captured from (parallax: a
// mirror away from it reflects the room as seen from elsewhere), it cannot show the object
// that reflects it, the sphere map smears the directions behind the ball over its rim, the
// lat-long map's texels squeeze at the poles (isotropic filtering blurs or aliases there), and
// a level's box filter is coarse for a footprint between levels.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/core/named_values.h"
#include "textures/environment/environment_layout.h"
#include "textures/mip_pyramid.h"

namespace mapray {

class EnvironmentMap {
 public:
  enum class Filter { kTrilinear, kBilinear };
  static const NamedValues<Filter>& filter_names();

  // faces: face_count(layout) images of face_size(layout, resolution) texels each, linear RGB.
  // Throws std::invalid_argument when the count or a size is wrong.
  EnvironmentMap(EnvironmentLayout layout, int resolution, const std::vector<Image>& faces,
                 Filter filter);

  // The radiance arriving from unit direction d, filtered over `angle` radians (0: level 0);
  // black for a direction that is not finite.
  glm::vec3 lookup(const glm::vec3& d, float angle) const;
  // The texel value at a level, face and integer position, with positions off the face read
  // where their direction lies (what lookups tap).
  glm::vec3 tap(int level, int face, int x, int y) const;

  EnvironmentLayout layout() const { return layout_; }
  int resolution() const { return resolution_; }
  Filter filter() const { return filter_; }
  size_t memory_bytes() const;

 private:
  glm::vec3 bilinear(int level, const MapPoint& point) const;

  EnvironmentLayout layout_;
  int resolution_;
  Filter filter_;
  std::vector<MipPyramid> faces_;
};

}  // namespace mapray
