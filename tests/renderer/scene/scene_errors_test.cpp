// Bad scenes: each must fail with a SceneError at the exact line:col of the offending value (or
// key), saying what was expected. The same scenes are then fed to the `mapray` executable,
// which must print `file:line:col: error:` and exit with code 2 without writing an image.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "renderer/core/errors.h"
#include "renderer/pipeline/scene_loader.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

namespace fs = std::filesystem;

struct BadScene {
  const char* name;  // also the file name: NAME.toml
  const char* toml;
  int line;
  int column;
  const char* message;  // a substring of SceneError::message()
};

// A valid tail, appended to every scene so that only the line under test is wrong.
constexpr const char* kValidTail = R"(
[materials.steel]
type = "mirror"
[objects.ball]
type = "sphere"
material = "steel"
)";

const std::vector<BadScene>& bad_scenes() {
  static const std::vector<BadScene> scenes = {
      {"syntax_error", "format = 1\n[render]\nspp = = 4\n", 3, 7, "Error while parsing value"},
      {"unknown_key", "format = 1\n[lights.key]\ntype = \"point\"\nintensty = 50\n", 4, 1,
       "unknown key 'intensty' in [lights.key]; did you mean 'intensity'?"},
      {"wrong_type", "format = 1\n[camera]\nfov = \"wide\"\n", 3, 7,
       "expected a number for 'fov', got string"},
      {"nan", "format = 1\n[camera]\nposition = [0, nan, 5]\n", 3, 16,
       "value must be finite for 'position[1]', got nan"},
      {"infinite", "format = 1\n[lights.sun]\ntype = \"directional\"\nirradiance = inf\n", 4, 14,
       "value must be finite for 'irradiance', got inf"},
      {"missing_texture",
       "format = 1\n[textures.wood]\ntype = \"image\"\nfile = \"no_such_wood.png\"\n", 4, 8,
       "texture file not found: "},
      {"negative_resolution", "format = 1\n[render]\nresolution = [-640, 480]\n", 3, 15,
       "'resolution[0]' must be in 1..16384, got -640"},
      {"huge_resolution", "format = 1\n[render]\nresolution = [640, 100000]\n", 3, 20,
       "'resolution[1]' must be in 1..16384, got 100000"},
      {"int_beyond_int_range", "format = 1\n[render]\nspp = 9223372036854775807\n", 3, 7,
       "'spp' must be in 1..65536, got 9223372036854775807"},
      {"float_for_int", "format = 1\n[render]\nspp = 4.0\n", 3, 7,
       "expected an integer for 'spp', got float"},
      {"unknown_light_type", "format = 1\n[lights.key]\ntype = \"spto\"\n", 3, 8,
       "'type' must be one of \"point\", \"spot\", \"directional\", \"rect\", \"projector\", "
       "got \"spto\"; "
       "did you mean \"spot\"?"},
      {"unknown_shadow_method",
       "format = 1\n[lights.key]\ntype = \"point\"\nshadow = { method = \"rya\" }\n", 4, 21,
       "'method' must be one of \"ray\", \"map\", \"hybrid\", \"volume\", \"planar\", "
       "\"projective\", \"none\", "
       "got \"rya\"; did you mean \"ray\"?"},
      {"planar_unknown_receiver",
       "format = 1\n[lights.key]\ntype = \"point\"\n"
       "shadow = { method = \"planar\", receiver = \"flor\" }\n"
       "[objects.floor]\ntype = \"plane\"\n",
       4, 42, "no object named 'flor' in [objects]; did you mean 'floor'?"},
      {"planar_without_receiver",
       "format = 1\n[lights.key]\ntype = \"point\"\nshadow = { method = \"planar\" }\n", 4, 10,
       "planar shadows need 'receiver'"},
      {"projective_without_occluders",
       "format = 1\n[lights.key]\ntype = \"point\"\nshadow = { method = \"projective\" }\n", 4, 10,
       "projective shadows need 'occluders'"},
      {"projective_unknown_occluder",
       "format = 1\n[lights.key]\ntype = \"point\"\n"
       "shadow = { method = \"projective\", occluders = [\"crate\", \"cube\"] }\n"
       "[objects.crate]\ntype = \"box\"\n",
       4, 57, "no object named 'cube' in [objects]"},
      {"projective_occluder_not_a_string",
       "format = 1\n[lights.key]\ntype = \"point\"\n"
       "shadow = { method = \"projective\", occluders = [3] }\n",
       4, 48, "expected a string for 'occluders' entries, got integer"},
      {"shadow_key_of_no_method",
       "format = 1\n[lights.key]\ntype = \"point\"\n"
       "shadow = { method = \"planar\", receiver = \"floor\", pcf_sise = 3 }\n"
       "[objects.floor]\ntype = \"plane\"\n",
       4, 51, "unknown key 'pcf_sise' in [lights.key.shadow]"},
      {"pcss_on_a_point_light",
       "format = 1\n[lights.key]\ntype = \"point\"\nshadow = { method = \"map\", filter = \"pcss\" "
       "}\n",
       4, 37, "needs a rect light"},
      {"volume_counting_typo",
       "format = 1\n[lights.key]\ntype = \"point\"\n"
       "shadow = { method = \"volume\", counting = \"z-fail\" }\n",
       4, 42, "'counting' must be one of \"zpass\", \"zfail\", got \"z-fail\""},
      {"hybrid_band_negative",
       "format = 1\n[lights.key]\ntype = \"point\"\nshadow = { method = \"hybrid\", band = -1 }\n",
       4, 38, "'band' must be in [0, 100], got -1"},
      {"unknown_material", "format = 1\n[objects.floor]\ntype = \"plane\"\nmaterial = \"stel\"\n",
       4, 12, "no material named 'stel' in [materials]; did you mean 'steel'?"},
      {"unknown_texture", "format = 1\n[materials.wood]\ntype = \"diffuse\"\nalbedo = \"wod\"\n", 4,
       10, "no texture named 'wod'"},
      {"missing_type", "format = 1\n[objects.floor]\nmaterial = \"steel\"\n", 2, 1,
       "missing required key 'type' in [objects.floor]"},
      {"unknown_section", "format = 1\n[camrea]\nfov = 30\n", 2, 2,
       "unknown key 'camrea' at the top level; did you mean 'camera'?"},
      {"key_of_another_type", "format = 1\n[camera]\ntype = \"orthographic\"\nfov = 30\n", 4, 1,
       "unknown key 'fov' in [camera]; expected one of: type, position, look_at, up, height"},
      {"bad_name", "format = 1\n[lights.\"key light\"]\ntype = \"point\"\n", 2, 9,
       "invalid light name 'key light'"},
      {"sphere_scale_not_uniform",
       "format = 1\n[objects.ball2]\ntype = \"sphere\"\nmaterial = \"steel\"\n"
       "transform = { scale = [1, 2, 1] }\n",
       5, 23, "a sphere's transform scale must be uniform"},
      {"cylinder_scale_not_uniform",
       "format = 1\n[objects.tube]\ntype = \"cylinder\"\nmaterial = \"steel\"\n"
       "transform = { scale = [1, 2, 1] }\n",
       5, 23, "a cylinder's transform scale must be uniform"},
      {"cylinder_capped_not_bool",
       "format = 1\n[objects.tube]\ntype = \"cylinder\"\nmaterial = \"steel\"\ncapped = 1\n", 5, 10,
       "expected true or false for 'capped', got integer"},
      {"cylinder_height_zero",
       "format = 1\n[objects.tube]\ntype = \"cylinder\"\nmaterial = \"steel\"\nheight = 0\n", 5, 10,
       "'height' must be in (0, 1e+07], got 0"},
      {"spot_angles", "format = 1\n[lights.s]\ntype = \"spot\"\ninner_angle = 40\n", 4, 15,
       "'inner_angle' (40) must be <= 'outer_angle' (30)"},
      {"camera_up_parallel", "format = 1\n[camera]\nposition = [0, 5, 0]\nup = [0, 2, 0]\n", 4, 6,
       "'up' [0, 2, 0] must not be parallel to the view direction"},
      {"format_version", "format = 2\n", 1, 10, "unsupported scene format 2"},
      // Coordinates and lengths are capped at 1e7 (beyond it Embree aborts the process).
      {"camera_position_huge", "format = 1\n[camera]\nposition = [2e18, 1, 4]\n", 3, 13,
       "'position[0]' must be in [-1e+07, 1e+07], got 2e+18"},
      {"camera_look_at_huge", "format = 1\n[camera]\nlook_at = [0, 0, -1.5e7]\n", 3, 18,
       "'look_at[2]' must be in [-1e+07, 1e+07], got -1.5e+07"},
      {"camera_opposite_huge",
       "format = 1\n[camera]\nposition = [3e38, 0, 0]\nlook_at = [-3e38, 0, 0]\n", 3, 13,
       "'position[0]' must be in [-1e+07, 1e+07], got 3e+38"},
      {"ortho_height_huge", "format = 1\n[camera]\ntype = \"orthographic\"\nheight = 3e38\n", 4, 10,
       "'height' must be in (0, 1e+07], got 3e+38"},
      {"camera_view_too_short",
       "format = 1\n[camera]\nposition = [0, 0, 0]\nlook_at = [0, 0, 1e-30]\n", 4, 11,
       "'look_at' - 'position' = [0, 0, 1e-30] is too short to give a direction"},
      {"camera_up_zero", "format = 1\n[camera]\nup = [0, 0, 0]\n", 3, 6, "'up' must be nonzero"},
      {"camera_up_huge", "format = 1\n[camera]\nup = [3e38, 0, 0]\n", 3, 6,
       "'up' [3e+38, 0, 0] cannot be normalised in float"},
      {"point_position_huge", "format = 1\n[lights.k]\ntype = \"point\"\nposition = [0, 1e8, 0]\n",
       4, 16, "'position[1]' must be in [-1e+07, 1e+07], got 1e+08"},
      {"spot_look_at_huge", "format = 1\n[lights.s]\ntype = \"spot\"\nlook_at = [0, 0, -5e7]\n", 4,
       18, "'look_at[2]' must be in [-1e+07, 1e+07], got -5e+07"},
      {"spot_axis_too_short",
       "format = 1\n[lights.s]\ntype = \"spot\"\nposition = [0, 0, 0]\nlook_at = [1e-25, 0, 0]\n",
       5, 11, "'look_at' - 'position' = [1e-25, 0, 0] is too short to give a direction"},
      {"rect_position_huge", "format = 1\n[lights.r]\ntype = \"rect\"\nposition = [-2e7, 0, 0]\n",
       4, 13, "'position[0]' must be in [-1e+07, 1e+07], got -2e+07"},
      {"rect_size_huge", "format = 1\n[lights.r]\ntype = \"rect\"\nsize = [1, 2e7]\n", 4, 12,
       "'size[1]' must be in (0, 1e+07], got 2e+07"},
      {"rect_axis_too_short", "format = 1\n[lights.r]\ntype = \"rect\"\nlook_at = [0, 5, 1e-30]\n",
       4, 11, "'look_at' - 'position' = [0, 0, 1e-30] is too short to give a direction"},
      {"directional_zero",
       "format = 1\n[lights.sun]\ntype = \"directional\"\ndirection = [0, 0, 0]\n", 4, 13,
       "'direction' must be nonzero"},
      {"directional_huge",
       "format = 1\n[lights.sun]\ntype = \"directional\"\ndirection = [0, -3e38, 0]\n", 4, 13,
       "'direction' [0, -3e+38, 0] cannot be normalised in float"},
      {"directional_tiny",
       "format = 1\n[lights.sun]\ntype = \"directional\"\ndirection = [1e-30, 0, 0]\n", 4, 13,
       "'direction' [1e-30, 0, 0] cannot be normalised in float"},
      {"translate_huge",
       "format = 1\n[objects.b]\ntype = \"box\"\nmaterial = \"steel\"\n"
       "transform = { translate = [1e9, 0, 0] }\n",
       5, 28, "'translate[0]' must be in [-1e+07, 1e+07], got 1e+09"},
      {"scale_tiny",
       "format = 1\n[objects.b]\ntype = \"box\"\nmaterial = \"steel\"\ntransform = { scale = 1e-7 "
       "}\n",
       5, 23, "'scale' must be in [-1e+07, -1e-06] or [1e-06, 1e+07], got 1e-07"},
      {"scale_zero_component",
       "format = 1\n[objects.b]\ntype = \"box\"\nmaterial = \"steel\"\n"
       "transform = { scale = [1, 0, 1] }\n",
       5, 27, "'scale[1]' must be in [-1e+07, -1e-06] or [1e-06, 1e+07], got 0"},
      {"scale_huge",
       "format = 1\n[objects.b]\ntype = \"sphere\"\nmaterial = \"steel\"\n"
       "transform = { scale = -1e8 }\n",
       5, 23, "'scale' must be in [-1e+07, -1e-06] or [1e-06, 1e+07], got -1e+08"},
      {"sphere_radius_huge",
       "format = 1\n[objects.b]\ntype = \"sphere\"\nmaterial = \"steel\"\nradius = 1e30\n", 5, 10,
       "'radius' must be in (0, 1e+07], got 1e+30"},
      {"sphere_scaled_radius_huge",
       "format = 1\n[objects.b]\ntype = \"sphere\"\nmaterial = \"steel\"\nradius = 1e4\n"
       "transform = { scale = -1e4 }\n",
       5, 10,
       "'radius' 10000 times the transform's scale -10000 is 1e+08; the scaled length must be <= "
       "1e+07"},
      {"plane_size_huge",
       "format = 1\n[objects.p]\ntype = \"plane\"\nmaterial = \"steel\"\nsize = [2e7, 1]\n", 5, 9,
       "'size[0]' must be in (0, 1e+07], got 2e+07"},
      {"plane_scaled_size_huge",
       "format = 1\n[objects.p]\ntype = \"plane\"\nmaterial = \"steel\"\nsize = [1, 1e6]\n"
       "transform = { scale = [1, 1, 100] }\n",
       5, 12, "'size[1]' 1e+06 times the transform's scale 100 is 1e+08"},
      {"box_size_huge",
       "format = 1\n[objects.b]\ntype = \"box\"\nmaterial = \"steel\"\nsize = [1, 1, 1e10]\n", 5,
       15, "'size[2]' must be in (0, 1e+07], got 1e+10"},
      {"box_scaled_size_huge",
       "format = 1\n[objects.b]\ntype = \"box\"\nmaterial = \"steel\"\nsize = [1, 2e4, 1]\n"
       "[objects.b.transform]\nscale = [1, 1e3, 1]\n",
       5, 12, "'size[1]' 20000 times the transform's scale 1000 is 2e+07"},
      // Texture colours are albedos, so they are in [0, 1].
      {"checker_color_above_one",
       "format = 1\n[textures.c]\ntype = \"checkerboard\"\ncolor_a = [1, 2, 1]\n", 4, 15,
       "'color_a[1]' must be in [0, 1], got 2"},
      {"checker_color_b_above_one",
       "format = 1\n[textures.c]\ntype = \"checkerboard\"\ncolor_b = [0.5, 0.5, 1.5]\n", 4, 22,
       "'color_b[2]' must be in [0, 1], got 1.5"},
      {"constant_value_above_one",
       "format = 1\n[textures.c]\ntype = \"constant\"\nvalue = [1.5, 0, 0]\n", 4, 10,
       "'value[0]' must be in [0, 1], got 1.5"},
      // Bump and displacement maps name a height texture and stay in their ranges.
      {"bump_unknown_texture",
       "format = 1\n[materials.m]\ntype = \"diffuse\"\nbump = { texture = \"nope\" }\n", 4, 20,
       "no texture named 'nope'"},
      {"bump_without_texture",
       "format = 1\n[textures.h]\ntype = \"sine\"\n[materials.m]\ntype = \"diffuse\"\n"
       "bump = { scale = 2 }\n",
       6, 8, "missing required key 'texture' in [materials.m.bump]"},
      {"bump_bad_terminator",
       "format = 1\n[textures.h]\ntype = \"sine\"\n[materials.m]\ntype = \"diffuse\"\n"
       "bump = { texture = \"h\", terminator = \"soft\" }\n",
       6, 38, "'terminator' must be one of \"chiang\", \"none\", got \"soft\""},
      {"solid_bands_on_fbm", "format = 1\n[textures.n]\ntype = \"fbm\"\nbands = 3\n", 4, 9,
       "'bands' does not apply to a fbm texture"},
      {"solid_uv_scale", "format = 1\n[textures.n]\ntype = \"marble\"\nuv_scale = [2, 2]\n", 4, 1,
       "unknown key 'uv_scale'"},
      {"solid_octaves_too_many", "format = 1\n[textures.n]\ntype = \"wood\"\noctaves = 40\n", 4, 11,
       "'octaves' must be in 1..16, got 40"},
      {"solid_colors_not_triples",
       "format = 1\n[textures.n]\ntype = \"fbm\"\ncolors = [[1, 0, 0], [0, 1]]\n", 4, 22,
       "expected an array of 3 numbers for 'colors[1]'"},
      {"solid_colors_out_of_range",
       "format = 1\n[textures.n]\ntype = \"fbm\"\ncolors = [[1, 0, 2]]\n", 4, 18,
       "'colors[0][2]' must be in [0, 1]"},
      {"solid_colors_empty", "format = 1\n[textures.n]\ntype = \"fbm\"\ncolors = []\n", 4, 10,
       "'colors' must have 1 to 64 entries, got 0"},
      {"solid_bad_space", "format = 1\n[textures.n]\ntype = \"fbm\"\nspace = \"uv\"\n", 4, 9,
       "'space' must be one of \"object\", \"world\", got \"uv\""},
      {"solid_transform_zero_scale",
       "format = 1\n[textures.n]\ntype = \"fbm\"\ntransform = { scale = 0 }\n", 4, 23, "'scale'"},
      {"bake_zero_voxel", "format = 1\n[textures.n]\ntype = \"fbm\"\nbake = { voxel_size = 0 }\n",
       4, 23, "'voxel_size' must be in (0, 1e+06], got 0"},
      {"bake_no_voxel_size", "format = 1\n[textures.n]\ntype = \"fbm\"\nbake = { }\n", 4, 8,
       "missing required key 'voxel_size'"},
      {"bake_with_filter",
       "format = 1\n[textures.n]\ntype = \"fbm\"\nfilter = \"point\"\nbake = { voxel_size = 1 }\n",
       4, 10, "a baked texture has no 'filter'"},
      {"bake_bad_sampling",
       "format = 1\n[textures.n]\ntype = \"fbm\"\nbake = { voxel_size = 1, sampling = \"cubic\" "
       "}\n",
       4, 37, "'sampling' must be one of \"trilinear\", \"point\", \"quadratic\""},
      {"displacement_level_too_deep",
       "format = 1\n[textures.h]\ntype = \"sine\"\n[objects.p]\ntype = \"plane\"\n"
       "material = \"steel\"\ndisplacement = { texture = \"h\", level = 11 }\n",
       7, 41, "'level' must be in 0..10, got 11"},
      {"displacement_bad_scheme",
       "format = 1\n[textures.h]\ntype = \"sine\"\n[objects.p]\ntype = \"plane\"\n"
       "material = \"steel\"\ndisplacement = { texture = \"h\", scheme = \"butterfly\" }\n",
       7, 42, "'scheme' must be one of \"loop\", \"catmull-clark\", got \"butterfly\""},
      {"displacement_level_and_max_edge_pixels",
       "format = 1\n[textures.h]\ntype = \"sine\"\n[objects.p]\ntype = \"plane\"\n"
       "material = \"steel\"\ndisplacement = { texture = \"h\", level = 3, max_edge_pixels = 2 }\n",
       7, 62, "give 'level' (uniform refinement) or 'max_edge_pixels' (adaptive), not both"},
      {"displacement_max_edge_pixels_zero",
       "format = 1\n[textures.h]\ntype = \"sine\"\n[objects.p]\ntype = \"plane\"\n"
       "material = \"steel\"\ndisplacement = { texture = \"h\", max_edge_pixels = 0 }\n",
       7, 51, "'max_edge_pixels' must be"},
      {"displacement_flat_stretch_without_adaptive",
       "format = 1\n[textures.h]\ntype = \"sine\"\n[objects.p]\ntype = \"plane\"\n"
       "material = \"steel\"\ndisplacement = { texture = \"h\", level = 3, flat_stretch = 4 }\n",
       7, 59, "'flat_stretch' applies to 'max_edge_pixels' only"},
      {"displacement_embree_loop",
       "format = 1\n[textures.h]\ntype = \"sine\"\n[objects.p]\ntype = \"plane\"\n"
       "material = \"steel\"\n"
       "displacement = { texture = \"h\", method = \"embree_subdiv\", scheme = \"loop\" }\n",
       7, 68, "subdivides by Catmull-Clark only"},
      {"displacement_bad_method",
       "format = 1\n[textures.h]\ntype = \"sine\"\n[objects.p]\ntype = \"plane\"\n"
       "material = \"steel\"\ndisplacement = { texture = \"h\", method = \"osd\" }\n",
       7, 42, "'method' must be one of \"opensubdiv\", \"embree_subdiv\", got \"osd\""},
      {"sine_as_albedo",
       "format = 1\n[textures.h]\ntype = \"sine\"\n[materials.m]\ntype = \"diffuse\"\n"
       "albedo = \"h\"\n",
       6, 10, "texture 'h' is a sine height field"},
      {"sine_amplitude_huge", "format = 1\n[textures.h]\ntype = \"sine\"\namplitude = 1e300\n", 4,
       13, "value is too large for 'amplitude'"},
      {"constant_value_negative",
       "format = 1\n[textures.c]\ntype = \"constant\"\nvalue = [0, -0.1, 0]\n", 4, 13,
       "'value[1]' must be in [0, 1], got -0.1"},
      {"texgen_misspelt",
       "format = 1\n[textures.stripes]\ntype = \"checkerboard\"\n"
       "[textures.t]\ntype = \"texgen\"\ntexture = \"strpes\"\n",
       6, 11, "did you mean 'stripes'"},
      {"texgen_feeds_solid",
       "format = 1\n[textures.wood]\ntype = \"wood\"\n"
       "[textures.t]\ntype = \"texgen\"\ntexture = \"wood\"\n",
       6, 11, "is not a uv texture"},
      {"texgen_plane_short",
       "format = 1\n[textures.t]\ntype = \"texgen\"\ntexture = \"t\"\n"
       "s = [1, 0, 0]\n",
       5, 5, "array of 4 numbers for 's'"},
      {"distance_without_reference", "format = 1\n[textures.d]\ntype = \"distance\"\n", 2, 1,
       "needs 'point', 'plane' or 'object'"},
      {"ramp_without_colors", "format = 1\n[textures.r]\ntype = \"ramp\"\n", 2, 1,
       "a ramp needs 'colors'"},
      {"texgen_feeds_itself", "format = 1\n[textures.t]\ntype = \"texgen\"\ntexture = \"t\"\n", 4,
       11, "is not a uv texture"},
      {"distance_object_empty", "format = 1\n[textures.d]\ntype = \"distance\"\nobject = \"\"\n", 4,
       10, "'object' is empty"},
      {"distance_object_displaces",
       "format = 1\n[textures.d]\ntype = \"distance\"\nobject = \"ball\"\n"
       "[objects.slab]\ntype = \"plane\"\nmaterial = \"steel\"\n"
       "displacement = { texture = \"d\" }\n",
       8, 16, "cannot displace one"},
      {"distance_object_misspelt",
       "format = 1\n[textures.d]\ntype = \"distance\"\nobject = \"bal\"\n", 4, 10,
       "did you mean 'ball'"},
      {"distance_point_and_plane",
       "format = 1\n[textures.d]\ntype = \"distance\"\npoint = [0, 0, 0]\n"
       "plane = [0, 1, 0, 0]\n",
       5, 9, "not several"},
      {"distance_zero_normal",
       "format = 1\n[textures.d]\ntype = \"distance\"\nplane = [0, 0, 0, 1]\n", 4, 9,
       "normal [a, b, c] that is not zero"},
      {"distance_line_too_wide",
       "format = 1\n[textures.d]\ntype = \"distance\"\npoint = [0, 0, 0]\ninterval = 0.1\n"
       "line_width = 0.1\n",
       6, 14, "'line_width' must be below 'interval'"},
      {"distance_range_reversed",
       "format = 1\n[textures.d]\ntype = \"distance\"\npoint = [0, 0, 0]\nrange = [2, 1]\n", 5, 9,
       "'range' must run from a smaller distance"},
      {"lightmap_on_sphere",
       "format = 1\n[lights.l]\ntype = \"point\"\n[objects.b]\ntype = \"sphere\"\n"
       "material = \"steel\"\nlightmap = { luxel_size = 0.1 }\n",
       7, 12, "a sphere is an analytic surface"},
      {"lightmap_size_and_resolution",
       "format = 1\n[lights.l]\ntype = \"point\"\n[objects.f]\ntype = \"plane\"\nmaterial = "
       "\"steel\"\nlightmap = { luxel_size = 0.1, resolution = 64 }\n",
       7, 45, "'luxel_size' (world units) or 'resolution'"},
      {"lightmap_no_size",
       "format = 1\n[lights.l]\ntype = \"point\"\n[objects.f]\ntype = \"plane\"\nmaterial = "
       "\"steel\"\nlightmap = { samples = 2 }\n",
       7, 12, "one of them"},
      {"lightmap_unknown_light",
       "format = 1\n[lights.lamp]\ntype = \"point\"\n[objects.f]\ntype = \"plane\"\n"
       "material = \"steel\"\nlightmap = { luxel_size = 0.1, lights = [\"lmap\"] }\n",
       7, 42, "no light named 'lmap' in [lights]; did you mean 'lamp'?"},
      {"lightmap_light_twice",
       "format = 1\n[lights.lamp]\ntype = \"point\"\n[objects.f]\ntype = \"plane\"\n"
       "material = \"steel\"\nlightmap = { luxel_size = 0.1, lights = [\"lamp\", \"lamp\"] }\n",
       7, 50, "light 'lamp' is named twice"},
      {"lightmap_no_lights",
       "format = 1\n[objects.f]\ntype = \"plane\"\nmaterial = \"steel\"\n"
       "lightmap = { luxel_size = 0.1 }\n",
       5, 12, "the scene has none to bake"},
      {"lightmap_unknown_key",
       "format = 1\n[lights.l]\ntype = \"point\"\n[objects.f]\ntype = \"plane\"\nmaterial = "
       "\"steel\"\nlightmap = { luxel_size = 0.1, fliter = \"bicubic\" }\n",
       7, 32, "unknown key 'fliter' in [objects.f.lightmap]; did you mean 'filter'?"},
      {"lightmap_zero_size",
       "format = 1\n[lights.l]\ntype = \"point\"\n[objects.f]\ntype = \"plane\"\nmaterial = "
       "\"steel\"\nlightmap = { luxel_size = 0 }\n",
       7, 27, "'luxel_size' must be in (0, 1e+07], got 0"},
      {"lightmap_with_displacement",
       "format = 1\n[textures.h]\ntype = \"sine\"\n[lights.l]\ntype = \"point\"\n"
       "[objects.f]\ntype = \"plane\"\nmaterial = \"steel\"\ndisplacement = { texture = \"h\" }\n"
       "lightmap = { luxel_size = 0.1 }\n",
       10, 12, "a displacement map moves it"},
  };
  return scenes;
}

