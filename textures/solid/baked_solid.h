// A procedural solid texture baked into a sparse OpenVDB grid (`bake = { voxel_size = S }`):
// the lecture's 3D bitmap, made from the function it stands for, stored only where the
// surfaces that use it can look it up.
//
// Method: the surfaces' triangles (in the texture's own space) are sampled at S/2, and the band
// stores every voxel that a lookup (`sampling`) reads anywhere within a tolerance of a sample:
// how far a point of a triangle may lie from its nearest sample, plus how far the triangles may
// stray from the true surface (a sphere's tessellation). No other voxel is made. Each stored
// voxel holds the exact function at its centre; lookups read the grid at the hit's
// texture-space point.
// Before the bake lookups read the exact function; a displacement is given the exact function
// itself (renderer/pipeline/build.cpp: the surface must exist before the band around it).
// Outside the band (a surface the bake did not see): the grid's background, 0.5, the middle of
// every pattern's range; lookups that read any voxel not stored are counted
// (outside_fraction).
// Known failure modes: detail finer than two voxels is lost (a bake is a low-pass filter
// without the footprint: a fine grid still aliases far away), and a quadratic lookup
// overshoots next to sharp detail.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "renderer/core/mesh.h"
#include "renderer/core/named_values.h"
#include "textures/solid/grid_texture.h"
#include "textures/solid/procedural_solid.h"
#include "textures/solid/vdb_grid.h"

namespace mapray {

// The most a bake may hold (its estimate is checked before anything is allocated).
inline constexpr uint64_t kMaxBakeBytes = uint64_t(4) << 30;

class BakedSolidTexture : public GridTexture {
 public:
  using Sampling = VdbGrid::Sampling;
  static constexpr float kBackground = 0.5f;

  // voxel_size 0: set_voxel_size before the bake.
  BakedSolidTexture(std::shared_ptr<const ProceduralSolidTexture> exact, float voxel_size,
                    Sampling sampling);
  void set_voxel_size(float voxel_size) { voxel_size_ = voxel_size; }

  // Stores the grid around `points` (texture space): samples of triangles at most
  // sample_spacing() apart, the true surface within `margin` of the triangles.
  void bake(const std::vector<glm::vec3>& points, float margin);
  float sample_spacing() const;
  // How far from a sample a surface point may lie (texture units): the band covers every
  // lookup within it.
  float tolerance(float margin) const;

  void eval_rgb(std::span<const TextureQuery> queries, std::span<glm::vec3> out) const override;
  void eval_float(std::span<const TextureQuery> queries, std::span<float> out) const override;
  bool uses_object_point() const override { return exact_->uses_object_point(); }
  size_t memory_bytes() const override { return grid_ ? grid_->memory_bytes() : 0; }

  const ProceduralSolidTexture& exact() const { return *exact_; }
  const std::shared_ptr<const ProceduralSolidTexture>& exact_texture() const { return exact_; }
  const VdbGrid* grid() const override { return grid_ ? &*grid_ : nullptr; }
  Sampling sampling() const { return sampling_; }
  float voxel_size() const { return voxel_size_; }
  // The value a lookup at texture-space point p reads.
  float sample(const glm::vec3& p) const;

 private:
  float value(const TextureQuery& query) const;

  std::shared_ptr<const ProceduralSolidTexture> exact_;
  float voxel_size_;
  Sampling sampling_;
  std::optional<VdbGrid> grid_;
};

// Points on the mesh's triangles at most `spacing` apart (each triangle's barycentric lattice,
// corners included), mapped by `to_texture`, appended to `out`.
void sample_triangles(const TriangleMesh& mesh, const glm::mat4& to_texture, float spacing,
                      std::vector<glm::vec3>& out);
// How many points sample_triangles makes (counted without making them: a long triangle
// makes many, whatever its area).
double triangle_sample_count(const TriangleMesh& mesh, const glm::mat4& to_texture, float spacing);
// The triangles' total area after `to_texture` (what a bake's band covers).
double triangle_area(const TriangleMesh& mesh, const glm::mat4& to_texture);

}  // namespace mapray
