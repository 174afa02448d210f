// A 3D bitmap read from a .vdb file (`type = "vdb"`): the float or vector grid a tool wrote,
// sampled at
// the hit's object-space (or world) point, mapped by the texture's own transform and then by
// the grid's (its voxel size and placement, as the file gives them).
//
// Method: OpenVDB's samplers (point, trilinear, quadratic; vdb_grid.h). A float grid's value is
// a height, or through a colour ramp (solid_placement.h) an albedo; a vector grid's (x, y, z)
// is an RGB albedo, and its luminance a height. Colours are clamped to [0, 1].
// Outside the grid's stored voxels a lookup reads the grid's background; lookups that read
// any voxel not stored are counted, and a render warns with their share.
// Known failure modes: a grid stores its values at voxel centres, so detail finer than two
// voxels is gone, and no footprint filter applies (a fine grid seen from afar aliases).
#pragma once

#include <optional>
#include <vector>

#include "textures/solid/grid_texture.h"
#include "textures/solid/solid_placement.h"
#include "textures/solid/vdb_grid.h"

namespace mapray {

class VdbTexture : public GridTexture {
 public:
  VdbTexture(VdbGrid grid, SolidPlacement placement, VdbGrid::Sampling sampling,
             std::vector<glm::vec3> colors);

  void eval_rgb(std::span<const TextureQuery> queries, std::span<glm::vec3> out) const override;
  void eval_float(std::span<const TextureQuery> queries, std::span<float> out) const override;
  bool uses_object_point() const override { return placement_.space == SolidSpace::kObject; }
  size_t memory_bytes() const override { return grid_.memory_bytes(); }
  const VdbGrid* grid() const override { return &grid_; }

 private:
  // The query's point in the grid's space, counted if the grid does not store its voxel;
  // none for a point that is not finite.
  std::optional<glm::vec3> lookup_point(const TextureQuery& query) const;
  float value(const TextureQuery& query) const;
  glm::vec3 color(const TextureQuery& query) const;

  VdbGrid grid_;
  SolidPlacement placement_;
  VdbGrid::Sampling sampling_;
  std::vector<glm::vec3> colors_;
};

}  // namespace mapray
