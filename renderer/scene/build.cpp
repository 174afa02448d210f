#include "renderer/scene/build.h"

#include <chrono>

#include "renderer/scene/gltf_loader.h"
#include "renderer/scene/primitives.h"
#include "renderer/scene/texture_factory.h"
#include "shadows/shadow_factory.h"

namespace mapray {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class Builder {
 public:
  Builder(const SceneDesc& desc, BuiltScene& out) : desc_(desc), out_(out) {}

  void build_objects() {
    for (const auto& [name, object] : desc_.objects) build_object(object);
  }

 private:
  // Index of the built material, building it (and its texture) on first use.
  int material_index(const std::string& name) {
    auto found = material_indices_.find(name);
    if (found != material_indices_.end()) return found->second;
    const MaterialDesc& desc = desc_.materials.at(name);
    SurfaceMaterial material;
    material.type = desc.type;
    material.reflectance = desc.reflectance;
    material.albedo = desc.albedo.value;
    if (!desc.albedo.texture.empty()) {
      material.albedo = glm::vec3(1.0f);
      material.albedo_texture = texture(desc.albedo.texture);
    }
    out_.materials.push_back(material);
    int index = static_cast<int>(out_.materials.size()) - 1;
    material_indices_[name] = index;
    return index;
  }

  std::shared_ptr<const Texture> texture(const std::string& name) {
    auto found = textures_.find(name);
    if (found != textures_.end()) return found->second;
    auto start = std::chrono::steady_clock::now();
    std::shared_ptr<const Texture> texture = make_texture(desc_.textures.at(name));
    out_.structures["texture." + name] = {texture->memory_bytes(), seconds_since(start)};
    textures_[name] = texture;
    return texture;
  }

  void add_mesh(const std::string& key, TriangleMesh mesh, const glm::mat4& world_from_object,
                int material) {
    mesh.transform(world_from_object);
    auto shared = std::make_shared<const TriangleMesh>(std::move(mesh));
    out_.structures[key].memory_bytes += shared->memory_bytes();
    out_.scene->add_triangles(*shared);
    Surface surface;
    surface.kind = Surface::Kind::kTriangles;
    surface.mesh = shared;
    surface.material = material;
    out_.surfaces.push_back(surface);
  }

  void build_object(const ObjectDesc& object) {
    glm::mat4 world_from_object = object.transform.world_from_object();
    const std::string key = "mesh." + object.name;
    auto start = std::chrono::steady_clock::now();
    switch (object.type) {
      case ObjectType::kPlane:
        add_mesh(key, make_plane(object.size, object.subdivisions), world_from_object,
                 material_index(object.material));
        break;
      case ObjectType::kBox:
        add_mesh(key, make_box(object.box_size, object.subdivisions), world_from_object,
                 material_index(object.material));
        break;
      case ObjectType::kSphere: {
        // The loader guarantees a uniform scale, so the sphere stays a sphere.
        Surface surface;
        surface.kind = Surface::Kind::kSphere;
        surface.center = glm::vec3(world_from_object * glm::vec4(0, 0, 0, 1));
        surface.radius = object.radius * std::abs(object.transform.scale.x);
        surface.material = material_index(object.material);
        out_.scene->add_sphere(surface.center, surface.radius);
        out_.surfaces.push_back(surface);
        break;
      }
      case ObjectType::kMesh: {
        std::vector<GltfPrimitive> primitives = load_gltf(object.file, object.file_loc);
        for (GltfPrimitive& primitive : primitives) {
          int material;
          if (!object.material.empty()) {
            material = material_index(object.material);
          } else {
            SurfaceMaterial own;
            own.albedo = primitive.base_color_factor;
            own.albedo_texture = primitive.base_color_texture;
            if (own.albedo_texture)
              out_.structures["texture." + object.name].memory_bytes +=
                  own.albedo_texture->memory_bytes();
            out_.materials.push_back(own);
            material = static_cast<int>(out_.materials.size()) - 1;
          }
          add_mesh(key, std::move(primitive.mesh), world_from_object, material);
        }
        break;
      }
    }
    if (object.type != ObjectType::kSphere) out_.structures[key].build_s = seconds_since(start);
  }

  const SceneDesc& desc_;
  BuiltScene& out_;
  std::map<std::string, int> material_indices_;
  std::map<std::string, std::shared_ptr<const Texture>> textures_;
};

}  // namespace

Camera make_camera(const CameraDesc& desc, int width, int height) {
  CameraFrame frame = CameraFrame::look_at(desc.position, desc.look_at, desc.up);
  if (desc.type == CameraType::kPerspective)
    return Camera(Camera::Projection::kPerspective, frame, desc.fov_deg, width, height);
  return Camera(Camera::Projection::kOrthographic, frame, desc.height, width, height);
}

std::unique_ptr<BuiltScene> build_scene(const SceneDesc& desc, int threads) {
  auto start = std::chrono::steady_clock::now();
  auto out = std::make_unique<BuiltScene>();
  out->render = desc.render;
  out->device = std::make_unique<EmbreeDevice>(threads);
  out->scene = std::make_unique<EmbreeScene>(*out->device);
  out->camera =
      std::make_unique<Camera>(make_camera(desc.camera, desc.render.width, desc.render.height));
  Builder(desc, *out).build_objects();
  out->scene->commit();
  out->structures["bvh"] = {out->scene->memory_bytes(), out->scene->build_s()};

  for (const auto& [name, light_desc] : desc.lights) {
    auto light = std::make_unique<Light>(light_desc);
    auto technique_start = std::chrono::steady_clock::now();
    std::unique_ptr<ShadowTechnique> technique = make_shadow_technique(light_desc.shadow.method);
    if (!technique)
      throw SceneError(light_desc.shadow.loc,
                       "unknown shadow method '" + light_desc.shadow.method + "'");
    ShadowBuildContext context{*out->scene, light->shadow_light(), out->scene->bounds_lower(),
                               out->scene->bounds_upper()};
    technique->build(context);
    TechniqueStats stats = technique->stats();
    // Exact rays build nothing; list only techniques that hold something.
    if (stats.memory_bytes > 0 || !technique->is_reference())
      out->structures["shadow." + name] = {stats.memory_bytes, seconds_since(technique_start)};
    light->set_shadow(std::move(technique));
    out->lights.push_back(std::move(light));
  }
  out->build_s = seconds_since(start);
  return out;
}

}  // namespace mapray
