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
  openvdb::FloatGrid::Ptr grid;    // a float grid, or
  openvdb::Vec3SGrid::Ptr vector;  // a vector grid (read from a file)
  float voxel_size = 1.0f;

  const openvdb::GridBase& base() const {
    return grid ? static_cast<const openvdb::GridBase&>(*grid) : *vector;
  }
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

// Sampling the tree directly (no accessor cache) keeps lookups const and thread-safe.
template <typename Tree, typename Value>
Value sample_tree(const Tree& tree, const openvdb::Vec3d& index, VdbGrid::Sampling sampling) {
  Value value{};
  switch (sampling) {
    case VdbGrid::Sampling::kPoint:
      openvdb::tools::PointSampler::sample(tree, index, value);
      break;
    case VdbGrid::Sampling::kTrilinear:
      openvdb::tools::BoxSampler::sample(tree, index, value);
      break;
    case VdbGrid::Sampling::kQuadratic:
      openvdb::tools::QuadraticSampler::sample(tree, index, value);
      break;
  }
  return value;
}

float luminance(const openvdb::Vec3s& v) {
  return 0.2126f * v.x() + 0.7152f * v.y() + 0.0722f * v.z();
}

openvdb::Coord holding_voxel(const openvdb::GridBase& grid, const glm::vec3& p) {
  return openvdb::Coord::round(grid.transform().worldToIndex(openvdb::Vec3d(p.x, p.y, p.z)));
}

}  // namespace

int VdbGrid::sampling_reach(Sampling sampling) {
  // From the voxel holding p (round): trilinear reads floor..floor + 1, quadratic
  // floor - 1..floor + 1, which is round - 2 when p's fraction is at least a half.
  return sampling == Sampling::kPoint ? 0 : sampling == Sampling::kTrilinear ? 1 : 2;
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
  const openvdb::Vec3d index =
      impl_->base().transform().worldToIndex(openvdb::Vec3d(p.x, p.y, p.z));
  if (impl_->vector) {
    return luminance(
        sample_tree<openvdb::Vec3STree, openvdb::Vec3s>(impl_->vector->tree(), index, sampling));
  }
  return sample_tree<openvdb::FloatTree, float>(impl_->grid->tree(), index, sampling);
}

glm::vec3 VdbGrid::sample_rgb(const glm::vec3& p, Sampling sampling) const {
  const openvdb::Vec3d index =
      impl_->base().transform().worldToIndex(openvdb::Vec3d(p.x, p.y, p.z));
  if (!impl_->vector)
    return glm::vec3(sample_tree<openvdb::FloatTree, float>(impl_->grid->tree(), index, sampling));
  const openvdb::Vec3s v =
      sample_tree<openvdb::Vec3STree, openvdb::Vec3s>(impl_->vector->tree(), index, sampling);
  return {v.x(), v.y(), v.z()};
}

bool VdbGrid::is_vector() const {
  return impl_->vector != nullptr;
}

VdbGrid VdbGrid::read(const std::string& path, const std::string& name) {
  openvdb::initialize();
  openvdb::GridBase::Ptr base;
  std::vector<std::string> names;
  try {
    openvdb::io::File file(path);
    file.open(false);  // every leaf now: delayed loading would hide the grid's bytes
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
  auto impl = std::make_unique<Impl>();
  impl->grid = openvdb::gridPtrCast<openvdb::FloatGrid>(base);
  impl->vector = openvdb::gridPtrCast<openvdb::Vec3SGrid>(base);
  if (!impl->grid && !impl->vector) {
    throw VdbFileError("grid '" + name + "' of '" + path + "' holds " + base->valueType() +
                           " values; a float or vec3s grid is needed",
                       true);
  }
  impl->voxel_size = float(base->voxelSize()[0]);
  return VdbGrid(std::move(impl));
}

void VdbGrid::write(const std::string& path, const std::string& name,
                    const std::vector<std::pair<std::string, std::string>>& metadata) const {
  openvdb::GridBase::Ptr grid = impl_->base().deepCopyGrid();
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
  const auto value = impl_->base().getMetadata<openvdb::StringMetadata>(key);
  return value ? value->value() : std::string();
}

bool VdbGrid::holds(const glm::vec3& p) const {
  const openvdb::Coord ijk = holding_voxel(impl_->base(), p);
  return impl_->vector ? impl_->vector->tree().isValueOn(ijk) : impl_->grid->tree().isValueOn(ijk);
}

float VdbGrid::sample(const glm::vec3& p) const {
  return sample(p, Sampling::kTrilinear);
}

float VdbGrid::voxel(const glm::ivec3& ijk) const {
  const openvdb::Coord at(ijk.x, ijk.y, ijk.z);
  return impl_->vector ? luminance(impl_->vector->tree().getValue(at))
                       : impl_->grid->tree().getValue(at);
}

float VdbGrid::voxel_size() const {
  return impl_->voxel_size;
}
float VdbGrid::background() const {
  return impl_->vector ? luminance(impl_->vector->background()) : impl_->grid->background();
}
uint64_t VdbGrid::active_voxel_count() const {
  return impl_->base().activeVoxelCount();
}
uint64_t VdbGrid::leaf_count() const {
  return impl_->base().baseTree().leafCount();
}
uint64_t VdbGrid::dense_bytes() const {
  const openvdb::CoordBBox box = impl_->base().evalActiveVoxelBoundingBox();
  if (box.empty()) return 0;
  using Leaf = openvdb::FloatTree::LeafNodeType;
  uint64_t leaves = 1;
  for (int axis = 0; axis < 3; ++axis)
    leaves *= uint64_t((box.dim()[axis] + int(Leaf::DIM) - 1) / int(Leaf::DIM));
  // This grid's tree above its leaves, and every leaf of the box.
  const uint64_t leaf_bytes =
      impl_->vector ? openvdb::Vec3STree::LeafNodeType().memUsage() : Leaf().memUsage();
  const uint64_t tree_bytes = memory_bytes() - leaf_count() * leaf_bytes;
  return tree_bytes + leaves * leaf_bytes;
}
uint64_t VdbGrid::memory_bytes() const {
  return impl_->base().memUsage();
}

}  // namespace mapray
