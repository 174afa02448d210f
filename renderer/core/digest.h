// Digests that tell parts of one job from parts of another (part.h): 64-bit FNV-1a, shown as
// 16 hex digits. They detect mix-ups, not tampering.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace mapray {

inline constexpr char kMaprayVersion[] = "mapray 0.1";

class Digest {
 public:
  // Each piece is followed by a separator, so ("ab", "c") and ("a", "bc") differ.
  Digest& add(std::string_view text);
  std::string hex() const;

 private:
  uint64_t state_ = 14695981039346656037ull;
};

// The running executable's identity, digested once: its linker build ID (a hash of the linked
// output), else its bytes. Parts from different builds never merge.
const std::string& build_digest();

}  // namespace mapray
