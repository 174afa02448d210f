// A float image with named channels (RGB plus AOVs), and EXR/PNG input/output.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace mapray {

class Image {
 public:
  Image() = default;
  Image(int width, int height, std::vector<std::string> channel_names);

  int width() const { return width_; }
  int height() const { return height_; }
  int channels() const { return static_cast<int>(names_.size()); }
  const std::vector<std::string>& channel_names() const { return names_; }
  // Index of a channel by name, or -1.
  int channel_index(const std::string& name) const;

  float& at(int x, int y, int c) { return data_[(size_t(y) * width_ + x) * names_.size() + c]; }
  float at(int x, int y, int c) const {
    return data_[(size_t(y) * width_ + x) * names_.size() + c];
  }
  float* pixel(int x, int y) { return &data_[(size_t(y) * width_ + x) * names_.size()]; }
  const float* pixel(int x, int y) const {
    return &data_[(size_t(y) * width_ + x) * names_.size()];
  }
  std::vector<float>& data() { return data_; }
  const std::vector<float>& data() const { return data_; }

  // A new image holding the named channels only (each must exist).
  Image select(const std::vector<std::string>& names) const;
  // The pixels x0 <= x < x1, y0 <= y < y1 (clamped to the image), every channel.
  Image crop(int x0, int y0, int x1, int y1) const;

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::string> names_;
  std::vector<float> data_;
};

// Linear <-> sRGB transfer functions (IEC 61966-2-1).
float srgb_to_linear(float v);
float linear_to_srgb(float v);

// Writes by extension (both in-process, image.cpp): `.exr` keeps every channel as float; `.png` writes the first three
// channels sRGB-encoded and clamped. Writes to a temporary file beside `path` and renames it,
// so a failed write leaves no partial file. Throws IoError.
// Two writes of one image are byte-identical files: an EXR's date (OpenImageIO's `DateTime`,
// the EXR attribute `capDate`, which would otherwise be the time of writing) is kExrDateTime.
void write_image(const Image& image, const std::string& path);
inline constexpr char kExrDateTime[] = "1970:01:01 00:00:00";

// Writes 8-bit RGB pixels that are already display-encoded (heatmaps, charts) as PNG.
void write_png_rgb8(const std::string& path, int width, int height,
                    const std::vector<unsigned char>& rgb);

// Reads PNG (libpng) and any format OpenImageIO knows. Throws IoError naming the path.
// float_samples, when given, receives whether the file stores floating-point samples (EXR,
// HDR, float TIFF): those are linear by convention, integer samples display-encoded (sRGB).
Image read_image(const std::string& path, bool* float_samples = nullptr);

// An image file's size as its header states it, without reading the pixels. Throws IoError.
struct ImageHeader {
  int width = 0, height = 0, channels = 0;
};
ImageHeader read_image_header(const std::string& path);

// A file's colour as linear RGB radiance (an environment map's, a projector's slide): the
// channels named R, G, B when it has them, else its first channel as grey; integer files
// decoded from sRGB, float files kept. Throws IoError naming the path for a file that cannot
// be read, and naming the texel for a value that is negative or not finite.
Image read_linear_rgb(const std::string& path);

// True when the extension is one write_image understands.
bool is_supported_output(const std::string& path);
// True when write_image keeps the colour alone (a .png): a render for it needs no other channel.
bool writes_colour_only(const std::string& path);

}  // namespace mapray
