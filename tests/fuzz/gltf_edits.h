// Structured edits of a glTF mesh for the fuzz driver, where byte and number mutations seldom
// reach: attributes a mesh may add (a second uv set, tangents, a normal texture) added with
// hostile contents, and the accessors it has given counts, strides and values that lie.
#pragma once

#include <string>

#include "tests/fuzz/fuzz_random.h"

namespace mapray::fuzz {

// `text` (a glTF whose buffers are data: URIs) with one such edit of its first mesh's
// primitive, described at the end of `label`:
// - TEXCOORD_1 added or replaced: uv sets that overlap (every triangle on the same texels),
//   collapse to a point, leave [0, 1], or count other than the positions;
// - TANGENT added: zero, w = 0, along the normal, NaN, or a VEC3 where a VEC4 belongs;
// - a normalTexture added or changed: a texture that is not there, texCoord 1, a huge scale;
// - an attribute's values made NaN or infinite, its accessor's count doubled, zero or huge,
//   its buffer view given a stride too small, misaligned or past the buffer.
// Text that is not such a glTF comes back as it is.
std::string edit_gltf(const std::string& text, Random& random, std::string& label);

}  // namespace mapray::fuzz
