// What the error measures require of the films they compare; each throws
// std::invalid_argument (a caller's mistake, not the user's) when it does not hold.
#pragma once

#include <array>
#include <string>

#include "renderer/core/image.h"

namespace mapray {

// The index of channel `name`; `which` names the film in the message ("approx", "reference").
int require_channel(const Image& image, const std::string& name, const char* which);

// The indices of R, G and B.
std::array<int, 3> rgb_channels(const Image& image, const char* which);

// Both films have one size, and it is not empty.
void require_same_size(const Image& approx, const Image& reference);

}  // namespace mapray
