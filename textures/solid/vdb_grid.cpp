// The only translation unit that includes OpenVDB (see vdb_grid.h).
#include "textures/solid/vdb_grid.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>

namespace mapray {

struct VdbGrid::Impl {
  openvdb::FloatGrid::Ptr grid;
  float voxel_size = 1.0f;
};

VdbGrid::VdbGrid(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
VdbGrid::VdbGrid(VdbGrid&&) noexcept = default;
VdbGrid& VdbGrid::operator=(VdbGrid&&) noexcept = default;
VdbGrid::~VdbGrid() = default;

VdbGrid VdbGrid::from_field(const VoxelBox& box, float voxel_size,
                            const std::function<float(const glm::vec3&)>& field, float background) {
  if (!(voxel_size > 0.0f) || !std::isfinite(voxel_size)) {
    throw std::invalid_argument("VdbGrid: the voxel size must be positive and finite, got " +
                                std::to_string(voxel_size));
  }
  openvdb::initialize();  // registers the grid types; cheap and idempotent
  auto impl = std::make_unique<Impl>();
  impl->voxel_size = voxel_size;
  impl->grid = openvdb::FloatGrid::create(background);
  impl->grid->setTransform(openvdb::math::Transform::createLinearTransform(voxel_size));
  openvdb::FloatGrid::Accessor accessor = impl->grid->getAccessor();
  for (int k = box.lower.z; k <= box.upper.z; ++k) {
    for (int j = box.lower.y; j <= box.upper.y; ++j) {
      for (int i = box.lower.x; i <= box.upper.x; ++i) {
        const glm::vec3 centre = glm::vec3(i, j, k) * voxel_size;
        accessor.setValueOn(openvdb::Coord(i, j, k), field(centre));
      }
    }
  }
  return VdbGrid(std::move(impl));
}

float VdbGrid::sample(const glm::vec3& p) const {
  // Sampling the tree directly (no accessor cache) keeps this const and thread-safe.
  const openvdb::Vec3d index = impl_->grid->transform().worldToIndex(openvdb::Vec3d(p.x, p.y, p.z));
  float value = 0.0f;
  openvdb::tools::BoxSampler::sample(impl_->grid->tree(), index, value);
  return value;
}

float VdbGrid::voxel(const glm::ivec3& ijk) const {
  return impl_->grid->tree().getValue(openvdb::Coord(ijk.x, ijk.y, ijk.z));
}

float VdbGrid::voxel_size() const {
  return impl_->voxel_size;
}
float VdbGrid::background() const {
  return impl_->grid->background();
}
uint64_t VdbGrid::active_voxel_count() const {
  return impl_->grid->activeVoxelCount();
}
uint64_t VdbGrid::memory_bytes() const {
  return impl_->grid->memUsage();
}

}  // namespace mapray
