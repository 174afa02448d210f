#include "renderer/scene/texture_reader.h"

#include "renderer/scene/value_checks.h"

namespace mapray {

TextureDesc read_texture(TableReader& r, const std::string& scene_dir) {
  TextureDesc texture;
  texture.loc = r.loc();
  texture.type =
      r.required_choice<TextureType>("type", {{"image", TextureType::kImage},
                                              {"checkerboard", TextureType::kCheckerboard},
                                              {"constant", TextureType::kConstant},
                                              {"sine", TextureType::kSine},
                                              {"bump_grid", TextureType::kBumpGrid}});
  switch (texture.type) {
    case TextureType::kImage:
      texture.file = read_asset_file(r, "file", "texture", scene_dir, texture.file_loc);
      texture.colorspace = r.choice("colorspace", texture.colorspace,
                                    {{"auto", ColorSpace::kAuto},
                                     {"srgb", ColorSpace::kSrgb},
                                     {"linear", ColorSpace::kLinear}});
      texture.wrap = r.choice("wrap", texture.wrap,
                              {{"repeat", WrapMode::kRepeat},
                               {"clamp", WrapMode::kClamp},
                               {"mirror", WrapMode::kMirror}});
      texture.image_filter = r.choice("filter", texture.image_filter, image_filter_names());
      texture.max_anisotropy = static_cast<float>(
          r.number("max_anisotropy", texture.max_anisotropy, Range::closed(1, 64)));
      texture.lod_bias =
          static_cast<float>(r.number("lod_bias", texture.lod_bias, Range::closed(-16, 16)));
      break;
    case TextureType::kCheckerboard:
      texture.checker_filter =
          r.choice("filter", texture.checker_filter, CheckerboardTexture::filter_names());
      // Textures supply albedo, so they obey albedo's range.
      texture.color_a = r.vec3("color_a", texture.color_a, Range::closed(0, 1));
      texture.color_b = r.vec3("color_b", texture.color_b, Range::closed(0, 1));
      break;
    case TextureType::kConstant:
      texture.value = r.vec3("value", texture.value, Range::closed(0, 1));
      break;
    case TextureType::kSine:
      texture.sine_filter = r.choice("filter", texture.sine_filter, SineTexture::filter_names());
      texture.wave.amplitude = static_cast<float>(
          r.number("amplitude", texture.wave.amplitude, Range::closed(-1e6, 1e6)));
      texture.wave.wavenumber = static_cast<float>(
          r.number("wavenumber", texture.wave.wavenumber, Range::closed(-1e6, 1e6)));
      texture.wave.phase =
          static_cast<float>(r.number("phase", texture.wave.phase, Range::closed(-1e6, 1e6)));
      texture.wave.axis = r.choice("axis", texture.wave.axis, SineTexture::axis_names());
      break;
    case TextureType::kBumpGrid:
      texture.grid_filter =
          r.choice("filter", texture.grid_filter, BumpGridTexture::filter_names());
      texture.grid.amplitude = static_cast<float>(
          r.number("amplitude", texture.grid.amplitude, Range::closed(-1e6, 1e6)));
      texture.grid.cells = r.vec2("cells", texture.grid.cells, Range::above_up_to(0, 1e6));
      texture.grid.radius =
          static_cast<float>(r.number("radius", texture.grid.radius, Range::above_up_to(0, 0.5)));
      break;
  }
  texture.uv_scale = r.vec2("uv_scale", texture.uv_scale, Range::non_zero());
  r.finish();
  return texture;
}

}  // namespace mapray