// Where the scenes are written (and, for load_scene_from_string, what they are called, so that
// relative texture paths resolve to the same missing file in both tests). One fresh folder per
// process, so that concurrent runs do not collide, removed when the process ends.
const fs::path& scene_dir() {
  struct Dir {
    fs::path path = test::temp_dir("scene-errors");
    ~Dir() {
      std::error_code ignored;
      fs::remove_all(path, ignored);
    }
  };
  static const Dir dir;
  return dir.path;
}

std::string scene_path(const BadScene& scene) {
  return (scene_dir() / (std::string(scene.name) + ".toml")).string();
}

std::string scene_text(const BadScene& scene) {
  return std::string(scene.toml) + kValidTail;
}

TEST(SceneErrors, EachBadSceneFailsAtItsLineAndColumn) {
  for (const BadScene& scene : bad_scenes()) {
    SCOPED_TRACE(scene.name);
    const std::string path = scene_path(scene);
    const SceneError e = test::thrown_scene_error(
        [&] { load_scene_from_string(scene_text(scene), path); });
    EXPECT_EQ(e.loc().file, path);
    EXPECT_EQ(e.loc().line, scene.line) << e.what();
    EXPECT_EQ(e.loc().column, scene.column) << e.what();
    EXPECT_NE(e.message().find(scene.message), std::string::npos) << e.what();
  }
}

