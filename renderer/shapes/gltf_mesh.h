// `type = "mesh"`: the triangles of a glTF 2.0 file (`file`, .gltf or .glb), placed by the
// object's transform. Without a scene `material` each primitive keeps its file's base colour
// (factor times baseColorTexture, looked up with `filter`, as image textures are). Built as
// MeshShapes, one per primitive.
#pragma once

#include <memory>
#include <string>

#include "renderer/core/errors.h"
#include "renderer/shapes/shape_desc.h"
#include "textures/texture_filter.h"

namespace mapray {

struct GltfMeshDesc final : ShapeDesc {
  std::string file;                                          // resolved against the scene folder
  FileLoc file_loc;                                          // where `file` was written
  TextureFilter texture_filter = TextureFilter::kTrilinear;  // of the file's own textures

  void build(const ObjectDesc& object, ShapeSink& sink) const override;
  // From the file's size: its geometry only (the decoded size of its images is not known
  // before they are decoded).
  uint64_t estimated_bytes() const override;
  bool pairs_quads() const override { return true; }
  // Its file's base-colour textures, filtered by texture_filter (a scene material replaces
  // them: not in use then).
  void declare_approximation(const std::string& object, const ObjectDesc& desc,
                             std::vector<Approximation>& out) const override;
  static std::shared_ptr<const ShapeDesc> read(ShapeReading& reading);
};

}  // namespace mapray
