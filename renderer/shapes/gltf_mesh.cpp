#include "renderer/shapes/gltf_mesh.h"

#include <cctype>
#include <filesystem>

#include "renderer/scene/approximation.h"
#include "renderer/scene/scene_desc.h"
#include "renderer/scene/value_checks.h"
#include "renderer/shapes/gltf_loader.h"
#include "renderer/shapes/mesh_shape.h"

namespace mapray {

std::shared_ptr<const ShapeDesc> GltfMeshDesc::read(ShapeReading& reading) {
  auto desc = std::make_shared<GltfMeshDesc>();
  TableReader& r = reading.table;
  desc->file = read_asset_file(r, "file", "mesh", reading.scene_dir, desc->file_loc);
  std::string extension = std::filesystem::path(desc->file).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".gltf" && extension != ".glb") {
    r.fail(desc->file_loc, "mesh 'file' must be glTF 2.0 (.gltf or .glb), got " + desc->file);
  }
  // The file's base-colour textures are image textures like any other.
  desc->texture_filter = r.choice("filter", desc->texture_filter, image_filter_names());
  return desc;
}

void GltfMeshDesc::build(const ObjectDesc& object, ShapeSink& sink) const {
  const bool own_materials = object.material.empty();
  const glm::mat4 world_from_object = object.transform.world_from_object();
  std::vector<GltfPrimitive> primitives = load_gltf(
      file, file_loc, own_materials ? GltfMaterials::kLoad : GltfMaterials::kSkip, texture_filter);
  for (GltfPrimitive& primitive : primitives) {
    TriangleMesh& mesh = primitive.mesh;
    mesh.transform(world_from_object);
    // The loader caps what the scene file says; a glTF file's vertices are known only now.
    for (const glm::vec3& p : mesh.positions) {
      if (!(glm::all(glm::lessThanEqual(glm::abs(p), glm::vec3(float(kMaxCoordinate))))))
        throw SceneError(file_loc, "object '" + object.name + "' has a vertex at (" +
                                       std::to_string(p.x) + ", " + std::to_string(p.y) + ", " +
                                       std::to_string(p.z) + "), beyond the coordinate cap of 1e7");
    }
    auto shape = std::make_shared<const MeshShape>(object.name, world_from_object, std::move(mesh));
    if (own_materials) {
      sink.add_with_file_material(std::move(shape), primitive.material);
    } else {
      sink.add(std::move(shape));
    }
  }
}

uint64_t GltfMeshDesc::estimated_bytes() const {
  std::error_code error;
  const uint64_t file_bytes = std::filesystem::file_size(file, error);
  if (error) return 0;
  return file_bytes / kEstimatedFileBytesPerTriangle * kEstimatedBytesPerTriangle;
}

void GltfMeshDesc::declare_approximation(const std::string& object, const ObjectDesc& desc,
                                         std::vector<Approximation>& out) const {
  out.push_back({object_textures_name(object),
                 setting("filter", image_filter_names(), texture_filter),
                 setting("filter", image_filter_names(), kReferenceImageFilter),
                 texture_filter == kReferenceImageFilter, desc.material.empty(), false,
                 [object](SceneDesc& s) {
                   ObjectDesc& o = s.objects.at(object);
                   auto swapped = std::make_shared<GltfMeshDesc>(o.shape_as<GltfMeshDesc>());
                   swapped->texture_filter = kReferenceImageFilter;
                   o.shape = std::move(swapped);
                 }});
}

}  // namespace mapray
