// Loads the triangle geometry and base colours of a glTF 2.0 file (.gltf or .glb).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/core/errors.h"
#include "renderer/core/mesh.h"
#include "renderer/shapes/shape_desc.h"
#include "textures/texture.h"
#include "textures/texture_filter.h"

namespace mapray {

// One mesh primitive, with its node transforms already applied: positions are in the glTF
// file's root space, which the scene object's transform then places in the world.
// Its material: the base colour factor (linear RGB; alpha is ignored), the linear-RGB base
// colour texture (decoded from sRGB, multiplied by the factor when shading; null without a
// baseColorTexture), and the normalTexture (linear, null without one) with its scale.
// Primitives using one glTF texture share the object.
struct GltfPrimitive {
  TriangleMesh mesh;
  FileMaterial material;
};

// Loads every TRIANGLES primitive reachable from the default scene (the first scene when none
// is marked default; every root node when the file has no scenes). Reads POSITION (required),
// NORMAL, TEXCOORD_0, TEXCOORD_1 (a light map's layout) and TANGENT (optional), indexed or not; a
// primitive with a normalTexture but no TANGENT gets generated tangents (generate_tangents,
// mesh.h). Any malformed or unsupported content throws SceneError(file_loc, "<path>: <what is
// wrong>"); file_loc is where the scene names the file. kSkip leaves base colours at their defaults
// and decodes no image: for objects whose scene material replaces the file's.
enum class GltfMaterials { kLoad, kSkip };
// Base-colour textures are looked up with `filter` (mip pyramids built only when it needs them).
std::vector<GltfPrimitive> load_gltf(const std::string& path, const FileLoc& file_loc,
                                     GltfMaterials materials = GltfMaterials::kLoad,
                                     TextureFilter filter = TextureFilter::kTrilinear);

}  // namespace mapray
