// Planar shadows: the occluders' triangles projected from the light onto one receiver plane.
//
// Method (lecture: "planar shadows"; Blinn 1988, "Me and my (fake) shadow"): each occluder
// triangle is clipped to the slab between the plane and the light (for a point light, points
// at or beyond the light's height over the plane project away from it: they are cut at
// kMaxProjectionScale), then projected along the light's rays onto the plane: for a point
// light L at height h_L over the plane, a point at height h lands at L + (v - L) h_L / (h_L - h);
// for a directional light travelling along d, at v - d h / (n . d). The projected triangles
// are an Embree scene; a receiver point is in shadow when a short ray across the plane at it
// hits one of them.
//
// By design: only the receiver plane gets shadows (no self-shadowing, nothing on other
// objects); occluders below the plane or behind the light cast nothing (they are clipped
// away, never projected as anti-shadows). The receiver must be one flat object (a plane or a
// flat mesh); the shadow is as sharp as the geometry, with no resolution. Point, spot and rect
// lights project from their position (a rect light's centre: hard shadows only).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "shadows/shadow_settings.h"
#include "shadows/shadow_technique.h"

namespace mapray {

class PlanarShadow final : public ShadowTechnique {
 public:
  // Vertices that would project further than this many times their distance from the light are
  // cut off (they sit within 1/kMaxProjectionScale of the light's height over the plane).
  static constexpr float kMaxProjectionScale = 1000.0f;

  explicit PlanarShadow(const ShadowSettings& settings);
  // `receiver` is required.
  static std::string missing_keys(const ShadowSettings& settings);

  void build(const ShadowBuildContext& context) override;
  float visibility_at(const ShadingPoint& point, const LightSample& sample,
                      ShadowQueryStats& stats) const override;
  TechniqueStats stats() const override;
  bool is_reference() const override { return false; }
  bool uses_light_sample() const override { return false; }

 private:
  ShadowSettings settings_;
  std::vector<bool> receiver_;  // by geometry ID
  std::unique_ptr<EmbreeScene> projected_;
  uint64_t projected_triangles_ = 0;
};

}  // namespace mapray
