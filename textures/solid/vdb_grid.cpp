// The only translation unit that includes OpenVDB (see vdb_grid.h).
#include "textures/solid/vdb_grid.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/Morphology.h>
#include <openvdb/tree/LeafManager.h>

namespace mapray {

struct VdbGrid::Impl {
  openvdb::FloatGrid::Ptr grid;
  float voxel_size = 1.0f;
};

VdbGrid::VdbGrid(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
VdbGrid::VdbGrid(VdbGrid&&) noexcept = default;
VdbGrid& VdbGrid::operator=(VdbGrid&&) noexcept = default;
VdbGrid::~VdbGrid() = default;

std::unique_ptr<VdbGrid::Impl> VdbGrid::empty(float voxel_size, float background) {
  if (!(voxel_size > 0.0f) || !std::isfinite(voxel_size)) {
    throw std::invalid_argument("VdbGrid: the voxel size must be positive and finite, got " +
                                std::to_string(voxel_size));
  }
  openvdb::initialize();  // registers the grid types; cheap and idempotent
  auto impl = std::make_unique<VdbGrid::Impl>();
  impl->voxel_size = voxel_size;
  impl->grid = openvdb::FloatGrid::create(background);
  impl->grid->setTransform(openvdb::math::Transform::createLinearTransform(voxel_size));
  return impl;
}

namespace {

openvdb::Coord holding_voxel(const openvdb::FloatGrid& grid, const glm::vec3& p) {
  return openvdb::Coord::round(grid.transform().worldToIndex(openvdb::Vec3d(p.x, p.y, p.z)));
}

}  // namespace

int VdbGrid::sampling_reach(Sampling sampling) {
  return sampling == Sampling::kPoint ? 0 : 1;  // trilinear: floor..floor + 1; quadratic: +-1
}

VdbGrid VdbGrid::from_field(const VoxelBox& box, float voxel_size,
                            const std::function<float(const glm::vec3&)>& field, float background) {
  auto impl = empty(voxel_size, background);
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

VdbGrid VdbGrid::narrow_band(const std::vector<glm::vec3>& points, float voxel_size, int dilation,
                             const std::function<float(const glm::vec3&)>& field,
                             float background) {
  auto impl = empty(voxel_size, background);
  openvdb::FloatGrid& grid = *impl->grid;
  {
    openvdb::FloatGrid::Accessor accessor = grid.getAccessor();
    for (const glm::vec3& p : points) accessor.setValueOn(holding_voxel(grid, p), background);
  }
  if (dilation > 0) {
    openvdb::tools::dilateActiveValues(grid.tree(), dilation, openvdb::tools::NN_FACE_EDGE_VERTEX,
                                       openvdb::tools::EXPAND_TILES);
  }
  const openvdb::math::Transform& transform = grid.transform();
  openvdb::tree::LeafManager<openvdb::FloatTree> leaves(grid.tree());
  leaves.foreach ([&](openvdb::FloatTree::LeafNodeType& leaf, size_t) {
    for (auto voxel = leaf.beginValueOn(); voxel; ++voxel) {
      const openvdb::Vec3d centre = transform.indexToWorld(voxel.getCoord());
      voxel.setValue(field(glm::vec3(float(centre.x()), float(centre.y()), float(centre.z()))));
    }
  });
  return VdbGrid(std::move(impl));
}

float VdbGrid::sample(const glm::vec3& p, Sampling sampling) const {
  const openvdb::Vec3d index = impl_->grid->transform().worldToIndex(openvdb::Vec3d(p.x, p.y, p.z));
  const openvdb::FloatTree& tree = impl_->grid->tree();
  float value = 0.0f;
  switch (sampling) {
    case Sampling::kPoint:
      openvdb::tools::PointSampler::sample(tree, index, value);
      break;
    case Sampling::kTrilinear:
      openvdb::tools::BoxSampler::sample(tree, index, value);
      break;
    case Sampling::kQuadratic:
      openvdb::tools::QuadraticSampler::sample(tree, index, value);
      break;
  }
  return value;
}

VdbGrid VdbGrid::read(const std::string& path, const std::string& name) {
  openvdb::initialize();
  openvdb::GridBase::Ptr base;
  std::vector<std::string> names;
  try {
    openvdb::io::File file(path);
    file.open();
    for (auto it = file.beginName(); it != file.endName(); ++it) names.push_back(it.gridName());
    if (file.hasGrid(name)) base = file.readGrid(name);
    file.close();
  } catch (const openvdb::Exception& e) {
    throw VdbFileError("cannot read '" + path + "': " + e.what(), false);
  }
  if (!base) {
    std::string listed;
    for (const std::string& n : names) listed += (listed.empty() ? "'" : ", '") + n + "'";
    throw VdbFileError("'" + path + "' has no grid named '" + name +
                           "' (its grids: " + (listed.empty() ? "none" : listed) + ")",
                       true);
  }
  openvdb::FloatGrid::Ptr grid = openvdb::gridPtrCast<openvdb::FloatGrid>(base);
  if (!grid) {
    throw VdbFileError("grid '" + name + "' of '" + path + "' holds " + base->valueType() +
                           " values; a float grid is needed",
                       true);
  }
  auto impl = std::make_unique<Impl>();
  impl->grid = grid;
  impl->voxel_size = float(grid->voxelSize()[0]);
  return VdbGrid(std::move(impl));
}

void VdbGrid::write(const std::string& path, const std::string& name,
                    const std::vector<std::pair<std::string, std::string>>& metadata) const {
  openvdb::FloatGrid::Ptr grid = impl_->grid->deepCopy();
  grid->setName(name);
  for (const auto& [key, value] : metadata) grid->insertMeta(key, openvdb::StringMetadata(value));
  const std::string temporary = path + ".partial";
  try {
    openvdb::io::File file(temporary);
    file.write({grid});
    file.close();
  } catch (const openvdb::Exception& e) {
    std::remove(temporary.c_str());
    throw VdbFileError("cannot write '" + path + "': " + e.what(), false);
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::remove(temporary.c_str());
    throw VdbFileError("cannot write '" + path + "': " + error.message(), false);
  }
}

std::string VdbGrid::metadata(const std::string& key) const {
  const auto value = impl_->grid->getMetadata<openvdb::StringMetadata>(key);
  return value ? value->value() : std::string();
}

bool VdbGrid::holds(const glm::vec3& p) const {
  return impl_->grid->tree().isValueOn(holding_voxel(*impl_->grid, p));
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
uint64_t VdbGrid::leaf_count() const {
  return impl_->grid->tree().leafCount();
}
uint64_t VdbGrid::dense_bytes() const {
  const openvdb::CoordBBox box = impl_->grid->evalActiveVoxelBoundingBox();
  if (box.empty()) return 0;
  using Leaf = openvdb::FloatTree::LeafNodeType;
  uint64_t leaves = 1;
  for (int axis = 0; axis < 3; ++axis)
    leaves *= uint64_t((box.dim()[axis] + int(Leaf::DIM) - 1) / int(Leaf::DIM));
  // This grid's tree above its leaves, and every leaf of the box.
  const uint64_t leaf_bytes = Leaf().memUsage();
  const uint64_t tree_bytes = memory_bytes() - impl_->grid->tree().leafCount() * leaf_bytes;
  return tree_bytes + leaves * leaf_bytes;
}
uint64_t VdbGrid::memory_bytes() const {
  return impl_->grid->memUsage();
}

}  // namespace mapray
