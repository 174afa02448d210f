#include "renderer/scene/texture_reader.h"

#include "renderer/scene/value_checks.h"

namespace mapray {

namespace {

using Solid = ProceduralSolidTexture;

// The texture's own placement: `transform = { translate, rotate, scale }` as an object's,
// read as the inverse (space to texture).
glm::mat4 texture_from_space(TableReader& r) {
  std::optional<TableReader> table = r.table("transform");
  if (!table) return glm::mat4(1.0f);
  const TransformDesc transform = read_transform_keys(*table);
  table->finish();
  return glm::inverse(transform.world_from_object());
}

// Where a solid texture reads its points: `space` and its own `transform`.
SolidPlacement read_placement(TableReader& r) {
  SolidPlacement placement;
  placement.space = r.choice("space", placement.space, solid_space_names());
  placement.texture_from_space = texture_from_space(r);
  return placement;
}

// A procedural solid texture's keys (procedural_solid.h); `type` names its pattern.
void read_solid(TableReader& r, TextureDesc& texture) {
  Solid::Params& s = texture.solid;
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
  texture.solid_filter = r.choice("filter", texture.solid_filter, Solid::filter_names());
  if (std::optional<TableReader> bake = r.table("bake")) {
    SolidBakeDesc& b = texture.bake.emplace();
    b.loc = bake->loc();
    const toml::node& size =
        bake->require("voxel_size", "a number > 0 in the texture's units, or \"auto\"");
    if (!size.is_string() || *size.value<std::string>() != "auto") {
      b.voxel_size =
          static_cast<float>(bake->as_number(size, "'voxel_size'", Range::above_up_to(0, 1e6)));
    }
    b.sampling = bake->choice("sampling", b.sampling, grid_sampling_names());
    bake->finish();
    if (r.get("filter")) {
      r.fail(r.loc_of("filter"),
             "a baked texture has no 'filter': its grid is the filter "
             "(drop 'filter', or 'bake' to filter each lookup)");
    }
  }
}

// A texgen texture's keys (texgen_texture.h); the texture it feeds is checked once every
// texture is known (check_texgen_references).
void read_texgen(TableReader& r, TexgenDesc& texgen) {
  texgen.texture = r.required_string("texture");
  texgen.texture_loc = r.loc_of("texture");
  texgen.space = r.choice("space", texgen.space, TexgenTexture::space_names());
  const Range coefficient = Range::closed(-1e6, 1e6);
  texgen.plane_s = r.vec4("s", texgen.plane_s, coefficient);
  texgen.plane_t = r.vec4("t", texgen.plane_t, coefficient);
}

// A distance texture's keys (distance_texture.h): `point`, `plane` or `object`, the ramp over
// `range` and the contour lines.
void read_distance(TableReader& r, TextureDesc& texture) {
  DistanceTexture::Params& d = texture.distance;
  const bool point = r.get("point") != nullptr, plane = r.get("plane") != nullptr,
             object = r.get("object") != nullptr;
  if (int(point) + int(plane) + int(object) > 1) {
    r.fail(r.loc_of(object ? "object" : "plane"),
           "give one of 'point', 'plane' and 'object', not several");
  }
  if (!point && !plane && !object)
    r.fail(r.loc(), "a distance texture needs 'point', 'plane' or 'object'");
  if (point) d.point = r.vec3("point", d.point, coordinate_range());
  if (object) {  // checked once the objects are read (check_distance_objects)
    d.from = DistanceTexture::From::kObject;
    texture.distance_object = r.required_string("object");
    texture.distance_object_loc = r.loc_of("object");
    if (texture.distance_object.empty()) r.fail(texture.distance_object_loc, "'object' is empty");
  }
  if (plane) {
    const glm::vec4 p = r.vec4("plane", d.plane, Range::closed(-1e7, 1e7));
    const std::optional<glm::vec3> n = normalized(glm::vec3(p));
    if (!n) r.fail(r.loc_of("plane"), "'plane' needs a normal [a, b, c] that is not zero");
    // d = (n . p + c) / |n|: a distance in world units whatever the plane's scale.
    const float length = glm::length(glm::vec3(p));
    d.from = DistanceTexture::From::kPlane;
    d.plane = glm::vec4(*n, p.w / length);
  }
  d.range = r.vec2("range", d.range, Range::closed(-1e7, 1e7));
  if (!(d.range.y > d.range.x))
    r.fail(r.loc_of("range"), "'range' must run from a smaller distance to a larger one");
  d.ramp = r.vec3_list("ramp", 1, 64, Range::closed(0, 1));
  if (d.ramp.empty()) d.ramp = {glm::vec3(0.1f, 0.2f, 0.8f), glm::vec3(0.9f, 0.9f, 0.2f)};
  d.interval = static_cast<float>(r.number("interval", d.interval, Range::closed(0, 1e7)));
  d.line_width = static_cast<float>(r.number("line_width", 0.05f * d.interval, Range::at_least(0)));
  if (d.interval > 0.0f && !(d.line_width < d.interval))
    r.fail(r.loc_of("line_width"), "'line_width' must be below 'interval'");
  d.line_color = r.vec3("line_color", d.line_color, Range::closed(0, 1));
  texture.distance_filter =
      r.choice("filter", texture.distance_filter, DistanceTexture::filter_names());
}

}  // namespace

TextureDesc read_texture(TableReader& r, const std::string& scene_dir) {
  TextureDesc texture;
  texture.loc = r.loc();
  texture.type =
      r.required_choice<TextureType>("type", {{"image", TextureType::kImage},
                                              {"checkerboard", TextureType::kCheckerboard},
                                              {"constant", TextureType::kConstant},
                                              {"sine", TextureType::kSine},
                                              {"bump_grid", TextureType::kBumpGrid},
                                              {"fbm", TextureType::kSolid},
                                              {"turbulence", TextureType::kSolid},
                                              {"marble", TextureType::kSolid},
                                              {"wood", TextureType::kSolid},
                                              {"vdb", TextureType::kVdb},
                                              {"texgen", TextureType::kTexgen},
                                              {"distance", TextureType::kDistance},
                                              {"ramp", TextureType::kRamp}});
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
    case TextureType::kSolid:
      read_solid(r, texture);
      break;
    case TextureType::kVdb:
      texture.file = read_asset_file(r, "file", "VDB file", scene_dir, texture.file_loc);
      texture.vdb_grid = r.required_string("grid");
      texture.vdb_grid_loc = r.loc_of("grid");
      texture.vdb_sampling = r.choice("sampling", texture.vdb_sampling, grid_sampling_names());
      texture.solid.placement = read_placement(r);
      texture.solid.colors = r.vec3_list("colors", 1, 64, Range::closed(0, 1));
      break;
    case TextureType::kTexgen:
      read_texgen(r, texture.texgen);
      break;
    case TextureType::kDistance:
      read_distance(r, texture);
      break;
    case TextureType::kRamp:
      texture.ramp_colors = r.vec3_list("colors", 1, 64, Range::closed(0, 1));
      if (texture.ramp_colors.empty())
        r.fail(r.loc(), "a ramp needs 'colors', a list of [r, g, b] in [0, 1]");
      texture.wrap = r.choice("wrap", WrapMode::kClamp,
                              {{"clamp", WrapMode::kClamp},
                               {"repeat", WrapMode::kRepeat},
                               {"mirror", WrapMode::kMirror}});
      break;
  }
  if (texture.type != TextureType::kSolid && texture.type != TextureType::kVdb &&
      texture.type != TextureType::kTexgen && texture.type != TextureType::kDistance)
    texture.uv_scale = r.vec2("uv_scale", texture.uv_scale, Range::non_zero());
  r.finish();
  return texture;
}

}  // namespace mapray
