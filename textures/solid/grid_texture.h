// A solid texture read from a VDB grid: a baked procedural one (baked_solid.h) or a file's
// (vdb_texture.h). Both count the lookups that fall outside the grid's stored voxels, where
// they read its background, so that a scene can say how often that happened.
#pragma once

#include <atomic>
#include <cstdint>

#include "renderer/core/named_values.h"
#include "textures/solid/vdb_grid.h"
#include "textures/texture.h"

namespace mapray {

// The scene names of VdbGrid's samplings, the default (trilinear) first.
inline const NamedValues<VdbGrid::Sampling>& grid_sampling_names() {
  static const NamedValues<VdbGrid::Sampling> names = {
      {"trilinear", VdbGrid::Sampling::kTrilinear},
      {"point", VdbGrid::Sampling::kPoint},
      {"quadratic", VdbGrid::Sampling::kQuadratic}};
  return names;
}

class GridTexture : public Texture {
 public:
  // Null until the grid exists (a bake before its surfaces are made).
  virtual const VdbGrid* grid() const = 0;
  // The share of lookups so far whose voxel the grid does not store.
  double outside_fraction() const {
    const uint64_t n = lookups_.load();
    return n ? double(outside_.load()) / double(n) : 0.0;
  }

 protected:
  void count_lookups(size_t n) const { lookups_.fetch_add(n, std::memory_order_relaxed); }
  void count_outside() const { outside_.fetch_add(1, std::memory_order_relaxed); }
  void reset_counts() {
    lookups_ = 0;
    outside_ = 0;
  }

 private:
  mutable std::atomic<uint64_t> lookups_{0}, outside_{0};
};

}  // namespace mapray
