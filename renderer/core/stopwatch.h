// Seconds elapsed on the steady clock, for the build figures.
#pragma once

#include <chrono>

namespace mapray {

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace mapray
