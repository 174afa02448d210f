// Where a frame's cycles go, stage by stage (`mapray bench --stages`). A wave's stages run one
// after another, so one clock read at the end of each stage times it: the time since the last
// read goes to that stage. Only a render that asks for it reads the clock (a few reads per wave
// of 256 paths, well under 1% of it).
#pragma once

#include <array>
#include <chrono>
#include <cstdint>

#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#endif

namespace mapray {

enum class Stage : int {
  kGenerate,  // paths started: streams, film points, camera rays, their footprints
  kTrace,     // camera and mirror rays through Embree, and the hits copied back
  kMiss,      // paths that met nothing or a visible light: background, emission
  kFill,      // the hits' differential geometry, from their shapes
  kShade,     // texture queries and materials
  kLight,     // light samples drawn and answered, their contributions summed
  kShadow,    // the shadow techniques' visibility (exact rays traced here too)
  kBounce,    // mirrors turn their paths' rays
  kFilm,      // samples summed into their pixels, pixels finished
  kCount
};
inline constexpr int kStageCount = static_cast<int>(Stage::kCount);
inline constexpr std::array<const char*, kStageCount> kStageNames = {
    "generate", "trace", "miss", "fill", "shade", "light", "shadow", "bounce", "film"};

// The clock: the processor's time-stamp counter where there is one (constant rate, so
// "cycles" are its ticks), else nanoseconds.
inline uint64_t read_cycle_counter() {
#if defined(__x86_64__) || defined(__i386__)
  return __rdtsc();
#else
  return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::steady_clock::now().time_since_epoch())
                                   .count());
#endif
}

struct StageCycles {
  std::array<uint64_t, kStageCount> stage{};
  uint64_t total = 0;  // the tiles' whole render: the stages and what lies between them
  void add(const StageCycles& o) {
    for (int s = 0; s < kStageCount; ++s) stage[s] += o.stage[s];
    total += o.total;
  }
};

// Laps of one thread's clock into `cycles`; with none, nothing is read.
class StageLaps {
 public:
  void start(StageCycles* cycles) {
    cycles_ = cycles;
    if (cycles_) last_ = read_cycle_counter();
  }
  // The time since the last lap (or the start) belongs to `stage`.
  void end(Stage stage) {
    if (!cycles_) return;
    const uint64_t now = read_cycle_counter();
    cycles_->stage[static_cast<int>(stage)] += now - last_;
    last_ = now;
  }

 private:
  StageCycles* cycles_ = nullptr;
  uint64_t last_ = 0;
};

}  // namespace mapray
