// How texel indices outside the image fold back into it.
#pragma once

namespace mapray {

enum class WrapMode { kRepeat, kClamp, kMirror };

}  // namespace mapray
