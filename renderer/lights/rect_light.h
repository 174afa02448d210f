// `type = "rect"`, keys `position` (its centre), `look_at`, `size`, `radiance`, `samples`.
// A one-sided rectangular area light of radiance L (W/(m^2 sr)), emitting from the side that
// faces `look_at`. Shading points sample it with `samples` stratified points (area sampling,
// pdf 1/A, converted to solid angle by cos / r^2). Camera and mirror rays see its front face
// (emission()); from behind it is invisible, and it never blocks a shadow ray.
#pragma once

#include "renderer/core/simd_lanes.h"
#include "renderer/lights/light.h"
#include "renderer/lights/light_desc.h"

namespace mapray {

struct RectLightDesc final : LightDesc {
  glm::vec3 position{0.0f, 5.0f, 0.0f};  // the centre
  glm::vec3 look_at{0.0f};               // the side it faces
  glm::vec2 size{1.0f};                  // width, height
  glm::vec3 radiance{1.0f};              // W/(m^2 sr), emitted from one side
  int samples = 16;                      // stratified shadow rays per shading point

  std::unique_ptr<Light> make() const override;
  std::shared_ptr<LightDesc> clone() const override;
  bool has_area() const override { return true; }
  std::unique_ptr<Light> make_with_samples(int strata) const override;
  static std::shared_ptr<LightDesc> read(LightReading& reading);
};

class RectLight final : public Light {
 public:
  RectLight(std::string name, const glm::vec3& position, const glm::vec3& look_at, glm::vec2 size,
            const glm::vec3& radiance, int samples);

  void sample(std::span<const LightQuery> queries, std::span<LightAnswer> answers) const override;
  ShadowLight shadow_light() const override;
  bool emission(const Ray& ray, float tmax, float& t, glm::vec3& radiance) const override;
  bool visible() const override { return true; }
  // How many queries sample() answers at once (rect_light_wide.cpp); for tests and timings.
  void set_simd_lanes(SimdLanes lanes) { simd_lanes_ = lanes; }

 private:
  LightAnswer sample_one_point(const LightQuery& query) const;
  // W queries, W answers: sample_one_point's, bit for bit.
  template <int W>
  void wide_samples(const LightQuery* queries, LightAnswer* answers) const;
  void wide_samples_8(const LightQuery* queries, LightAnswer* answers) const;
  void wide_samples_16(const LightQuery* queries, LightAnswer* answers) const;

  glm::vec3 position_, axis_, radiance_;
  glm::vec3 edge_u_, edge_v_;  // full edge vectors
  float area_;
  glm::ivec2 strata_;
  SimdLanes simd_lanes_ = process_simd_lanes();
};

}  // namespace mapray
