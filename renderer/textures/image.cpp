#include "renderer/textures/image.h"

#include "renderer/core/image.h"
#include "renderer/scene/memory_ledger.h"
#include "renderer/scene/value_checks.h"
#include "renderer/textures/filter_approximation.h"
#include "renderer/textures/texture_keys.h"
#include "textures/image_texture.h"

namespace mapray {

std::shared_ptr<TextureDesc> ImageTextureDesc::read(TextureReading& reading) {
  TableReader& r = reading.table;
  auto desc = std::make_shared<ImageTextureDesc>();
  desc->file = read_asset_file(r, "file", "texture", reading.scene_dir, desc->file_loc);
  desc->colorspace = r.choice("colorspace", desc->colorspace,
                              {{"auto", ColorSpace::kAuto},
                               {"srgb", ColorSpace::kSrgb},
                               {"linear", ColorSpace::kLinear}});
  desc->wrap = r.choice("wrap", desc->wrap,
                        {{"repeat", WrapMode::kRepeat},
                         {"clamp", WrapMode::kClamp},
                         {"mirror", WrapMode::kMirror}});
  desc->filter = r.choice("filter", desc->filter, image_filter_names());
  desc->max_anisotropy = static_cast<float>(
      r.number("max_anisotropy", desc->max_anisotropy, Range::closed(1, 64)));
  desc->lod_bias = static_cast<float>(r.number("lod_bias", desc->lod_bias, Range::closed(-16, 16)));
  desc->uv_scale = read_uv_scale(r);
  return desc;
}

std::shared_ptr<Texture> ImageTextureDesc::make(const TextureContext&) const {
  ImageSampling sampling;
  sampling.filter = filter;
  sampling.wrap = wrap;
  sampling.uv_scale = uv_scale;
  sampling.max_anisotropy = max_anisotropy;
  sampling.lod_bias = lod_bias;
  try {
    return load_image_texture(file, colorspace, sampling);
  } catch (const IoError& e) {
    throw SceneError(file_loc, "cannot read texture '" + file + "': " + e.message());
  }
}

// Level 0, bilinear, supersampled by the reference's pixel samples.
void ImageTextureDesc::declare_approximation(bool in_use, std::vector<Approximation>& out) const {
  out.push_back(filter_approximation(*this, in_use, &ImageTextureDesc::filter,
                                     image_filter_names(), kReferenceImageFilter));
}

std::optional<uint64_t> ImageTextureDesc::file_bytes() const {
  try {
    const ImageHeader header = read_image_header(file);
    const double bytes = double(header.width) * double(header.height) * double(header.channels) *
                         sizeof(float) * kPyramidFactor;
    return saturated_bytes(bytes);
  } catch (const IoError& e) {
    throw SceneError(file_loc, "cannot read texture '" + file + "': " + e.message());
  }
}

}  // namespace mapray
