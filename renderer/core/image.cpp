// Image I/O: PNG by libpng and EXR by OpenEXR in this process (png_codec.h, exr_codec.h),
// every other format (and the EXRs exr_codec does not read) through OpenImageIO in the
// image-file module (image_file_module.h).
//
// Writes go to a temporary file beside the target ("name.PID-N.tmp.exr": OIIO picks the format
// from the last extension) which is renamed into place, so a reader never sees a half-written image
// and a failed or interrupted write leaves nothing behind (temporary_file.h). Reads return the
// stored values as floats without any colour conversion: whether 8-bit data are sRGB is the
// caller's decision (see textures/image_texture.h).
#include "renderer/core/image.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "renderer/core/errors.h"
#include "renderer/core/exr_codec.h"
#include "renderer/core/image_file_module.h"
#include "renderer/core/input_file.h"
#include "renderer/core/png_codec.h"
#include "renderer/core/stderr_capture.h"
#include "renderer/core/temporary_file.h"
#include "renderer/core/text.h"
#include "renderer/core/warnings.h"

namespace mapray {

namespace {

namespace fs = std::filesystem;

// A header claiming more than this many floats is treated as corrupt rather than allocated
// (16384 x 16384 RGBA is 4 GiB already).
constexpr uint64_t kMaxReadFloats = uint64_t(1) << 30;

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

using WriteFunction = std::string (*)(const std::string&, const image_file::WriteSpec&,
                                      const void*);

// An 8-bit grey or RGB PNG is libpng's to write, a float EXR OpenEXR's; anything else the
// module's.
WriteFunction writer_for(const std::string& path, bool uint8, int channels) {
  const std::string ext = lower_extension(path);
  const bool grey_or_rgb = channels == 1 || channels == 3;
  if (ext == ".png" && uint8 && grey_or_rgb) return image_file::png_codec().write;
  if (ext == ".exr" && !uint8) return image_file::exr_codec().write;
  return image_file::module().write;
}

// A file is read by its content, whatever its name: a PNG by libpng, a plain EXR by OpenEXR.
const image_file::Functions& reader_for(const std::string& path) {
  if (image_file::has_png_signature(path)) return image_file::png_codec();
  if (image_file::exr_codec_reads(path)) return image_file::exr_codec();
  return image_file::module();
}

// Writes `pixels` (laid out as `spec` says) to `path` through a temporary file.
void write_through_temp(const std::string& path, const image_file::WriteSpec& spec,
                        const void* pixels) {
  const WriteFunction write = writer_for(path, spec.uint8, spec.channels);
  TemporaryFile tmp(unique_temporary_name(path, "tmp"));
  const std::string failure = write(tmp.path(), spec, pixels);
  if (!failure.empty()) throw IoError(path, one_line(failure));
  tmp.commit(path);
}

uint8_t encode_srgb8(float linear) {
  // NaN and negative radiance both clamp to black; std::clamp would pass NaN through.
  if (!(linear > 0.0f)) return 0;
  if (linear >= 1.0f) return 255;
  return static_cast<uint8_t>(std::lround(linear_to_srgb(linear) * 255.0f));
}

}  // namespace

Image::Image(int width, int height, std::vector<std::string> channel_names)
    : width_(width), height_(height), names_(std::move(channel_names)) {
  if (width < 0 || height < 0) throw std::invalid_argument("Image: negative size");
  data_.assign(size_t(width) * size_t(height) * names_.size(), 0.0f);
}

int Image::channel_index(const std::string& name) const {
  for (size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

Image Image::select(const std::vector<std::string>& names) const {
  std::vector<int> source;
  source.reserve(names.size());
  for (const std::string& name : names) {
    const int index = channel_index(name);
    if (index < 0) throw std::invalid_argument("Image::select: no channel named '" + name + "'");
    source.push_back(index);
  }
  Image result(width_, height_, names);
  const size_t pixels = size_t(width_) * size_t(height_);
  const size_t in_stride = names_.size();
  const size_t out_stride = names.size();
  for (size_t p = 0; p < pixels; ++p) {
    for (size_t c = 0; c < out_stride; ++c) {
      result.data_[p * out_stride + c] = data_[p * in_stride + source[c]];
    }
  }
  return result;
}

Image Image::crop(int x0, int y0, int x1, int y1) const {
  x0 = std::clamp(x0, 0, width_), x1 = std::clamp(x1, x0, width_);
  y0 = std::clamp(y0, 0, height_), y1 = std::clamp(y1, y0, height_);
  Image result(x1 - x0, y1 - y0, names_);
  const size_t row = size_t(x1 - x0) * names_.size();
  for (int y = y0; y < y1; ++y) std::copy_n(pixel(x0, y), row, result.pixel(0, y - y0));
  return result;
}

float srgb_to_linear(float v) {
  if (v <= 0.04045f) return v / 12.92f;
  return std::pow((v + 0.055f) / 1.055f, 2.4f);
}

float linear_to_srgb(float v) {
  if (v <= 0.0031308f) return v * 12.92f;
  return 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

bool is_supported_output(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".exr" || ext == ".png";
}

bool writes_colour_only(const std::string& path) {
  return lower_extension(path) == ".png";
}

void write_image(const Image& image, const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext != ".exr" && ext != ".png") {
    throw IoError(path, "unsupported image extension '" + ext + "' (expected .exr or .png)");
  }
  if (image.width() <= 0 || image.height() <= 0 || image.channels() <= 0) {
    throw IoError(path, "cannot write an empty image");
  }
  if (ext == ".exr") {
    image_file::WriteSpec spec;
    spec.width = image.width();
    spec.height = image.height();
    spec.channels = image.channels();
    spec.channel_names = image.channel_names();
    // The default names marked channel 3 as alpha; with our names only a real "A" is alpha
    // (and "Z" depth), otherwise an AOV such as "coverage" would be treated as alpha.
    spec.alpha_channel = image.channel_index("A");
    spec.z_channel = image.channel_index("Z");
    spec.compression = "zip";
    // OpenImageIO stamps the time of writing when no date is given (it cannot be left out).
    spec.date_time = kExrDateTime;
    write_through_temp(path, spec, image.data().data());
    return;
  }
  // PNG: the first three channels; a one- or two-channel image is written as grey.
  const int w = image.width(), h = image.height();
  const int c = image.channels();
  std::vector<unsigned char> rgb(size_t(w) * size_t(h) * 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float* px = image.pixel(x, y);
      unsigned char* out = &rgb[(size_t(y) * w + x) * 3];
      for (int k = 0; k < 3; ++k) out[k] = encode_srgb8(px[c >= 3 ? k : 0]);
    }
  }
  write_png_rgb8(path, w, h, rgb);
}

void write_png_rgb8(const std::string& path, int width, int height,
                    const std::vector<unsigned char>& rgb) {
  if (lower_extension(path) != ".png") {
    throw IoError(path, "write_png_rgb8 needs a .png path");
  }
  if (width <= 0 || height <= 0) throw IoError(path, "cannot write an empty image");
  if (rgb.size() != size_t(width) * size_t(height) * 3) {
    throw IoError(path, "expected " + std::to_string(size_t(width) * size_t(height) * 3) +
                            " bytes of RGB pixels, got " + std::to_string(rgb.size()));
  }
  image_file::WriteSpec spec;
  spec.width = width;
  spec.height = height;
  spec.channels = 3;
  spec.uint8 = true;
  spec.color_space = "sRGB";
  write_through_temp(path, spec, rgb.data());
}

namespace {

void require_image_file(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw IoError(path, "file not found");
  if (const auto reason = not_a_regular_file(path)) throw IoError(path, "cannot read: " + *reason);
}

// What the image libraries printed while a file was read: a warning if the read went well (an
// error has its own message).
void report_library_output(StderrCapture& capture, const std::string& path) {
  const std::string printed = capture.finish();
  if (!printed.empty()) report_warning(path + ": " + printed);
}

// The file's spec, or IoError naming the path.
image_file::Spec read_spec(const std::string& path) {
  image_file::Spec spec;
  const std::string failure = reader_for(path).read_spec(path, spec);
  if (!failure.empty()) throw IoError(path, one_line(failure, "cannot open as an image"));
  return spec;
}

}  // namespace

ImageHeader read_image_header(const std::string& path) {
  require_image_file(path);
  StderrCapture capture;
  const image_file::Spec spec = read_spec(path);
  report_library_output(capture, path);
  return {spec.width, spec.height, spec.channels};
}

Image read_image(const std::string& path, bool* float_samples) {
  require_image_file(path);
  StderrCapture capture;
  const image_file::Spec spec = read_spec(path);
  if (spec.deep) throw IoError(path, "deep images are not supported");
  if (spec.depth > 1) throw IoError(path, "volume images are not supported");
  if (spec.width <= 0 || spec.height <= 0 || spec.channels <= 0) {
    throw IoError(path, "image has no pixels");
  }
  const uint64_t floats = uint64_t(spec.width) * uint64_t(spec.height) * uint64_t(spec.channels);
  if (floats > kMaxReadFloats) {
    throw IoError(path, "image is too large (" + std::to_string(spec.width) + "x" +
                            std::to_string(spec.height) + "x" + std::to_string(spec.channels) +
                            ")");
  }
  Image image(spec.width, spec.height, spec.channel_names);
  const std::string failure = reader_for(path).read_pixels(path, spec, image.data().data());
  if (!failure.empty()) throw IoError(path, one_line(failure, "read failed"));
  report_library_output(capture, path);
  if (float_samples) *float_samples = spec.float_samples;
  return image;
}

Image read_linear_rgb(const std::string& path) {
  bool float_samples = false;
  const Image file = read_image(path, &float_samples);
  const int named[3] = {file.channel_index("R"), file.channel_index("G"), file.channel_index("B")};
  const bool rgb = named[0] >= 0 && named[1] >= 0 && named[2] >= 0;
  Image out(file.width(), file.height(), {"R", "G", "B"});
  for (int y = 0; y < file.height(); ++y) {
    for (int x = 0; x < file.width(); ++x) {
      for (int k = 0; k < 3; ++k) {
        float v = file.at(x, y, rgb ? named[k] : 0);
        if (!float_samples) v = srgb_to_linear(v);
        if (!std::isfinite(v) || v < 0.0f) {
          throw IoError(path, "texel (" + std::to_string(x) + ", " + std::to_string(y) + ") is " +
                                  std::to_string(v) + "; radiance must be finite and not negative");
        }
        out.at(x, y, k) = v;
      }
    }
  }
  return out;
}

}  // namespace mapray
