#include "renderer/scene/texture_factory.h"

#include "renderer/core/errors.h"
#include "textures/bump_grid_texture.h"
#include "textures/checkerboard.h"
#include "textures/constant_texture.h"
#include "textures/image_texture.h"
#include "textures/ramp_texture.h"
#include "textures/sine_texture.h"
#include "textures/solid/vdb_texture.h"

namespace mapray {

namespace {

ImageSampling image_sampling(const TextureDesc& desc) {
  ImageSampling sampling;
  sampling.filter = desc.image_filter;
  sampling.wrap = desc.wrap;
  sampling.uv_scale = desc.uv_scale;
  sampling.max_anisotropy = desc.max_anisotropy;
  sampling.lod_bias = desc.lod_bias;
  return sampling;
}

}  // namespace

std::shared_ptr<Texture> make_texture(const TextureDesc& desc, const TextureContext& context) {
  switch (desc.type) {
    case TextureType::kImage:
      try {
        return load_image_texture(desc.file, desc.colorspace, image_sampling(desc));
      } catch (const IoError& e) {
        throw SceneError(desc.file_loc, "cannot read texture '" + desc.file + "': " + e.message());
      }
    case TextureType::kCheckerboard:
      return std::make_shared<CheckerboardTexture>(desc.color_a, desc.color_b, desc.uv_scale,
                                                   desc.checker_filter);
    case TextureType::kConstant:
      return std::make_shared<ConstantTexture>(desc.value);
    case TextureType::kBumpGrid:
      return std::make_shared<BumpGridTexture>(desc.grid, desc.uv_scale, desc.grid_filter);
    case TextureType::kSine:
      return std::make_shared<SineTexture>(desc.wave, desc.uv_scale, desc.sine_filter);
    case TextureType::kSolid:
      if (desc.bake) {  // the grid is baked from the exact function once the surfaces exist
        auto exact = std::make_shared<const ProceduralSolidTexture>(
            desc.solid, ProceduralSolidTexture::kReferenceFilter);
        return std::make_shared<BakedSolidTexture>(std::move(exact), desc.bake->voxel_size,
                                                   desc.bake->sampling);
      }
      return std::make_shared<ProceduralSolidTexture>(desc.solid, desc.solid_filter);
    case TextureType::kVdb:
      try {
        return std::make_shared<VdbTexture>(VdbGrid::read(desc.file, desc.vdb_grid),
                                            desc.solid.placement, desc.vdb_sampling,
                                            desc.solid.colors);
      } catch (const VdbFileError& e) {
        throw SceneError(e.about_grid ? desc.vdb_grid_loc : desc.file_loc,
                         std::string("texture '") + desc.name + "': " + e.what());
      }
    case TextureType::kTexgen:
      if (!context.named) throw SceneError(desc.loc, "texture '" + desc.name + "': no scene");
      return std::make_shared<TexgenTexture>(context.named(desc.texgen.texture), desc.texgen.space,
                                             desc.texgen.plane_s, desc.texgen.plane_t,
                                             context.eye_from_world);
    case TextureType::kDistance:
      return std::make_shared<DistanceTexture>(desc.distance, desc.distance_filter);
    case TextureType::kRamp:
      return std::make_shared<RampTexture>(desc.ramp_colors, desc.wrap, desc.uv_scale);
  }
  throw SceneError(desc.loc, "texture '" + desc.name + "': unknown texture type");
}

}  // namespace mapray
