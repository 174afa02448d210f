#include "renderer/parts/digest.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <vector>

namespace mapray {

Digest& Digest::add(std::string_view text) {
  for (const char c : text) {
    state_ ^= static_cast<unsigned char>(c);
    state_ *= 1099511628211ull;
  }
  state_ ^= 0xffu;
  state_ *= 1099511628211ull;
  return *this;
}

std::string Digest::hex() const {
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(state_));
  return text;
}

const std::string& build_digest() {
  static const std::string digest = [] {
    std::ifstream exe("/proc/self/exe", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(exe)),
                            std::istreambuf_iterator<char>());
    // Without /proc the version alone tells builds apart.
    return Digest().add(kMaprayVersion).add(bytes).hex();
  }();
  return digest;
}

}  // namespace mapray
