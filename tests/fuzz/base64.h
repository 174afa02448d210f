// Base64 for the glTF buffers the fuzzers edit (data: URIs).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

namespace mapray::fuzz {

inline constexpr char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

inline std::string base64_decode(const std::string& text) {
  std::string out;
  uint32_t bits = 0;
  int count = 0;
  for (char c : text) {
    const char* at = std::strchr(kBase64, c);
    if (c == '\0' || !at) continue;  // '=' padding
    bits = (bits << 6) | uint32_t(at - kBase64);
    if ((count += 6) >= 8) out.push_back(char((bits >> (count -= 8)) & 0xff));
  }
  return out;
}

inline std::string base64_encode(const std::string& bytes) {
  std::string out;
  uint32_t bits = 0;
  int count = 0;
  for (unsigned char c : bytes) {
    bits = (bits << 8) | c;
    for (count += 8; count >= 6; count -= 6) out.push_back(kBase64[(bits >> (count - 6)) & 63]);
  }
  if (count > 0) out.push_back(kBase64[(bits << (6 - count)) & 63]);
  while (out.size() % 4) out.push_back('=');
  return out;
}

}  // namespace mapray::fuzz
