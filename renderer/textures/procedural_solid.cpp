#include "renderer/textures/procedural_solid.h"

#include "renderer/core/text.h"
#include "renderer/scene/toml_reader.h"
#include "renderer/textures/filter_approximation.h"
#include "renderer/textures/texture_keys.h"
#include "textures/solid/grid_texture.h"

namespace mapray {

namespace {

using Solid = ProceduralSolidTexture;

// `bake = { voxel_size, sampling }`: a number or "auto", and the grid's sampling.
SolidBakeDesc read_bake(TableReader& bake) {
  SolidBakeDesc b;
  b.loc = bake.loc();
  const toml::node& size =
      bake.require("voxel_size", "a number > 0 in the texture's units, or \"auto\"");
  if (!size.is_string() || *size.value<std::string>() != "auto") {
    b.voxel_size =
        static_cast<float>(bake.as_number(size, "'voxel_size'", Range::above_up_to(0, 1e6)));
  }
  b.sampling = bake.choice("sampling", b.sampling, grid_sampling_names());
  bake.finish();
  return b;
}

}  // namespace

// `type` names the pattern.
std::shared_ptr<TextureDesc> ProceduralSolidTextureDesc::read(TextureReading& reading) {
  TableReader& r = reading.table;
  auto desc = std::make_shared<ProceduralSolidTextureDesc>();
  Solid::Params& s = desc->solid;
  s.pattern = r.required_choice("type", Solid::pattern_names());
  s.placement = read_placement(r);
  s.seed = static_cast<uint32_t>(r.integer("seed", s.seed, 0, 0xFFFFFFFFll));
  s.octaves.count = static_cast<int>(r.integer("octaves", s.octaves.count, 1, 16));
  s.octaves.lacunarity =
      static_cast<float>(r.number("lacunarity", s.octaves.lacunarity, Range::closed(1.1, 8)));
  s.octaves.gain = static_cast<float>(r.number("gain", s.octaves.gain, Range::closed(0, 1)));
  const bool marble = s.pattern == Solid::Pattern::kMarble;
  const bool wood = s.pattern == Solid::Pattern::kWood;
  auto only_for = [&](const char* key, bool applies) {
    if (applies || !r.get(key)) return;
    r.fail(r.loc_of(key), "'" + std::string(key) + "' does not apply to a " +
                              std::string(name_of(Solid::pattern_names(), s.pattern)) + " texture");
  };
  only_for("bands", marble);
  only_for("rings", wood);
  only_for("distortion", marble || wood);
  s.bands = static_cast<float>(r.number("bands", s.bands, Range::above_up_to(0, 1e6)));
  s.rings = static_cast<float>(r.number("rings", s.rings, Range::above_up_to(0, 1e6)));
  s.distortion = static_cast<float>(r.number("distortion", s.distortion, Range::closed(0, 1e3)));
  // Textures supply albedo, so the ramp obeys albedo's range.
  s.colors = r.vec3_list("colors", 1, 64, Range::closed(0, 1));
  desc->filter = r.choice("filter", desc->filter, Solid::filter_names());
  if (std::optional<TableReader> bake = r.table("bake")) {
    desc->grid_bake = read_bake(*bake);
    if (r.get("filter")) {
      r.fail(r.loc_of("filter"),
             "a baked texture has no 'filter': its grid is the filter "
             "(drop 'filter', or 'bake' to filter each lookup)");
    }
  }
  return desc;
}

std::shared_ptr<Texture> ProceduralSolidTextureDesc::make(const TextureContext&) const {
  if (grid_bake) {  // the grid is baked from the exact function once the surfaces exist
    auto exact = std::make_shared<const Solid>(solid, Solid::kReferenceFilter);
    return std::make_shared<BakedSolidTexture>(std::move(exact), grid_bake->voxel_size,
                                               grid_bake->sampling);
  }
  return std::make_shared<Solid>(solid, filter);
}

// Its filter, or its bake.
void ProceduralSolidTextureDesc::declare_approximation(bool in_use,
                                                       std::vector<Approximation>& out) const {
  Approximation a = filter_approximation(*this, in_use, &ProceduralSolidTextureDesc::filter,
                                         Solid::filter_names(), Solid::kReferenceFilter);
  a.has_grid = true;
  if (grid_bake) {
    const float voxel = grid_bake->voxel_size;
    a.setting = "bake = { voxel_size = " + (voxel > 0.0f ? exact_decimal(voxel) : "\"auto\"") +
                ", sampling = \"" +
                std::string(name_of(grid_sampling_names(), grid_bake->sampling)) + "\" }";
    a.is_reference = false;
    a.swap_for_reference = [name = name](SceneDesc& s) {
      auto exact = std::make_shared<ProceduralSolidTextureDesc>(
          dynamic_cast<const ProceduralSolidTextureDesc&>(*s.textures.at(name)));
      exact->grid_bake.reset();
      exact->filter = Solid::kReferenceFilter;
      s.textures.at(name) = exact;
    };
  }
  out.push_back(a);
}

}  // namespace mapray
