// Shadow maps: depth from the light, then one (or pcf_size^2) depth tests per shading point.
//
// Method (lecture slides "texture mapping with depth information"; Williams 1978, "Casting
// curved shadows on curved surfaces"): pass 1 stores, per texel, the distance from the light
// to the first surface along the ray through the texel centre (one Embree ray per texel, not a
// rasteriser, so the map is exact at its texel centres). Pass 2 transforms a shading point
// with the light's view-projection to (x', y', z') and calls it lit when
// z' - bias <= ShadowMap(x', y').
//
// Maps per light kind:
//   spot         one perspective map, glm::lookAt + glm::perspective, fov = 2 * outer angle
//                (square frustum: the cone is inscribed in it). Spots wider than
//                kMaxSpotHalfAngle use the cube map instead (a frustum that wide spends its
//                texels on the rim).
//   point        a cube map: six 90-degree perspective faces (no field-of-view hole).
//   rect         the cube map at the rectangle's centre: hard shadows for an area light
//                unless filter "pcss" widens them into penumbrae; either way, surfaces the
//                centre does not see but part of the light does stay dark.
//   directional  one orthographic map (glm::ortho) fitted to the scene bounds seen along the
//                light direction.
// Conventions: GLM's right-handed view space looking down -z, clip space with x, y in
// [-1, 1] after the divide; texel (i, j) covers ndc x in [2i/N - 1, 2(i+1)/N - 1], row j
// likewise in y (row 0 at ndc y = -1). Stored depth is the Euclidean distance from the light
// (perspective faces) or the distance along the light direction from the map's near plane
// (orthographic), +inf where the texel's ray hits nothing.
//
// Bias, with w = world size of one texel at the point's depth (perpendicular to the light),
// theta = angle between the normal turned to face the light and the direction to the light:
//   normal offset (Holbert 2011, "Saying goodbye to shadow acne"): the point moves along
//     that normal by normal_offset * w before it is projected and its depth measured;
//   depth bias = constant_bias + slope_bias * w * min(tan(theta), kMaxBiasTan).
// A point-sampled planar receiver differs from its texel's centre depth by up to
// 0.5 * w * tan(theta), so slope_bias = 1 or normal_offset = 1 removes acne from planes.
//
// Filters: "none" tests the nearest texel; "pcf" (Reeves, Salesin and Cook 1987, "Rendering
// antialiased shadows with depth maps") tests pcf_size x pcf_size texels around the projected
// point and returns the fraction lit: it filters test results, never depths. Each tap compares
// the stored depth with the depth of the receiver's tangent plane along that tap's texel-centre
// ray (receiver-plane depth, as in Isidoro 2006), minus the same bias: a tap k texels out on a
// plane tilted by theta is k * w * tan(theta) deeper, which a single bias cannot cover without
// peter-panning. "pcss" (Fernando 2005, "Percentage-closer soft shadows"; rect lights): a
// kPcssGrid^2 blocker search over the light's width seen at the receiver's depth gives the
// mean blocker depth d_b; the penumbra a light of width L (its equal-area square) casts at the
// receiver's depth d_r is L (d_r - d_b) / d_b; a kPcssGrid^2 PCF spread over it (at most
// kMaxPcssRadius texels) is the answer. Taps beyond kLinearTaps use the exact receiver-plane
// depth along their ray. Cube-map taps that fall off a face continue on the neighbouring face (the
// tap's direction is looked up in the face it points into); taps of single maps clamp to the
// edge.
//
// Out-of-map rule: a point outside a spot map's frustum or behind the spot light is lit (the
// spot cone is inside the frustum, so the light's own falloff already makes it dark); a point
// outside the directional map's rectangle or in front of its near plane (no occluder can lie
// between it and the light inside the scene bounds) is lit; a point at the light is lit.
//
// Known failure modes: shadow acne (self-shadowing stripes) with too little bias, worst at
// grazing light; peter-panning (shadows detached from their contact) with too much constant
// bias or normal offset; aliasing where one texel covers many pixels (blocky edges), worst
// when light and eye face each other (dueling frusta); PCF taps far from the centre need
// more slope bias than the single test (wide kernels bring acne back at grazing angles);
// spot field of view is limited (wide cones lose resolution or fall back to the cube map);
// occluders thinner than the bias vanish.
#pragma once

