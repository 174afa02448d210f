// What a render will hold, estimated from the scene description before anything is built,
// and the budget it must fit: a render that would not fit is refused with the estimate in
// the message instead of growing until the system kills it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "renderer/scene/memory_ledger.h"
#include "renderer/scene/scene_desc.h"

namespace mapray {

struct MemoryItem {
  std::string what;  // "film 1024x768 x 11 channels", "shadow map of light 'key'"
  uint64_t bytes = 0;
};

struct MemoryEstimate {
  std::vector<MemoryItem> items;  // largest first

  uint64_t total_bytes() const;
  // The total and the largest items: "12.6 GiB (film ...: 11.8 GiB, shadow map ...: 64.0 MiB)".
  std::string describe(size_t max_items = 3) const;
};

// The film (times `films`: compare and sweep hold an approximation's film, its reference's and
// their error images at once), every shadow technique that stores a map, every image texture
// the scene's objects use (sized from the file's header, with its mip pyramid), every .vdb grid
// they use (from the file's metadata) and every mesh (from its triangle count, or its file's
// size). Throws SceneError for a texture whose header cannot be read. Baked solid textures'
// bands and light maps are not counted here: they are sized once the surfaces exist, and
// charged then, before each is made, on top of this estimate (renderer/scene/memory_ledger.h).
MemoryEstimate estimate_render_memory(const SceneDesc& scene, int films = 1);

// An approximation's film, its reference's and the error images between them.
inline constexpr int kFilmsHeldByComparisons = 3;

// Refuses (SceneError at the [render] table) a scene whose estimate exceeds budget_bytes;
// a budget of 0 is no budget (and nothing is estimated). Returns the estimate.
MemoryEstimate check_memory_budget(const SceneDesc& scene, uint64_t budget_bytes, int films = 1);

// check_memory_budget, then the ledger that charges the build's bakes and light maps on top of
// the estimate (renderer/scene/memory_ledger.h).
MemoryLedger budget_ledger(const SceneDesc& scene, uint64_t budget_bytes, int films = 1);

// Half of the physical memory, or of the memory limit of the control group the process runs
// in when that is lower (a container's limit).
uint64_t default_memory_budget();

// "8G", "512M", "1.5GiB", "2048K" or a byte count ("4000000000"); K, M, G, T are powers of
// 1024. Throws UsageError for anything else or for zero (its message says what is expected).
uint64_t parse_byte_size(const std::string& text);

}  // namespace mapray
