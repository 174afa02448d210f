#include "renderer/scene/memory_ledger.h"

#include <algorithm>
#include <utility>

#include "renderer/core/text.h"

namespace mapray {

MemoryLedger::MemoryLedger(uint64_t budget_bytes, uint64_t estimated_bytes,
                           std::string estimate_text)
    : budget_(budget_bytes),
      total_(std::min(estimated_bytes, kSaturatedBytes)),
      estimate_text_(std::move(estimate_text)) {}

void MemoryLedger::charge(const FileLoc& loc, const std::string& what, uint64_t bytes,
                          const std::string& remedy) {
  bytes = std::min(bytes, kSaturatedBytes);
  const uint64_t total = std::min(total_ + bytes, kSaturatedBytes);
  if (budget_ > 0 && total > budget_) {
    std::string held = estimate_text_.empty() ? "" : "the estimate of " + estimate_text_;
    for (const Charge& c : charges_)
      held += (held.empty() ? "" : "; ") + c.what + ": " + format_bytes(c.bytes);
    throw SceneError(loc, what + " would hold about " + format_bytes(bytes) + ", and with the " +
                              format_bytes(total_) + " held before it (" + held +
                              ") that is more than the memory budget of " +
                              format_bytes(budget_) + "; " + remedy + " or raise --max-memory");
  }
  total_ = total;
  charges_.push_back({what, bytes});
}

}  // namespace mapray
