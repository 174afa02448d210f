#include "renderer/analysis/image_checks.h"

#include <stdexcept>

namespace mapray {

int require_channel(const Image& image, const std::string& name, const char* which) {
  int index = image.channel_index(name);
  if (index < 0) {
    throw std::invalid_argument(std::string(which) + " image has no channel \"" + name + "\"");
  }
  return index;
}

void require_same_size(const Image& approx, const Image& reference) {
  if (approx.width() != reference.width() || approx.height() != reference.height()) {
    throw std::invalid_argument("image sizes differ: approx is " + std::to_string(approx.width()) +
                                "x" + std::to_string(approx.height()) + ", reference is " +
                                std::to_string(reference.width()) + "x" +
                                std::to_string(reference.height()));
  }
  if (reference.width() <= 0 || reference.height() <= 0) {
    throw std::invalid_argument("images are empty");
  }
}

std::array<int, 3> rgb_channels(const Image& image, const char* which) {
  return {require_channel(image, "R", which), require_channel(image, "G", which),
          require_channel(image, "B", which)};
}

}  // namespace mapray
