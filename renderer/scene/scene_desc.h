// The plain description of a scene, as parsed and validated from a TOML file (and `--set`
// overrides). No Embree, no pixels: build.h turns it into renderable structures, lazily.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/core/errors.h"
#include "renderer/core/subdivision.h"
#include "renderer/scene/family_tables.h"
#include "shadows/shadow_settings.h"
#include "textures/bump.h"
#include "textures/bump_grid_texture.h"
#include "textures/checkerboard.h"
#include "textures/color_space.h"
#include "textures/environment/environment_map.h"
#include "textures/lightmap/light_map.h"
#include "textures/linear/distance_texture.h"
#include "textures/linear/texgen_texture.h"
#include "textures/sine_texture.h"
#include "textures/solid/baked_solid.h"
#include "textures/solid/procedural_solid.h"
#include "textures/texture_filter.h"
#include "textures/wrap_mode.h"

namespace mapray {

struct TransformDesc {
  glm::vec3 translate{0.0f};
  glm::vec3 rotate_deg{0.0f};  // Euler angles, applied X then Y then Z
  glm::vec3 scale{1.0f};
  FileLoc loc;
  glm::mat4 world_from_object() const;
};

// How the integrator sizes texture footprints.
enum class LodMethod {
  kDifferentials,  // ray differentials (Igehy 1999): anisotropic, exact to first order
  kCones,          // ray cones (Akenine-Moller et al. 2019): one isotropic width per ray
};

struct RenderDesc {
  int width = 640;
  int height = 480;
  int spp = 4;
  std::optional<int> reference_spp;  // compare's reference spp; defaults to spp
  int max_depth = 4;                 // mirror bounces
  unsigned seed = 1;
  glm::vec3 background{0.0f};
  LodMethod lod = LodMethod::kDifferentials;
  FileLoc loc;
};

enum class CameraType { kPerspective, kOrthographic };

struct CameraDesc {
  CameraType type = CameraType::kPerspective;
  glm::vec3 position{0.0f, 0.0f, 5.0f};
  glm::vec3 look_at{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov_deg = 45.0f;  // vertical, perspective only
  float height = 2.0f;    // view height in world units, orthographic only
  FileLoc loc;
};

// An environment map (textures/environment/environment_map.h): read from an image file, or
// captured from the scene before the frame (renderer/pipeline/environment_capture.h).
struct EnvmapDesc {
  std::string name;
  EnvironmentLayout layout = EnvironmentLayout::kCube;
  int resolution = 256;  // a cube face's side, a lat-long's height, a sphere's diameter
  std::string file;      // empty: captured
  FileLoc file_loc;
  std::optional<glm::vec3> position;  // the capture point; default: its mirrors' centre
  int samples = 4;                    // the capture's samples per texel
  EnvironmentMap::Filter filter = EnvironmentMap::Filter::kTrilinear;
  FileLoc loc;
};

// Who refines and displaces: OpenSubdiv here (displaced_mesh.h), or Embree's own subdivision
// surfaces (embree_subdivision.h).
enum class DisplacementMethod { kOpenSubdiv, kEmbreeSubdiv };

// An object's displacement map (renderer/shapes/displaced_mesh.h); texture empty for none.
struct DisplacementDesc {
  std::string texture;
  float scale = 1.0f;
  int level = 4;
  // Above zero: adaptive refinement instead of `level`, every displaced edge at most this many
  // pixels long in the camera.
  float max_edge_pixels = 0.0f;
  float flat_stretch = 1.0f;  // with max_edge_pixels: AdaptiveRule::flat_stretch
  DisplacementMethod method = DisplacementMethod::kOpenSubdiv;
  // Default: Catmull-Clark for a glTF mesh whose triangles pair up into quads, else Loop.
  std::optional<SubdivisionScheme> scheme;
  float crease_angle = kDefaultCreaseAngle;  // radians (the scene writes degrees)
  // A bump map's height added to this one: to_reference's, for an object with both (the
  // bump's reference is the displacement it imitates).
  std::string bump_texture;
  float bump_scale = 0.0f;
  // Instead of `level`: the level whose edges project below kSubPixelEdge pixels (the
  // reference's; set by to_reference, never by the scene file).
  bool sub_pixel = false;
  bool from_bump = false;  // made by to_reference from a bump map (the scene has none)
  FileLoc loc;
};

// An object's light map (textures/lightmap/light_map.h); `enabled` false for none. The luxel
// size is luxel_size when given, else the object's largest extent over `resolution`.
struct LightMapDesc {
  bool enabled = false;
  float luxel_size = 0.0f;  // world units; 0: from resolution
  int resolution = 0;
  std::vector<std::string> lights;  // the lights it holds, in the scene's order; all by default
  int samples = 4;                  // per luxel side: samples^2 points per luxel
  LightMap::Filter filter = LightMap::Filter::kBilinear;
  // Whose layout: a mesh's own TEXCOORD_1 when it has one (kAuto), else (or always, with
  // kGenerated) charts mapray makes.
  enum class Charts { kAuto, kGenerated };
  Charts charts = Charts::kAuto;
  FileLoc loc;
};

struct ObjectDesc {
  std::string name;
  const ShapeType* type = nullptr;         // shape_types() (renderer/shapes/shape_desc.h)
  std::shared_ptr<const ShapeDesc> shape;  // the type's own keys
  std::string material;  // empty only for types with their own materials (glTF meshes)
  FileLoc material_loc;
  TransformDesc transform;
  DisplacementDesc displacement;
  LightMapDesc lightmap;
  // True (a displaced object): shadows come from its undisplaced surface, while rays from the
  // camera see the displaced one; set by with_undisplaced_shadows, never by the scene file.
  bool undisplaced_shadows = false;
  FileLoc loc;

