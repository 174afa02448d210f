// What a build holds, charged as it goes. The memory budget (renderer/pipeline/memory_budget.h) is
// checked against an estimate made from the scene description before anything is built; a
// baked solid texture's band and a light map are sized only once the surfaces they cover
// exist. Each of those is charged here before it is allocated, on top of that estimate and of
// every bake and map charged before it, and the first that would pass the budget is refused:
// several bakes that each fit cannot together pass it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "renderer/core/errors.h"

namespace mapray {

// Byte estimates and charges stop here (2^62), so that sums of them cannot wrap around.
inline constexpr uint64_t kSaturatedBytes = uint64_t(1) << 62;

// An estimate computed in doubles (a hostile header may claim more than 64 bits count), capped.
inline uint64_t saturated_bytes(double bytes) {
  return bytes < double(kSaturatedBytes) ? uint64_t(bytes) : kSaturatedBytes;
}

class MemoryLedger {
 public:
  struct Charge {
    std::string what;  // "the bake of texture 'wood'", "the light map of object 'room'"
    uint64_t bytes = 0;
  };

  // No budget: every charge is recorded and none refused.
  MemoryLedger() = default;
  // `estimated_bytes` is what the pre-build estimate `estimate_text` (its description) holds.
  MemoryLedger(uint64_t budget_bytes, uint64_t estimated_bytes, std::string estimate_text);

  // Adds `bytes` for `what`, or throws SceneError at `loc` (naming what is held already and
  // telling `remedy`) when the total would pass the budget.
  void charge(const FileLoc& loc, const std::string& what, uint64_t bytes,
              const std::string& remedy);

  uint64_t total_bytes() const { return total_; }
  const std::vector<Charge>& charges() const { return charges_; }

 private:
  uint64_t budget_ = 0;  // 0: none
  uint64_t total_ = 0;
  std::string estimate_text_;
  std::vector<Charge> charges_;
};

}  // namespace mapray
