// VdbGrid's two halves. vdb_grid.cpp, in mapray, forwards every call to a VdbGridImpl made by
// the VDB module, libmapray_vdb.so (renderer/vdb_io/openvdb_grid.cpp), which is the only code
// that links OpenVDB and which mapray opens (module_file.h) on the first grid made or read.
// Linked into the executable, OpenVDB's library cost every process about 50 ms of symbol
// binding (57,000 of its 66,000 relocations), for the one texture type that uses it.
//
// The interface passes C++ types and exceptions (std::invalid_argument, VdbFileError) between
// two parts of one build: the module checks the ABI version and the sizes it was built with.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "textures/solid/vdb_grid.h"

namespace mapray {

// What VdbGrid's methods of the same names do (vdb_grid.h).
class VdbGridImpl {
 public:
  virtual ~VdbGridImpl() = default;
  virtual float sample(const glm::vec3& p, VdbGrid::Sampling sampling, bool* inside) const = 0;
  virtual glm::vec3 sample_rgb(const glm::vec3& p, VdbGrid::Sampling sampling,
                               bool* inside) const = 0;
  virtual bool is_vector() const = 0;
  virtual void write(const std::string& path, const std::string& name,
                     const std::vector<std::pair<std::string, std::string>>& metadata) const = 0;
  virtual std::string metadata(const std::string& key) const = 0;
  virtual float voxel(const glm::ivec3& ijk) const = 0;
  virtual float voxel_size() const = 0;
  virtual float background() const = 0;
  virtual uint64_t active_voxel_count() const = 0;
  virtual uint64_t leaf_count() const = 0;
  virtual uint64_t dense_bytes() const = 0;
  virtual uint64_t memory_bytes() const = 0;
};

using VoxelField = std::function<float(const glm::vec3&)>;

// The module's factories: VdbGrid's static functions of the same names.
struct VdbModuleFunctions {
  int abi_version;
  size_t box_bytes;  // sizeof(VoxelBox) as the module saw it
  std::unique_ptr<VdbGridImpl> (*from_field)(const VoxelBox& box, float voxel_size,
                                             const VoxelField& field, float background);
  std::unique_ptr<VdbGridImpl> (*narrow_band)(const std::vector<glm::vec3>& points,
                                              float voxel_size, VdbGrid::Sampling sampling,
                                              float tolerance, const VoxelField& field,
                                              float background);
  std::unique_ptr<VdbGridImpl> (*read)(const std::string& path, const std::string& name);
  uint64_t (*file_grid_bytes)(const std::string& path, const std::string& name);
};

inline constexpr int kVdbModuleAbiVersion = 1;
inline constexpr const char* kVdbModuleName = "libmapray_vdb.so";
inline constexpr const char* kVdbModuleEntryPoint = "mapray_vdb_functions";

}  // namespace mapray
