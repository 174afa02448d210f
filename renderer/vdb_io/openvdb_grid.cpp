// The VDB module (textures/solid/vdb_grid_impl.h): VdbGrid's work over OpenVDB, the only code
// that links it. Built as libmapray_vdb.so and opened by mapray on the first grid made or read;
// it calls nothing of mapray's but what its headers define inline.
#include "textures/solid/vdb_grid_impl.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <openvdb/io/GridDescriptor.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tree/LeafManager.h>

namespace mapray {

namespace {

using Sampling = VdbGrid::Sampling;

// A float grid (baked) or a vector grid (read), answering VdbGrid's calls.
class OpenVdbGrid final : public VdbGridImpl {
 public:
  openvdb::FloatGrid::Ptr grid;    // a float grid, or
  openvdb::Vec3SGrid::Ptr vector;  // a vector grid (read from a file)
  float voxel_width = 1.0f;

  const openvdb::GridBase& base() const {
    return grid ? static_cast<const openvdb::GridBase&>(*grid) : *vector;
  }

  float sample(const glm::vec3& p, Sampling sampling, bool* inside) const override;
  glm::vec3 sample_rgb(const glm::vec3& p, Sampling sampling, bool* inside) const override;
  bool is_vector() const override { return vector != nullptr; }
  void write(const std::string& path, const std::string& name,
             const std::vector<std::pair<std::string, std::string>>& metadata) const override;
  std::string metadata(const std::string& key) const override;
  float voxel(const glm::ivec3& ijk) const override;
  float voxel_size() const override { return voxel_width; }
  float background() const override;
  uint64_t active_voxel_count() const override;
  uint64_t leaf_count() const override;
  uint64_t dense_bytes() const override;
  uint64_t memory_bytes() const override;
};

// A grid with no voxels; throws for a voxel size that is not positive and finite.
std::unique_ptr<OpenVdbGrid> empty(float voxel_size, float background) {
  if (!(voxel_size > 0.0f) || !std::isfinite(voxel_size)) {
    throw std::invalid_argument("VdbGrid: the voxel size must be positive and finite, got " +
                                std::to_string(voxel_size));
  }
  openvdb::initialize();  // registers the grid types; cheap and idempotent
  auto impl = std::make_unique<OpenVdbGrid>();
  impl->voxel_width = voxel_size;
  impl->grid = openvdb::FloatGrid::create(background);
  impl->grid->setTransform(openvdb::math::Transform::createLinearTransform(voxel_size));
  return impl;
}

// The voxels a lookup of each kind reads around index point x on one axis: the nearest
// (PointSampler rounds), floor..floor + 1 (BoxSampler) or floor - 1..floor + 1
// (QuadraticSampler).
int stencil_low(double x, Sampling sampling) {
  if (sampling == Sampling::kPoint) return int(std::floor(x + 0.5));
  return int(std::floor(x)) - (sampling == Sampling::kQuadratic ? 1 : 0);
}
int stencil_high(double x, Sampling sampling) {
  if (sampling == Sampling::kPoint) return int(std::floor(x + 0.5));
  return int(std::floor(x)) + 1;
}

// OpenVDB's samplers' arithmetic on the voxels they read, each read with probeValue so that
// one pass also tells whether all of them are active (the samplers report whether any is).
// Reading the tree directly (no accessor cache) keeps lookups const and thread-safe.
template <typename Tree, typename Value>
Value sample_tree(const Tree& tree, const openvdb::Vec3d& index, Sampling sampling,
                  bool& inside) {
  using openvdb::Coord;
  if (sampling == Sampling::kPoint) {
    Value value{};
    inside = tree.probeValue(Coord::round(index), value);
    return value;
  }
  const Coord low = Coord::floor(index);
  const openvdb::Vec3d uvw = index - low.asVec3d();
  inside = true;
  if (sampling == Sampling::kTrilinear) {
    Value data[2][2][2];
    for (int dx = 0; dx < 2; ++dx)
      for (int dy = 0; dy < 2; ++dy)
        for (int dz = 0; dz < 2; ++dz)
          inside &= tree.probeValue(low.offsetBy(dx, dy, dz), data[dx][dy][dz]);
    return openvdb::tools::BoxSampler::trilinearInterpolation(data, uvw);
  }
  Value data[3][3][3];
  for (int dx = 0; dx < 3; ++dx)
    for (int dy = 0; dy < 3; ++dy)
      for (int dz = 0; dz < 3; ++dz)
        inside &= tree.probeValue(low.offsetBy(dx - 1, dy - 1, dz - 1), data[dx][dy][dz]);
  return openvdb::tools::QuadraticSampler::triquadraticInterpolation(data, uvw);
}

// Whether a lookup's voxels (up to two beyond the index point) have int32 coordinates; NaN is
// not addressable.
bool addressable(const openvdb::Vec3d& index) {
  const double limit = double(VdbGrid::kMaxIndex);
  return std::abs(index.x()) < limit && std::abs(index.y()) < limit && std::abs(index.z()) < limit;
}

float luminance(const openvdb::Vec3s& v) {
  return 0.2126f * v.x() + 0.7152f * v.y() + 0.0722f * v.z();
}

std::unique_ptr<VdbGridImpl> from_field(const VoxelBox& box, float voxel_size,
                                        const VoxelField& field, float background) {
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
  return impl;
}

std::unique_ptr<VdbGridImpl> narrow_band(const std::vector<glm::vec3>& points, float voxel_size,
                                         Sampling sampling, float tolerance,
                                         const VoxelField& field, float background) {
  auto impl = empty(voxel_size, background);
  openvdb::FloatGrid& grid = *impl->grid;
  const openvdb::math::Transform& transform = grid.transform();
  const double reach = std::max(0.0, double(tolerance)) / voxel_size;
  {
    openvdb::FloatGrid::Accessor accessor = grid.getAccessor();
    for (const glm::vec3& p : points) {
      const openvdb::Vec3d x = transform.worldToIndex(openvdb::Vec3d(p.x, p.y, p.z));
      if (!addressable(x)) {
        throw std::invalid_argument("VdbGrid: a point lies more than 2^30 voxels from the origin");
      }
      int low[3], high[3];
      for (int axis = 0; axis < 3; ++axis) {
        low[axis] = stencil_low(x[axis] - reach, sampling);
        high[axis] = stencil_high(x[axis] + reach, sampling);
      }
      for (int i = low[0]; i <= high[0]; ++i)
        for (int j = low[1]; j <= high[1]; ++j)
          for (int k = low[2]; k <= high[2]; ++k)
            accessor.setValueOn(openvdb::Coord(i, j, k), background);
    }
  }
  openvdb::tree::LeafManager<openvdb::FloatTree> leaves(grid.tree());
  leaves.foreach ([&](openvdb::FloatTree::LeafNodeType& leaf, size_t) {
    for (auto voxel = leaf.beginValueOn(); voxel; ++voxel) {
      const openvdb::Vec3d centre = transform.indexToWorld(voxel.getCoord());
      voxel.setValue(field(glm::vec3(float(centre.x()), float(centre.y()), float(centre.z()))));
    }
  });
  return impl;
}

}  // namespace

float OpenVdbGrid::sample(const glm::vec3& p, Sampling sampling, bool* inside) const {
  const openvdb::Vec3d index =
      base().transform().worldToIndex(openvdb::Vec3d(p.x, p.y, p.z));
  if (!addressable(index)) {
    if (inside) *inside = false;
    return background();
  }
  bool all_active = false;
  const float value = vector ? luminance(sample_tree<openvdb::Vec3STree, openvdb::Vec3s>(
                                          vector->tree(), index, sampling, all_active))
                                    : sample_tree<openvdb::FloatTree, float>(
                                          grid->tree(), index, sampling, all_active);
  if (inside) *inside = all_active;
  return value;
}

glm::vec3 OpenVdbGrid::sample_rgb(const glm::vec3& p, Sampling sampling, bool* inside) const {
  if (!vector) return glm::vec3(sample(p, sampling, inside));
  const openvdb::Vec3d index =
      vector->transform().worldToIndex(openvdb::Vec3d(p.x, p.y, p.z));
  if (!addressable(index)) {
    if (inside) *inside = false;
    const openvdb::Vec3s b = vector->background();
    return {b.x(), b.y(), b.z()};
  }
  bool all_active = false;
  const openvdb::Vec3s v = sample_tree<openvdb::Vec3STree, openvdb::Vec3s>(
      vector->tree(), index, sampling, all_active);
  if (inside) *inside = all_active;
  return {v.x(), v.y(), v.z()};
}

namespace {

// The error for a file without grid `name`, listing the grids it has.
VdbFileError no_such_grid(const std::string& path, const std::string& name,
                          openvdb::io::File& file) {
  std::string listed;
  for (auto it = file.beginName(); it != file.endName(); ++it)
    listed += (listed.empty() ? "'" : ", '") + it.gridName() + "'";
  return VdbFileError("'" + path + "' has no grid named '" + name +
                          "' (its grids: " + (listed.empty() ? "none" : listed) + ")",
                      true);
}

// A file whose grid data claim sizes that cannot be: OpenVDB reads its buffers' sizes from the
// file and allocates them unchecked.
VdbFileError damaged(const std::string& path) {
  return VdbFileError("'" + path + "' is damaged: its grid data claim more memory than there is",
                      false);
}

// A file's bytes read with every read checked and every length it claims held to the bytes
// left: a damaged length cannot make it allocate more than the file.
class CheckedReader {
 public:
  CheckedReader(const std::string& path, uintmax_t size)
      : path_(path), size_(size), in_(path, std::ios::binary) {
    if (!in_) throw VdbFileError("cannot read '" + path + "'", false);
    in_.exceptions(std::ios::failbit | std::ios::badbit);
  }
  template <typename T>
  T value(const char* what) {
    hold(sizeof(T), what);
    T v;
    in_.read(reinterpret_cast<char*>(&v), sizeof v);
    return v;
  }
  std::string string(const char* what) {
    std::string text(hold(value<uint32_t>(what), what), '\0');
    in_.read(text.data(), std::streamsize(text.size()));
    return text;
  }
  void skip(uint64_t bytes, const char* what) {
    in_.seekg(std::streamoff(hold(bytes, what)), std::ios::cur);
  }
  uint64_t position() { return uint64_t(in_.tellg()); }
  void seek(uint64_t at) { in_.seekg(std::streamoff(at)); }
  [[noreturn]] void damaged(const std::string& what) {
    throw VdbFileError("'" + path_ + "' is cut short or damaged: " + what, false);
  }

