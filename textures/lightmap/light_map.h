// A light map: the direct irradiance over a mesh, baked into the luxels of its atlas
// (lightmap_atlas.h) in one layer per light, read back at a hit (the layers summed) instead of
// sampling the lights it covers. A light-mapped
// diffuse surface returns albedo / pi times the irradiance read (the lecture's light map, which
// "simulates the effect of a local light source; can be pre-computed and dynamically adapted").
//
// Reading: bilinear over the four luxels around the point, or bicubic (Catmull-Rom over sixteen,
// clamped at zero where it overshoots); both stay inside the chart's gutter.
// Known failure modes: light that changes faster than a luxel (a shadow's edge) is blurred over
// it; a luxel straddles whatever meets the surface along it, so a wall standing on a floor leaks
// the light of one side under it to the other; a map baked for lights that have since moved is
// stale; only the chart's front side (its normal's) is stored, and its normal is the geometric
// one (a bump or normal map's shading normal is not seen by the map).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/core/named_values.h"
#include "textures/lightmap/lightmap_atlas.h"

namespace mapray {

class LightMap {
 public:
  enum class Filter { kBilinear, kBicubic };
  static const NamedValues<Filter>& filter_names();  // the default (bilinear) first

  // One layer per light, in this order: the irradiance each gives (Quake's light styles), so
  // that one light's change re-bakes its layer alone. Zero until baked.
  LightMap(LightMapAtlas atlas, std::vector<std::string> lights);

  const LightMapAtlas& atlas() const { return atlas_; }
  const std::vector<std::string>& lights() const { return lights_; }
  static constexpr size_t kNoLayer = static_cast<size_t>(-1);
  // The layer of the light named `light`, or kNoLayer.
  size_t layer_of(const std::string& light) const;
  // Layer l's irradiance at a luxel (W/m^2; zero outside every chart). The layers of a luxel lie
  // side by side, so that a lookup sums them from one place.
  glm::vec3& at(size_t luxel, size_t l) { return values_[luxel * lights_.size() + l]; }
  const glm::vec3& at(size_t luxel, size_t l) const { return values_[luxel * lights_.size() + l]; }
  // Every layer's irradiance at a luxel, summed in layer order.
  glm::vec3 irradiance(size_t luxel) const {
    const glm::vec3* v = values_.data() + luxel * lights_.size();
    glm::vec3 sum(0.0f);
    for (size_t l = 0; l < lights_.size(); ++l) sum += v[l];
    return sum;
  }
  size_t index(const LightMapChart& chart, int x, int y) const {
    return size_t(chart.corner.y + y) * size_t(atlas_.width()) + size_t(chart.corner.x + x);
  }

  // Whether the map holds the light at a hit on `triangle` whose geometric normal (facing the
  // ray that found it) is n: the triangle has a chart and the ray met its front side.
  bool covers(uint32_t triangle, const glm::vec3& n) const {
    const uint32_t chart = atlas_.chart_of(triangle);
    return chart != LightMapAtlas::kNoChart && glm::dot(atlas_.charts()[chart].normal, n) > 0.0f;
  }
  // The irradiance at world point p of `triangle` (covers() must hold).
  glm::vec3 lookup(uint32_t triangle, const glm::vec3& p, Filter filter) const;
  size_t memory_bytes() const { return bytes_for(atlas_, lights_.size()); }
  // What a map of `lights` layers over `atlas` holds, before it is made (the memory budget).
  static size_t bytes_for(const LightMapAtlas& atlas, size_t lights) {
    return atlas.luxel_count() * lights * sizeof(glm::vec3) + atlas.memory_bytes();
  }

 private:
  LightMapAtlas atlas_;
  std::vector<std::string> lights_;
  std::vector<glm::vec3> values_;  // luxel by luxel, each its layers in order
};

}  // namespace mapray