TEST(SceneErrors, MissingTextureNamesTheResolvedPath) {
  const BadScene& scene = bad_scenes()[5];
  ASSERT_STREQ(scene.name, "missing_texture");
  const SceneError e = test::thrown_scene_error(
      [&] { load_scene_from_string(scene_text(scene), scene_path(scene)); });
  EXPECT_EQ(e.message(),
            "texture file not found: " + (scene_dir() / "no_such_wood.png").string());
}

TEST(SceneErrors, ValidTailAloneLoads) {
  EXPECT_NO_THROW(load_scene_from_string(std::string("format = 1\n") + kValidTail, "ok.toml"));
}

using test::read_file;

// CLI TEST: needs the `mapray` executable (renderer/cli/main.cpp), which CMake builds before
// the tests. `mapray render BAD.toml -o OUT.png --quiet` must print `BAD.toml:LINE:COL: error:`
// on stderr, exit with code 2 and write no image.
TEST(SceneErrorsCli, RenderReportsFileLineColAndExitsWith2) {
  ASSERT_TRUE(fs::exists(MAPRAY_EXE)) << "the mapray executable is not built: " << MAPRAY_EXE;
  for (const BadScene& scene : bad_scenes()) {
    SCOPED_TRACE(scene.name);
    const std::string path = scene_path(scene);
    std::ofstream(path, std::ios::binary) << scene_text(scene);
    const fs::path image = scene_dir() / (std::string(scene.name) + ".png");
    const fs::path errors = scene_dir() / (std::string(scene.name) + ".stderr");
    fs::remove(image);
    const std::string command = std::string("'") + MAPRAY_EXE + "' render '" + path + "' -o '" +
                                image.string() + "' --quiet 2>'" + errors.string() + "'";
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << command;
    EXPECT_EQ(WEXITSTATUS(status), 2) << command;
    const std::string expected = std::string(scene.name) + ".toml:" + std::to_string(scene.line) +
                                 ":" + std::to_string(scene.column) + ": error:";
    const std::string stderr_text = read_file(errors);
    EXPECT_NE(stderr_text.find(expected), std::string::npos)
        << "expected '" << expected << "' in stderr:\n"
        << stderr_text;
    EXPECT_FALSE(fs::exists(image));
  }
}

}  // namespace
}  // namespace mapray
