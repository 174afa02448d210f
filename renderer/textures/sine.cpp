#include "renderer/textures/sine.h"

#include "renderer/textures/filter_approximation.h"
#include "renderer/textures/texture_keys.h"

namespace mapray {

std::shared_ptr<TextureDesc> SineTextureDesc::read(TextureReading& reading) {
  TableReader& r = reading.table;
  auto desc = std::make_shared<SineTextureDesc>();
  SineTexture::Wave& wave = desc->wave;
  desc->filter = r.choice("filter", desc->filter, SineTexture::filter_names());
  wave.amplitude =
      static_cast<float>(r.number("amplitude", wave.amplitude, Range::closed(-1e6, 1e6)));
  wave.wavenumber =
      static_cast<float>(r.number("wavenumber", wave.wavenumber, Range::closed(-1e6, 1e6)));
  wave.phase = static_cast<float>(r.number("phase", wave.phase, Range::closed(-1e6, 1e6)));
  wave.axis = r.choice("axis", wave.axis, SineTexture::axis_names());
  desc->uv_scale = read_uv_scale(r);
  return desc;
}

std::shared_ptr<Texture> SineTextureDesc::make(const TextureContext&) const {
  return std::make_shared<SineTexture>(wave, uv_scale, filter);
}

void SineTextureDesc::declare_approximation(bool in_use, std::vector<Approximation>& out) const {
  out.push_back(filter_approximation(*this, in_use, &SineTextureDesc::filter,
                                     SineTexture::filter_names(), SineTexture::kReferenceFilter));
}

}  // namespace mapray
