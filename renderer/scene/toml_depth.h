// A bound on how deep a TOML text can nest its keys, checked before the text is parsed.
//
// toml++ parses dotted keys and table headers recursively, one stack frame per part (a header
// [a.a.a...] with tens of thousands of parts overflows the stack), and the document it builds
// is destroyed recursively too. It bounds nested arrays and inline tables itself (256 levels),
// but not the parts of one key, so this scan does that first.
#pragma once

#include <string>
#include <string_view>

namespace mapray {

// More parts than this in one dotted key or table header is refused. Scenes use at most four
// (lights.key.shadow.method); the bound is for hostile input, not for style.
inline constexpr int kMaxKeyParts = 64;

// Throws SceneError at `source`:line:column (of the key's first part) when a dotted key or
// table header of `text` has more than kMaxKeyParts parts. Strings and comments are skipped,
// so "a.b.c" in a value is no key; a float such as 1.5 is at most two "parts".
void check_key_depth(std::string_view text, const std::string& source);

}  // namespace mapray
