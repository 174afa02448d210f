// `mapray bench`: the renderer's speed against raw Embree traversal of exactly its rays.
#pragma once

#include <string>
#include <vector>

#include "renderer/pipeline/render.h"
#include "renderer/pipeline/scene_loader.h"

namespace mapray {

struct BenchOptions {
  std::string out_dir;
  RenderOptions render;
  int repeats = 5;              // median of N for each timing (these machines are noisy)
  bool thread_scaling = false;  // also render at 1, 2, ... threads up to render.threads
  bool stages = false;          // also time the integrator's stages (stage_cycles.h)
};

// Writes DIR/bench.json and returns a one-line summary.
std::string run_bench(const std::string& scene_path, const std::vector<Override>& overrides,
                      const BenchOptions& options);

}  // namespace mapray
