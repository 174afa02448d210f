// A bound on how deep a TOML text can nest, checked before the text is parsed.
//
// toml++ builds one level of tables per part of a dotted key or table header, and walks and
// destroys the document it builds recursively: a header [a.a.a...] of tens of thousands of
// parts overflows the stack. It bounds nested arrays and inline tables itself (256 levels) but
// not the parts of a key, nor their product (a 64-part key in each of 256 nested inline
// tables), so this scan bounds both first.
#pragma once

#include <string>
#include <string_view>

namespace mapray {

// More parts than this in one dotted key or table header is refused. Scenes use at most four
// (lights.key.shadow.method); the bound is for hostile input, not for style.
inline constexpr int kMaxKeyParts = 64;
// More [ and { open at once than this is refused; scenes use three at most.
inline constexpr int kMaxValueNesting = 64;

// Throws SceneError at `source`:line:column (of the key's first part) when a dotted key or
// table header of `text` has more than kMaxKeyParts parts, or (at the bracket) when more than
// kMaxValueNesting arrays and inline tables are open. Columns count bytes. Strings and
// comments are skipped, so "a.b.c" in a value is no key; a float such as 1.5 is at most two
// "parts".
void check_key_depth(std::string_view text, const std::string& source);

}  // namespace mapray