#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/core/simd_lanes.h"
#include "shadows/shadow_settings.h"
#include "shadows/shadow_technique.h"

namespace mapray {

class ShadowMap final : public ShadowTechnique {
 public:
  static constexpr float kMaxBiasTan = 10.0f;
  static constexpr float kMaxSpotHalfAngle = 1.0472f;  // 60 degrees
  static constexpr int kPcssGrid = 9;  // blocker-search and filter taps per side (odd)
  static_assert(kPcssGrid % 2 == 1, "a PCSS grid is centred on the point's texel");
  static constexpr uint64_t kMaxMapBytes = 4ull << 30;  // depth of all faces (a 16384² spot
                                                        // map fits; a 16384² cube does not)
  static constexpr int kLinearTaps = 4;  // texels over which the receiver plane counts as linear
  static constexpr int kMaxPcssRadius = 128;  // texels: the widest penumbra PCSS filters

  explicit ShadowMap(const ShadowSettings& settings);
  // One float a texel, six faces around a point light (`omnidirectional`).
  static uint64_t estimated_bytes(const ShadowSettings& settings, bool omnidirectional);

  void build(const ShadowBuildContext& context) override;
  float visibility_at(const ShadingPoint& point, const LightSample& sample,
                      ShadowQueryStats& stats) const override;
  // A span: one perspective map with filter "none" or "pcf" is looked up 16 or 8 points wide
  // (process_simd_lanes()), with answers identical to the point-by-point lookup's.
  void visibility(std::span<const ShadingPoint> points, std::span<const LightSample> samples,
                  std::span<float> visible, ShadowQueryStats& stats) const override;
  using ShadowTechnique::visibility;
  // Fewer lanes than the processor allows (tests compare every path).
  void set_simd_lanes(SimdLanes lanes) { simd_lanes_ = lanes; }
  TechniqueStats stats() const override;
  bool is_reference() const override { return false; }
  bool uses_light_sample() const override { return false; }

  // A lookup and whether the map is sure of it: with unsure_band >= 0, a fractional result
  // or any tap whose stored depth lies within unsure_band * max(total bias, texel size) of its
  // threshold is unsure (the hybrid technique traces a ray for those).
  struct Lookup {
    float visibility = 1.0f;
    bool unsure = false;
  };
  Lookup lookup(const ShadingPoint& point, float unsure_band) const;
  // lookup() of every point: visible[i], and unsure[i] when unsure is not empty (then with
  // unsure_band >= 0), 8 or 16 points at a time where the map allows (shadow_map_wide.cpp).
  void lookups(std::span<const ShadingPoint> points, float unsure_band, std::span<float> visible,
               std::span<uint8_t> unsure) const;

  int face_count() const { return face_count_; }
  int resolution() const { return resolution_; }

 private:
  struct Face {
    glm::mat4 light_from_world{1.0f};  // glm::lookAt
    glm::mat4 clip_from_light{1.0f};   // glm::perspective or glm::ortho
    glm::mat4 light_from_clip{1.0f};   // orthographic faces: texel centres back to view space
    glm::mat4 clip_from_world{1.0f};  // the product, once, for lookups
    glm::mat3 light_rotation{1.0f};   // of light_from_world, for directions
    glm::mat3 world_from_light_rotation{1.0f};
    bool orthographic = false;
    float tan_half_fov = 1.0f;      // perspective
    float texel_per_depth = 0.0f;   // perspective: world size of one texel per unit view depth
    glm::vec2 half_extent{0.0f};    // orthographic: half the map's width and height
    float ortho_texel_size = 0.0f;  // orthographic: world size of one texel
    float near_z = 0.0f;            // orthographic: view z of the near plane
    std::vector<float> depth;       // resolution^2, row-major, row 0 at ndc y = -1
  };

