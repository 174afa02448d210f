// What a render is asked to do: the threads, the progress bar, the memory budget, a part of
// the frame; read by the frame (frame.h) and by the render of a description around it.
#pragma once

#include <cstdint>
#include <string>

#include "renderer/integrator/render_unit.h"
#include "renderer/scene/lightmap_history.h"

namespace mapray {

struct RenderOptions {
  int threads = 0;        // 0: all cores
  bool progress = false;  // progress bar on stderr
  std::string progress_label = "render";
  // Also time each light's visibility queries alone (light_queries.h) while the scene is built.
  bool light_queries = false;
  // A scene estimated to hold more (memory_budget.h) is refused before it is built, and a bake
  // or light map that would take it past this while it builds (memory_ledger.h); 0: none.
  uint64_t max_memory_bytes = 0;
  // How many films of this size the caller holds at once (memory_budget.h's `films`).
  int films_held = 1;
  // A frame sequence's light maps, carried from one render to the next (lightmap_history.h).
  LightMapHistory* lightmaps = nullptr;
  // A part of the frame (render_unit.h); the film is then its band of rows only.
  RenderUnit unit;
  // Time each stage of the integrator's waves into the frame's counts (stage_cycles.h).
  bool time_stages = false;
  // A film of R, G and B only (what a PNG holds): the other channels are not computed. Not
  // with a part of the frame, whose sums hold every channel.
  bool colour_only = false;
};

// Per built structure (BVH, textures, meshes, shadow techniques), keyed by a readable name
// such as "bvh", "texture.wood", "mesh.bunny", "shadow.key": where the memory goes.

}  // namespace mapray