  // The shape's keys as their type (the caller knows it; std::bad_cast otherwise).
  template <typename T>
  const T& shape_as() const {
    return dynamic_cast<const T&>(*shape);
  }
};

// What camera and mirror rays see when they leave the scene: an environment map read from a
// file (`[environment] map = NAME`) or a constant radiance (`color`, which stands for
// render.background); without either, render.background.
struct EnvironmentDesc {
  std::string map;  // an [envmaps] entry with a file; empty: a constant
  FileLoc map_loc;
  std::optional<glm::vec3> color;
};

struct SceneDesc {
  std::string path;  // the scene file
  std::string dir;   // its folder; relative asset paths resolve against it
  // Of the scene's TOML with its overrides applied, as toml++ prints it (renderer/parts/):
  // one scene description, however its file is laid out.
  std::string description_digest;
  RenderDesc render;
  CameraDesc camera;
  TextureTable textures;  // renderer/textures/texture_desc.h
  MaterialTable materials;  // renderer/materials/material_desc.h
  std::map<std::string, EnvmapDesc> envmaps;
  EnvironmentDesc environment;
  LightTable lights;  // renderer/lights/light_desc.h
  std::map<std::string, ObjectDesc> objects;
};

// Caps on sizes so a typo cannot ask for terabytes.
// A mesh's light map: luxels times the lights it holds (192 MiB of irradiance).
inline constexpr double kMaxLightMapValues = double(1 << 24);
inline constexpr int kMaxLightMapSamples = 64;  // per luxel side
inline constexpr int kMaxResolution = 16384;
inline constexpr int kMaxSpp = 65536;
inline constexpr int kMaxDepth = 64;
inline constexpr int kMaxSubdivisions = 2048;
inline constexpr int kMaxLightSamples = 4096;
inline constexpr int kMaxShadowMapResolution = 16384;
// compare's reference spp when a scene approximates something and names none.
inline constexpr int kDefaultReferenceSpp = 256;
// Scene-wide cap on every coordinate and length (positions, sizes, radii, translations, sizes
// times scale, glTF vertices once placed). A float's spacing is 1 at 1e7, so beyond it a hit
// point cannot be offset off its surface; far beyond it (around 1e18) Embree's own checks
// assert and abort the whole process, which no exception can report.
inline constexpr double kMaxCoordinate = 1e7;

// Whether the scene's films carry mirror_in_mirror (renderer/integrator/integrator.h): when it
// declares environment maps, used or not, so that an approximation and its reference have the
// same channels.
inline bool has_mirror_channel(const SceneDesc& scene) {
  return !scene.envmaps.empty();
}

}  // namespace mapray