  void add_perspective_face(const glm::vec3& eye, const glm::vec3& forward, const glm::vec3& up,
                            float half_angle);
  void build_cube(const glm::vec3& eye);
  void build_orthographic(const ShadowBuildContext& context);
  void render_face(Face& face, const EmbreeScene& scene) const;
  // Stored depth and receiver-plane depth (view-space plane through the origin-relative
  // offset `plane_offset`, normal `view_normal`) of a cube-map tap off the edge of `face`.
  struct SeamTap {
    float stored = kInfinity;
    float plane_depth = 0.0f;
  };
  // What a kernel's taps need to know of the receiver (the lookup's slow paths).
  struct Receiver {
    const Face* face;
    int ci, cj;  // the centre texel
    float depth, texel, total_bias, band;
    bool want_unsure;
    float centre_depth, step_i, step_j;  // receiver-plane depth at the centre, per texel
    float max_change;                    // bound on a tap's depth change
    float plane_offset;
    glm::vec3 view_normal;
  };
  // lookup() in steps. project: the point as the map sees it, moved by the normal offset along
  // its normal turned to the light, with its depth and bias; false where the out-of-map rule
  // makes it lit. kernel_lookup: PCF or PCSS around the centre texel (ci, cj), on the
  // receiver plane. Both always inline into lookup(), their one caller: the hot path of every
  // shadow-map query pays no call and keeps its values in registers.
  struct Projected {
    const Face* face;
    glm::vec3 view_q;       // the offset point, in the face's view space
    glm::vec3 view_normal;  // turned to the light, in the same space
    glm::vec2 ndc;
    float depth, texel, total_bias;
  };
  [[gnu::always_inline]] bool project(const ShadingPoint& point, Projected& projected) const;
  [[gnu::always_inline]] Lookup kernel_lookup(const Projected& projected, int ci, int cj,
                                              float band, bool want_unsure) const;
  // d(receiver-plane depth) / d(ndc) at the projected point, for the plane through it
  // (plane_offset = view_q . view_normal); zero where the plane is edge-on or turned away.
  static glm::vec2 plane_depth_gradient(const Projected& projected, float plane_offset);
  // The stored depth and receiver-plane depth of the tap (di, dj) texels from the centre. Off
  // the face, cube-map taps continue on the face their direction points into; a single map's
  // taps clamp to its edge. Taps beyond kLinearTaps take the exact plane depth along their ray.
  void tap(const Receiver& receiver, int di, int dj, float& stored, float& tap_depth) const;
  // PCF whose kernel leaves the face or needs clamped depths; PCSS. Kept out of line so that
  // the common lookup stays small.
  [[gnu::noinline]] Lookup edge_pcf(const Receiver& receiver) const;
  [[gnu::noinline]] Lookup pcss(const Receiver& receiver) const;
  // Depth of the view-space plane (normal, offset) along the ray through (ndc_x, ndc_y) of
  // `face`; `fallback` where the ray never meets it.
  static float plane_depth_along(const Face& face, float ndc_x, float ndc_y,
                                 const glm::vec3& view_normal, float plane_offset, float fallback);
  SeamTap seam_tap(const Face& face, float ndc_x, float ndc_y, const glm::vec3& view_normal,
                   float plane_offset, float fallback) const;
  // The face a world point falls in (cube maps: the major axis of the direction from the light).
  int face_of(const glm::vec3& p) const;
  int face_of_direction(const glm::vec3& direction_from_light) const;
  // lookups() on up to W points (W lanes; shadow_map_wide.cpp); unsure null when not asked.
  template <int W>
  void wide_lookups(const ShadingPoint* points, int count, float unsure_band, float* visible,
                    uint8_t* unsure) const;
  void wide_lookups_16(const ShadingPoint* points, int count, float unsure_band, float* visible,
                       uint8_t* unsure) const;
  void wide_lookups_8(const ShadingPoint* points, int count, float unsure_band, float* visible,
                      uint8_t* unsure) const;

  SimdLanes simd_lanes_ = process_simd_lanes();
  int resolution_;
  float constant_bias_, slope_bias_, normal_offset_;
  int pcf_radius_;  // 0 for filter "none"
  bool pcss_;       // filter "pcss" (area lights)
  float light_size_ = 0.0f;
  glm::vec3 light_position_{0.0f};
  glm::vec3 light_direction_{0.0f, -1.0f, 0.0f};  // directional travel
  bool cube_ = false;
  int face_count_ = 0;
  std::array<Face, 6> faces_;
};

}  // namespace mapray