 private:
  // `bytes`, when the file has that many left.
  uint64_t hold(uint64_t bytes, const char* what) {
    const uint64_t left = size_ - std::min<uint64_t>(size_, position());
    if (bytes > left) {
      damaged("its " + std::string(what) + " needs " + std::to_string(bytes) + " bytes at byte " +
              std::to_string(position()) + ", and " + std::to_string(left) + " are left");
    }
    return bytes;
  }

  std::string path_;
  uintmax_t size_;
  std::ifstream in_;
};

// A metadata map (the file's, or a grid's): a count, then each entry's name, type and value.
void walk_metadata(CheckedReader& in) {
  const int32_t entries = in.value<int32_t>("metadata count");
  if (entries < 0) in.damaged("a negative metadata count");
  for (int32_t e = 0; e < entries; ++e) {
    in.string("metadata name");
    in.string("metadata type");
    in.skip(in.value<uint32_t>("metadata size"), "metadata value");
  }
}

// Refuses a file cut short, or whose header claims more than it holds, before OpenVDB reads it:
// OpenVDB does not check its reads or the lengths it reads (a cut vector grid's file took 13 s
// to fail or ended in std::bad_alloc; a grid's metadata length set to 2^32 - 1 took 6 GB). Its
// header, metadata, grid descriptors and grids' metadata are walked here, and each grid must lie
// within the file.
void check_complete(const std::string& path) {
  std::error_code error;
  const uintmax_t size = std::filesystem::file_size(path, error);
  if (error) throw VdbFileError("cannot read '" + path + "': " + error.message(), false);
  CheckedReader in(path, size);
  try {
    if (in.value<int64_t>("magic number") != openvdb::OPENVDB_MAGIC)
      throw VdbFileError("'" + path + "' is not an OpenVDB file", false);
    const uint32_t version = in.value<uint32_t>("file version");
    in.skip(2 * sizeof(uint32_t), "library version");
    const bool has_offsets = in.value<char>("offsets flag") != 0;
    if (version >= openvdb::OPENVDB_FILE_VERSION_SELECTIVE_COMPRESSION &&
        version < openvdb::OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION)
      in.skip(sizeof(uint32_t), "compression flags");
    in.skip(36, "UUID");
    walk_metadata(in);
    const int32_t grids = in.value<int32_t>("grid count");
    if (grids < 0) in.damaged("a negative grid count");
    if (!has_offsets) return;  // a stream's: its grids are not located before they are read
    for (int32_t g = 0; g < grids; ++g) {
      const std::string name = in.string("grid name");
      in.string("grid type");
      if (version >= openvdb::OPENVDB_FILE_VERSION_GRID_INSTANCING) in.string("instance parent");
      const int64_t start = in.value<int64_t>("grid start");
      in.skip(sizeof(int64_t), "grid blocks");
      const int64_t end = in.value<int64_t>("grid end");
      if (start < int64_t(in.position()) || end < start || uintmax_t(end) > size) {
        in.damaged("its grid '" + openvdb::io::GridDescriptor::nameAsString(name) +
                   "' lies at bytes " + std::to_string(start) + " to " + std::to_string(end) +
                   " of " + std::to_string(size));
      }
      // The grid's own metadata, which OpenVDB reads before its tree.
      in.seek(uint64_t(start));
      if (version >= openvdb::OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION)
        in.skip(sizeof(uint32_t), "grid compression");
      walk_metadata(in);
      in.seek(uint64_t(end));
    }
  } catch (const std::ios_base::failure&) {
    in.damaged("a read of its header or grid descriptors failed");
  }
}

std::unique_ptr<VdbGridImpl> read(const std::string& path, const std::string& name) {
  openvdb::initialize();
  check_complete(path);
  openvdb::GridBase::Ptr base;
  try {
    openvdb::io::File file(path);
    file.open(false);  // every leaf now: delayed loading would hide the grid's bytes
    if (!file.hasGrid(name)) throw no_such_grid(path, name, file);
    base = file.readGrid(name);
    file.close();
  } catch (const openvdb::Exception& e) {
    throw VdbFileError("cannot read '" + path + "': " + e.what(), false);
  } catch (const std::bad_alloc&) {
    throw damaged(path);
  } catch (const std::length_error&) {
    throw damaged(path);
  }
  auto impl = std::make_unique<OpenVdbGrid>();
  impl->grid = openvdb::gridPtrCast<openvdb::FloatGrid>(base);
  impl->vector = openvdb::gridPtrCast<openvdb::Vec3SGrid>(base);
  if (!impl->grid && !impl->vector) {
    throw VdbFileError("grid '" + name + "' of '" + path + "' holds " + base->valueType() +
                           " values; a float or vec3s grid is needed",
                       true);
  }
  impl->voxel_width = float(base->voxelSize()[0]);
  return impl;
}

uint64_t file_grid_bytes(const std::string& path, const std::string& name) {
  openvdb::initialize();
  check_complete(path);
  try {
    openvdb::io::File file(path);
    file.open(false);
    if (!file.hasGrid(name)) throw no_such_grid(path, name, file);
    const openvdb::GridBase::Ptr meta = file.readGridMetadata(name);
    file.close();
    if (!meta->isType<openvdb::FloatGrid>() && !meta->isType<openvdb::Vec3SGrid>()) {
      throw VdbFileError("grid '" + name + "' of '" + path + "' holds " + meta->valueType() +
                             " values; a float or vec3s grid is needed",
                         true);
    }
    // OpenVDB records the grid's memUsage() when it writes it; a file that lacks it is
    // counted at four times its size (a generous allowance for its compression).
    if (const auto bytes =
            meta->getMetadata<openvdb::Int64Metadata>(openvdb::GridBase::META_FILE_MEM_BYTES))
      return uint64_t(std::max<int64_t>(bytes->value(), 0));
    return 4 * uint64_t(std::filesystem::file_size(path));
  } catch (const openvdb::Exception& e) {
    throw VdbFileError("cannot read '" + path + "': " + e.what(), false);
  } catch (const std::filesystem::filesystem_error& e) {
    throw VdbFileError("cannot read '" + path + "': " + e.code().message(), false);
  }
}

}  // namespace

void OpenVdbGrid::write(const std::string& path, const std::string& name,
                        const std::vector<std::pair<std::string, std::string>>& metadata) const {
  openvdb::GridBase::Ptr grid = base().deepCopyGrid();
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

std::string OpenVdbGrid::metadata(const std::string& key) const {
  const auto value = base().getMetadata<openvdb::StringMetadata>(key);
  return value ? value->value() : std::string();
}

float OpenVdbGrid::voxel(const glm::ivec3& ijk) const {
  const openvdb::Coord at(ijk.x, ijk.y, ijk.z);
  return vector ? luminance(vector->tree().getValue(at))
                       : grid->tree().getValue(at);
}

float OpenVdbGrid::background() const {
  return vector ? luminance(vector->background()) : grid->background();
}
uint64_t OpenVdbGrid::active_voxel_count() const {
  return base().activeVoxelCount();
}
uint64_t OpenVdbGrid::leaf_count() const {
  return base().baseTree().leafCount();
}
uint64_t OpenVdbGrid::dense_bytes() const {
  const openvdb::CoordBBox box = base().evalActiveVoxelBoundingBox();
  if (box.empty()) return 0;
  using Leaf = openvdb::FloatTree::LeafNodeType;
  uint64_t leaves = 1;
  for (int axis = 0; axis < 3; ++axis)
    leaves *= uint64_t((box.dim()[axis] + int(Leaf::DIM) - 1) / int(Leaf::DIM));
  // This grid's tree above its leaves, and every leaf of the box.
  const uint64_t leaf_bytes =
      vector ? openvdb::Vec3STree::LeafNodeType().memUsage() : Leaf().memUsage();
  const uint64_t tree_bytes = memory_bytes() - leaf_count() * leaf_bytes;
  return tree_bytes + leaves * leaf_bytes;
}
uint64_t OpenVdbGrid::memory_bytes() const {
  return base().memUsage();
}

namespace {

const VdbModuleFunctions kFunctions = {kVdbModuleAbiVersion, sizeof(VoxelBox), &from_field,
                                       &narrow_band,         &read,            &file_grid_bytes};

}  // namespace

}  // namespace mapray

extern "C" __attribute__((visibility("default"))) const mapray::VdbModuleFunctions*
mapray_vdb_functions() {
  return &mapray::kFunctions;
}
