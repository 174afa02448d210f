// Bilinear level-0 image texture; see image_texture.h for the method and its failure modes.
#include "textures/image_texture.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <OpenImageIO/imageio.h>

#include "renderer/core/errors.h"

namespace mapray {

namespace {

// Texel index `i` folded into [0, n) by the wrap mode. Wrapping indices rather than uv makes
// the clamp and mirror seams exact: the bilinear pair straddling an edge picks the right texels.
int wrap_index(int i, int n, WrapMode mode) {
  switch (mode) {
    case WrapMode::kClamp:
      return std::clamp(i, 0, n - 1);
    case WrapMode::kMirror: {
      const int period = 2 * n;
      int m = i % period;
      if (m < 0) m += period;
      return m < n ? m : period - 1 - m;
    }
    case WrapMode::kRepeat:
    default: {
      int m = i % n;
      return m < 0 ? m + n : m;
    }
  }
}

// Brings a texture coordinate into a small range with the same wrapped value, so the later
// float-to-int conversion cannot overflow and large tiling factors keep their precision.
float reduce_coordinate(float s, WrapMode mode) {
  switch (mode) {
    case WrapMode::kClamp:
      return std::clamp(s, -1.0f, 2.0f);  // beyond [0, 1] every index clamps to the edge anyway
    case WrapMode::kMirror:
      return s - 2.0f * std::floor(0.5f * s);  // the mirror period is 2
    case WrapMode::kRepeat:
    default:
      return s - std::floor(s);
  }
}

// True when the file stores floating-point samples (EXR, HDR, float TIFF): those are linear by
// convention, while integer samples are display-encoded (sRGB) by convention.
bool stores_float_samples(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    OIIO::geterror();  // clear OIIO's pending message; read_image already reported success
    return false;
  }
  return in->spec().format.is_floating_point();
}

}  // namespace

ImageTexture::ImageTexture(const Image& image, WrapMode wrap, glm::vec2 uv_scale)
    : width_(image.width()), height_(image.height()), wrap_(wrap), uv_scale_(uv_scale) {
  const int channels = image.channels();
  if (width_ <= 0 || height_ <= 0 || channels <= 0) {
    throw std::invalid_argument("ImageTexture: empty image");
  }
  const bool grey = channels < 3;  // 1: grey, 2: grey + alpha
  texels_.resize(size_t(width_) * size_t(height_));
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const float* p = image.pixel(x, y);
      texels_[size_t(y) * width_ + x] = grey ? glm::vec3(p[0]) : glm::vec3(p[0], p[1], p[2]);
    }
  }
}

glm::vec3 ImageTexture::eval(const TextureQuery& query) const {
  // The footprint (duv_dx, duv_dy) is ignored until the mip-map pyramid exists.
  return lookup(query.uv);
}

glm::vec3 ImageTexture::lookup(glm::vec2 uv) const {
  const glm::vec2 s = uv * uv_scale_;
  if (!std::isfinite(s.x) || !std::isfinite(s.y)) {
    // A broken uv upstream shows up as NaN pixels instead of a plausible colour.
    return glm::vec3(std::numeric_limits<float>::quiet_NaN());
  }
  // Texel centres sit at half-integers: texel i covers [i, i + 1) in x = s * width.
  const float x = reduce_coordinate(s.x, wrap_) * float(width_) - 0.5f;
  const float y = reduce_coordinate(s.y, wrap_) * float(height_) - 0.5f;
  const float x_floor = std::floor(x);
  const float y_floor = std::floor(y);
  const float fx = x - x_floor;
  const float fy = y - y_floor;
  const int x0 = wrap_index(int(x_floor), width_, wrap_);
  const int x1 = wrap_index(int(x_floor) + 1, width_, wrap_);
  const int y0 = wrap_index(int(y_floor), height_, wrap_);
  const int y1 = wrap_index(int(y_floor) + 1, height_, wrap_);
  const glm::vec3 top = glm::mix(texel(x0, y0), texel(x1, y0), fx);
  const glm::vec3 bottom = glm::mix(texel(x0, y1), texel(x1, y1), fx);
  return glm::mix(top, bottom, fy);
}

std::shared_ptr<ImageTexture> load_image_texture(const std::string& path, ColorSpace colorspace,
                                                 WrapMode wrap, glm::vec2 uv_scale) {
  Image image = read_image(path);
  const bool float_samples = stores_float_samples(path);
  // Files with named colour channels may carry others (alpha, AOVs) in any position.
  if (image.channel_index("R") >= 0 && image.channel_index("G") >= 0 &&
      image.channel_index("B") >= 0) {
    image = image.select({"R", "G", "B"});
  }
  bool decode_srgb = false;
  switch (colorspace) {
    case ColorSpace::kAuto:
      decode_srgb = !float_samples;
      break;
    case ColorSpace::kSrgb:
      decode_srgb = true;
      break;
    case ColorSpace::kLinear:
      decode_srgb = false;
      break;
  }
  if (decode_srgb) {
    for (float& v : image.data()) v = srgb_to_linear(v);
  }
  return std::make_shared<ImageTexture>(image, wrap, uv_scale);
}

}  // namespace mapray
