// `type = "point"`, keys `position` and `intensity`.
// A point light of intensity I (W/sr), the same in every direction.
#pragma once

#include "renderer/core/simd_lanes.h"
#include "renderer/lights/light.h"
#include "renderer/lights/light_desc.h"

namespace mapray {

struct PointLightDesc final : LightDesc {
  glm::vec3 position{0.0f, 5.0f, 0.0f};
  glm::vec3 intensity{10.0f};  // W/sr

  std::unique_ptr<Light> make() const override;
  std::shared_ptr<LightDesc> clone() const override;
  bool omnidirectional() const override { return true; }
  static std::shared_ptr<LightDesc> read(LightReading& reading);
};

class PointLight final : public Light {
 public:
  PointLight(std::string name, const glm::vec3& position, const glm::vec3& intensity);

  void sample(std::span<const LightQuery> queries, std::span<LightAnswer> answers) const override;
  ShadowLight shadow_light() const override;
  // How many queries sample() answers at once (point_light_wide.cpp); for tests and timings.
  void set_simd_lanes(SimdLanes lanes) { simd_lanes_ = lanes; }

 private:
  // W queries, W answers: the scalar loop's answers, bit for bit.
  template <int W>
  void wide_samples(const LightQuery* queries, LightAnswer* answers) const;
  void wide_samples_8(const LightQuery* queries, LightAnswer* answers) const;
  void wide_samples_16(const LightQuery* queries, LightAnswer* answers) const;

  glm::vec3 position_, intensity_;
  SimdLanes simd_lanes_ = process_simd_lanes();
};

// The direction and distance from p to a light at `position`, and their squared distance for
// the inverse-square law; false when p is at the light.
bool sample_towards(const glm::vec3& position, const glm::vec3& p, LightSample& sample,
                    float& dist2);

}  // namespace mapray
