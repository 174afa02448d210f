// 1/π and 1/2π as floats, written once so that every file rounds them alike.
#pragma once

#include <glm/gtc/constants.hpp>

namespace mapray {

inline constexpr float kInvPi = glm::one_over_pi<float>();
inline constexpr float kInvTwoPi = 0.5f * glm::one_over_pi<float>();

}  // namespace mapray
