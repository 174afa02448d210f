// VdbGrid's calls, forwarded to the VDB module (vdb_grid_impl.h).
#include "textures/solid/vdb_grid.h"

#include "renderer/core/errors.h"
#include "renderer/core/module_file.h"
#include "textures/solid/vdb_grid_impl.h"

namespace mapray {

namespace {

const VdbModuleFunctions* load() {
  using Entry = const VdbModuleFunctions* (*)();
  const auto entry =
      reinterpret_cast<Entry>(module_symbol(kVdbModuleName, kVdbModuleEntryPoint));
  const VdbModuleFunctions* functions = entry();
  if (!functions || functions->abi_version != kVdbModuleAbiVersion ||
      functions->box_bytes != sizeof(VoxelBox)) {
    throw RuntimeFailure("the VDB module " + module_path(kVdbModuleName) +
                         " is not this build's");
  }
  return functions;  // the module stays loaded for the process
}

const VdbModuleFunctions& vdb_module() {
  static const VdbModuleFunctions* functions = load();
  return *functions;
}

}  // namespace

VdbGrid::VdbGrid(std::unique_ptr<VdbGridImpl> impl) : impl_(std::move(impl)) {}
VdbGrid::VdbGrid(VdbGrid&&) noexcept = default;
VdbGrid& VdbGrid::operator=(VdbGrid&&) noexcept = default;
VdbGrid::~VdbGrid() = default;

VdbGrid VdbGrid::from_field(const VoxelBox& box, float voxel_size,
                            const std::function<float(const glm::vec3&)>& field, float background) {
  return VdbGrid(vdb_module().from_field(box, voxel_size, field, background));
}

VdbGrid VdbGrid::narrow_band(const std::vector<glm::vec3>& points, float voxel_size,
                             Sampling sampling, float tolerance,
                             const std::function<float(const glm::vec3&)>& field,
                             float background) {
  return VdbGrid(
      vdb_module().narrow_band(points, voxel_size, sampling, tolerance, field, background));
}

VdbGrid VdbGrid::read(const std::string& path, const std::string& name) {
  return VdbGrid(vdb_module().read(path, name));
}

uint64_t VdbGrid::file_grid_bytes(const std::string& path, const std::string& name) {
  return vdb_module().file_grid_bytes(path, name);
}

void VdbGrid::write(const std::string& path, const std::string& name,
                    const std::vector<std::pair<std::string, std::string>>& metadata) const {
  impl_->write(path, name, metadata);
}

std::string VdbGrid::metadata(const std::string& key) const { return impl_->metadata(key); }

float VdbGrid::sample(const glm::vec3& p) const {
  return impl_->sample(p, Sampling::kTrilinear, nullptr);
}
float VdbGrid::sample(const glm::vec3& p, Sampling sampling, bool* inside) const {
  return impl_->sample(p, sampling, inside);
}
glm::vec3 VdbGrid::sample_rgb(const glm::vec3& p, Sampling sampling, bool* inside) const {
  return impl_->sample_rgb(p, sampling, inside);
}
bool VdbGrid::is_vector() const { return impl_->is_vector(); }
float VdbGrid::voxel(const glm::ivec3& ijk) const { return impl_->voxel(ijk); }
float VdbGrid::voxel_size() const { return impl_->voxel_size(); }
float VdbGrid::background() const { return impl_->background(); }
uint64_t VdbGrid::active_voxel_count() const { return impl_->active_voxel_count(); }
uint64_t VdbGrid::leaf_count() const { return impl_->leaf_count(); }
uint64_t VdbGrid::dense_bytes() const { return impl_->dense_bytes(); }
uint64_t VdbGrid::memory_bytes() const { return impl_->memory_bytes(); }

}  // namespace mapray
