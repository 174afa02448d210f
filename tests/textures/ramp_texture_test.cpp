// The ramp: its colours spread evenly over u in [0, 1], blended linearly, clamped, repeated or
// mirrored outside, and scaled by uv_scale.
#include <gtest/gtest.h>

#include <cmath>

#include "textures/ramp_texture.h"

namespace mapray {
namespace {

const std::vector<glm::vec3> kColors = {glm::vec3(0.0f), glm::vec3(1.0f, 0.0f, 0.0f),
                                        glm::vec3(1.0f)};

TEST(RampTexture, SpreadsItsColoursOverU) {
  const RampTexture ramp(kColors, WrapMode::kClamp, glm::vec2(1.0f));
  EXPECT_EQ(ramp.at(0.0f), glm::vec3(0.0f));
  EXPECT_EQ(ramp.at(0.5f), glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_NEAR(ramp.at(0.75f).g, 0.5f, 1e-6f);
  EXPECT_EQ(ramp.at(1.0f), glm::vec3(1.0f));
  EXPECT_EQ(ramp.at(-3.0f), glm::vec3(0.0f));  // clamped
  EXPECT_EQ(ramp.at(7.0f), glm::vec3(1.0f));
  EXPECT_EQ(ramp.at(NAN), glm::vec3(0.0f));  // no position: the start, not NaN
  TextureQuery q;
  q.uv = glm::vec2(0.25f, 123.0f);  // v does not matter
  EXPECT_NEAR(ramp.eval(q).r, 0.5f, 1e-6f);
}

TEST(RampTexture, RepeatsMirrorsAndScales) {
  const RampTexture repeat(kColors, WrapMode::kRepeat, glm::vec2(2.0f, 1.0f));
  EXPECT_NEAR(repeat.at(0.25f).r, 1.0f, 1e-6f);  // s = 0.5
  EXPECT_NEAR(repeat.at(0.75f).r, 1.0f, 1e-6f);  // s = 1.5 -> 0.5
  const RampTexture mirror(kColors, WrapMode::kMirror, glm::vec2(1.0f));
  EXPECT_NEAR(mirror.at(1.25f).g, mirror.at(0.75f).g, 1e-6f);  // folded back
  EXPECT_THROW(RampTexture({}, WrapMode::kClamp, glm::vec2(1.0f)), std::invalid_argument);
}

}  // namespace
}  // namespace mapray
