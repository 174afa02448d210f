// A triangle mesh in world space (planes, boxes, glTF meshes): Embree reads the vertex and
// index arrays in place (shared buffers), so a mesh is held once. Smooth normals and uvs are
// interpolated from the vertices when the mesh has them; flat-faced meshes carry neither.
#pragma once

#include "renderer/core/shape.h"

namespace mapray {

// What a mesh triangle costs while the scene is built, for memory estimates: measured at 82
// bytes (vertices, indices and Embree's BVH) once built, and about twice that at the peak of
// Embree's build.
inline constexpr uint64_t kEstimatedBytesPerTriangle = 160;

// A glTF file holds about 36 bytes per triangle (indices, positions, normals and uvs).
inline constexpr uint64_t kEstimatedFileBytesPerTriangle = 36;

class MeshShape final : public Shape {
 public:
  // `mesh` is already in world space (TriangleMesh::transform).
  MeshShape(std::string object, const glm::mat4& world_from_object, TriangleMesh mesh);

  const TriangleMesh& mesh() const { return *mesh_; }

  unsigned add_to(EmbreeScene& scene) const override;
  void fill(std::span<const TracedRay> rays, HitFields fields,
            std::span<SurfaceHit> hits) const override;
  std::shared_ptr<const TriangleMesh> triangles() const override { return mesh_; }
  bool tessellated() const override { return false; }
  std::shared_ptr<const TriangleMesh> uv_cage() const override { return mesh_; }
  size_t memory_bytes() const override { return mesh_->memory_bytes(); }

 private:
  void fill_one(const TracedRay& traced, HitFields fields, SurfaceHit& hit) const;

  std::shared_ptr<const TriangleMesh> mesh_;
};

}  // namespace mapray
