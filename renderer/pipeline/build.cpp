#include "renderer/pipeline/build.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include <glm/gtc/matrix_transform.hpp>

#include "renderer/core/closest_point.h"
#include "renderer/core/stopwatch.h"
#include "renderer/core/warnings.h"
#include "renderer/lights/light_desc.h"
#include "renderer/materials/diffuse_material.h"
#include "renderer/materials/material_desc.h"
#include "renderer/materials/mirror_material.h"
#include "renderer/pipeline/environment_capture.h"
#include "renderer/pipeline/lightmap_build.h"
#include "renderer/pipeline/texture_bake.h"
#include "renderer/scene/approximation.h"
#include "renderer/scene/toml_reader.h"
#include "renderer/scene/value_checks.h"
#include "renderer/shapes/displaced_mesh.h"
#include "renderer/shapes/embree_subdivision.h"
#include "renderer/shapes/mesh_shape.h"
#include "renderer/shapes/shape_desc.h"
#include "renderer/textures/texture_desc.h"
#include "shadows/shadow_factory.h"

namespace mapray {

namespace {

class Builder {
 public:
  Builder(const SceneDesc& desc, BuiltScene& out, int threads, MemoryLedger* ledger)
      : desc_(desc),
        out_(out),
        threads_(threads),
        ledger_(ledger),
        eye_from_world_(glm::lookAt(desc.camera.position, desc.camera.look_at, desc.camera.up)) {}

  void build_objects() {
    for (const auto& [name, object] : desc_.objects) build_object(object);
    for (auto& [name, texture] : baked_) bake(name, *texture);
    for (auto& [name, mirrors] : envmap_mirrors_) build_envmap(name, mirrors);
    if (!desc_.environment.map.empty())
      out_.environment = environment_map(desc_.environment.map, glm::vec3(0.0f));
  }

  // Every distance texture measured from an object, after the scene's BVH is counted (the
  // loader refuses them as displacement heights, which are read while objects are built).
  void measure_distances() {
    for (auto& [name, texture] : distances_) measure_from_object(name, *texture);
  }

  const std::map<std::string, std::vector<std::shared_ptr<const Shape>>>& object_shapes() const {
    return object_shapes_;
  }

 private:
  // Index of the built material, building it (and its texture) on first use.
  int material_index(const std::string& name) {
    auto found = material_indices_.find(name);
    if (found != material_indices_.end()) return found->second;
    MaterialContext context;
    context.texture = [this](const std::string& texture_name) { return texture(texture_name); };
    context.reads_map = [this](const std::string& map, std::shared_ptr<MirrorMaterial> mirror) {
      envmap_mirrors_[map].push_back(std::move(mirror));
    };
    std::shared_ptr<const Material> material = desc_.materials.at(name)->make(context);
    out_.materials.push_back(std::move(material));
    int index = static_cast<int>(out_.materials.size()) - 1;
    material_indices_[name] = index;
    return index;
  }

  std::shared_ptr<const Texture> texture(const std::string& name) {
    auto found = textures_.find(name);
    if (found != textures_.end()) return found->second;
    auto start = std::chrono::steady_clock::now();
    TextureContext context;
    context.named = [this](const std::string& fed) { return texture(fed); };
    context.eye_from_world = eye_from_world_;
    std::shared_ptr<Texture> texture = desc_.textures.at(name)->make(context);
    StructureStats& stats = out_.structures["texture." + name];
    stats.memory_bytes = texture->memory_bytes();
    stats.build_s = seconds_since(start);
    Figures& figures = out_.figures[texture_name(name)];
    figures.memory_bytes = stats.memory_bytes;
    figures.build_s = stats.build_s;
    textures_[name] = texture;
    if (auto grid = std::dynamic_pointer_cast<GridTexture>(texture)) {
      out_.grid_textures[name] = grid;
      if (grid->grid()) figures.grid = grid_figures(*grid->grid());  // a file's (texture_bake.h)
    }
    if (auto baked = std::dynamic_pointer_cast<BakedSolidTexture>(texture)) baked_[name] = baked;
    if (auto distance = std::dynamic_pointer_cast<DistanceTexture>(texture);
        distance && !desc_.textures.at(name)->measured_object().empty())
      distances_[name] = distance;
    return texture;
  }

  // A displacement's height: a baked texture's exact function (the surface must exist before
  // the band around it, and Embree's displacement runs after the bake), else the texture.
  std::shared_ptr<const Texture> height_texture(const std::string& name) {
    std::shared_ptr<const Texture> made = texture(name);
    if (auto baked = std::dynamic_pointer_cast<const BakedSolidTexture>(made))
      return baked->exact_texture();
    return made;
  }

  // The shapes whose scene material reads a baked texture: the surfaces its band must cover.
  void note_baked_users(const ObjectDesc& object, const std::shared_ptr<const Shape>& shape) {
    for (const std::string& name : desc_.materials.at(object.material)->textures())
      if (baked_.count(name)) baked_users_[name].push_back(shape);
  }

  void bake(const std::string& name, BakedSolidTexture& texture) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<const Shape*> users;
    for (const auto& shape : baked_users_[name]) users.push_back(shape.get());
    const SolidBakeDesc& desc = *desc_.textures.at(name)->bake();
    const GridFigures grid = bake_texture(name, desc, users, *out_.camera, texture, ledger_);
    Figures& figures = out_.figures[texture_name(name)];
    figures.build_s += seconds_since(start);
    figures.memory_bytes = texture.memory_bytes();
    figures.grid = grid;
    out_.structures["texture." + name].memory_bytes = texture.memory_bytes();
  }

  // The shapes whose mirrors read an environment map: a capture's default centre.
  void note_envmap_users(const ObjectDesc& object, const std::shared_ptr<const Shape>& shape) {
    const std::string map = desc_.materials.at(object.material)->reflection_map();
    if (!map.empty()) envmap_users_[map].push_back(shape);
  }

  // Map `name`, made once (mirrors and the background may share a file's).
  std::shared_ptr<const EnvironmentMap> environment_map(const std::string& name,
                                                        const glm::vec3& centre) {
    auto& made = out_.envmaps[name];
    if (made) return made;
    const auto start = std::chrono::steady_clock::now();
    made = make_environment_map(desc_, desc_.envmaps.at(name), centre, threads_);
    Figures& figures = out_.figures[envmap_name(name)];
    figures.build_s = seconds_since(start);
    figures.memory_bytes = made->memory_bytes();
    out_.structures["envmap." + name] = {made->memory_bytes(), figures.build_s};
    return made;
  }

  // The centre of the bounds of the shapes whose mirrors read map `name` (a capture's
  // default point; tessellates them).
  glm::vec3 users_centre(const std::string& name) {
    glm::vec3 lower(INFINITY), upper(-INFINITY);
    for (const auto& shape : envmap_users_[name]) {
      const std::shared_ptr<const TriangleMesh> mesh = shape->triangles();
      for (const glm::vec3& p : mesh->positions) {
        lower = glm::min(lower, p);
        upper = glm::max(upper, p);
      }
    }
    return lower.x <= upper.x ? 0.5f * (lower + upper) : glm::vec3(0.0f);
  }

  void build_envmap(const std::string& name,
                    const std::vector<std::shared_ptr<MirrorMaterial>>& mirrors) {
    const EnvmapDesc& desc = desc_.envmaps.at(name);
    // Only a capture without a position needs its mirrors' centre.
    const bool needs_centre = desc.file.empty() && !desc.position;
    const std::shared_ptr<const EnvironmentMap> map =
        environment_map(name, needs_centre ? users_centre(name) : glm::vec3(0.0f));
    for (const auto& mirror : mirrors) mirror->set_environment(map);
  }

  unsigned add_shape(std::shared_ptr<const Shape> shape, int material) {
    const unsigned id = shape->add_to(*out_.scene);
    if (out_.shapes.size() <= id) out_.shapes.resize(id + 1);
    out_.shapes[id] = std::move(shape);
    if (out_.geometry_material.size() <= id) out_.geometry_material.resize(id + 1);
    out_.geometry_material[id] = material;
    return id;
  }

  // Receives one object's shapes: each with the object's material, or its file's own.
  class ObjectSink final : public ShapeSink {
   public:
    ObjectSink(Builder& builder, const ObjectDesc& object) : builder_(builder), object_(object) {}
    void add(std::shared_ptr<const Shape> shape) override {
      const std::shared_ptr<const Shape> seen =
          place(std::move(shape), builder_.material_index(object_.material));
      builder_.note_baked_users(object_, seen);
      builder_.note_envmap_users(object_, seen);
    }
    void add_with_file_material(std::shared_ptr<const Shape> shape,
                                const FileMaterial& material) override {
      place(std::move(shape), builder_.file_material(object_, material));
    }

   private:
    // The shape as placed (displaced, if its object is).
    std::shared_ptr<const Shape> place(std::shared_ptr<const Shape> shape, int material) {
      DisplacedShapes shapes = builder_.displaced(object_, std::move(shape));
      const std::shared_ptr<const Shape> seen = shapes.seen;
      const unsigned id = builder_.add_object_shape(object_, std::move(shapes.seen), material);
      if (!shapes.shadow_caster) return seen;
      // The camera sees the displaced surface, shadow rays the undisplaced one.
      builder_.out_.scene->set_visibility(id, EmbreeScene::Visibility::kCameraOnly);
      const unsigned caster = builder_.add_shape(std::move(shapes.shadow_caster), material);
      builder_.out_.scene->set_visibility(caster, EmbreeScene::Visibility::kShadowOnly);
      return seen;
    }

    Builder& builder_;
    const ObjectDesc& object_;
  };

  struct DisplacedShapes {
    std::shared_ptr<const Shape> seen;
    std::shared_ptr<const Shape> shadow_caster;  // with ObjectDesc::undisplaced_shadows
  };

  // The shape as its object's displacement map moves it (the shape itself without one), and
  // its undisplaced surface where that casts the shadows.
  DisplacedShapes displaced(const ObjectDesc& object, std::shared_ptr<const Shape> shape) {
    const DisplacementDesc& desc = object.displacement;
    if (desc.texture.empty()) return {std::move(shape), nullptr};
    // A bump map's reference displaces its objects: say so, since the scene has no such key.
    const std::string what = "object '" + object.name + "': " +
                             (desc.from_bump ? "the reference of its material's bump map: " : "");
    const std::shared_ptr<const TriangleMesh> cage = shape->uv_cage();
    if (!cage) {
      throw SceneError(desc.loc, what + "a " + std::string(object.type->name) +
                                     " has no surface with uv to displace");
    }
    if (desc.method == DisplacementMethod::kEmbreeSubdiv && !desc.sub_pixel)
      return {embree_subdivided(object, *shape, *cage, what), nullptr};
    DisplacementMap map = displacement_map(object, *cage);
    map.object_from_world = shape->object_from_world();
    DisplacedMesh result;
    try {
      result = displace(*cage, map, out_.camera.get());
    } catch (const DisplacementError& e) {
      throw SceneError(desc.loc, what + e.what());
    } catch (const std::invalid_argument& e) {
      throw SceneError(desc.loc, what + e.what());
    }
    for (const glm::vec3& p : result.mesh.positions) {
      if (glm::all(glm::lessThanEqual(glm::abs(p), glm::vec3(float(kMaxCoordinate))))) continue;
      throw SceneError(desc.loc, what + "the displaced surface reaches " + format_vec3(p) +
                                     ", beyond the coordinate limit " +
                                     exact_decimal(kMaxCoordinate) + ": lower 'scale'");
    }
    record_displaced(object, map, result, what);
    DisplacedShapes out{std::make_shared<const MeshShape>(object.name, shape->world_from_object(),
                                                          std::move(result.mesh)),
                        nullptr};
    if (object.undisplaced_shadows) {
      out.shadow_caster = std::make_shared<const MeshShape>(object.name, shape->world_from_object(),
                                                            std::move(result.undisplaced));
    }
    return out;
  }

  // The displacement an object's keys ask for; its reference's (sub_pixel): adaptive, edges
  // below a quarter pixel, coarsened to fit the triangle cap.
  DisplacementMap displacement_map(const ObjectDesc& object, const TriangleMesh& cage) {
    const DisplacementDesc& desc = object.displacement;
    const SubdivisionScheme scheme = desc.scheme.value_or(default_scheme(object, cage));
    DisplacementMap map{height_texture(desc.texture), desc.scale, desc.level, scheme,
                        desc.crease_angle};
    map.max_edge_pixels = desc.sub_pixel ? kSubPixelEdge : desc.max_edge_pixels;
    map.flat_stretch = desc.sub_pixel ? 1.0f : desc.flat_stretch;
    if (desc.sub_pixel) {
      map.max_triangles = kMaxSubPixelTriangles;
      map.coarsen_to_fit = true;
    }
    if (!desc.bump_texture.empty()) {
      map.bump_height = height_texture(desc.bump_texture);
      map.bump_scale = desc.bump_scale;
    }
    map.keep_undisplaced = object.undisplaced_shadows;
    map.pair_quads = object.shape->pairs_quads() && scheme == SubdivisionScheme::kCatmullClark;
    return map;
  }

  // Catmull-Clark for a cage with quads (a glTF mesh whose triangles pair up), else Loop.
  static SubdivisionScheme default_scheme(const ObjectDesc& object, const TriangleMesh& cage) {
    const bool quads = object.shape->pairs_quads() && pairs_into_quads(cage);
    return quads ? SubdivisionScheme::kCatmullClark : SubdivisionScheme::kLoop;
  }

  // A displaced object's figures and warnings: a reference coarsened by its cap, folds.
  void record_displaced(const ObjectDesc& object, const DisplacementMap& map,
                        const DisplacedMesh& result, const std::string& what) {
    Figures& figures = out_.figures[displacement_name(object.name)];
    std::vector<std::string> warnings;
    if (map.coarsen_to_fit && result.max_edge_pixels > map.max_edge_pixels) {
      const double met = std::round(double(result.max_edge_pixels) * 1000.0) / 1000.0;
      warnings.push_back("the reference is refined to edges of at most " + exact_decimal(met) +
                         " pixels, not " + exact_decimal(map.max_edge_pixels) +
                         ": finer would pass " + std::to_string(map.max_triangles) + " triangles");
    }
    if (result.folded_triangles > 0) {
      warnings.push_back(
          std::to_string(result.folded_triangles) + " of " +
          std::to_string(result.mesh.triangles.size()) +
          " displaced triangles fold over (the surface intersects itself): the height is large "
          "against the surface's curvature or detail");
    }
    for (const std::string& warning : warnings) {
      report_warning(what + warning);
      figures.warnings.push_back(warning);
    }
    figures.build_s += result.refine_s + result.displace_s;
    figures.memory_bytes += result.mesh.memory_bytes() + result.undisplaced.memory_bytes();
    const size_t triangles = result.mesh.triangles.size();
    figures.extra_primitives += triangles > result.cage_faces ? triangles - result.cage_faces : 0;
    RefinementFigures& refinement =
        figures.refinement ? *figures.refinement : figures.refinement.emplace();
    refinement.triangles += triangles;
    refinement.refine_s += result.refine_s;
    refinement.displace_s += result.displace_s;
    refinement.vertex_bytes += result.mesh.memory_bytes();
  }

  // The peer of OpenSubdiv refinement: Embree's own subdivision surface over the same cage.
  std::shared_ptr<const Shape> embree_subdivided(const ObjectDesc& object, const Shape& shape,
                                                 const TriangleMesh& cage,
                                                 const std::string& what) {
    const DisplacementDesc& desc = object.displacement;
    auto start = std::chrono::steady_clock::now();
    PolygonMesh welded;
    try {
      welded = welded_cage(cage, desc.crease_angle, object.shape->pairs_quads());
    } catch (const DisplacementError& e) {
      throw SceneError(desc.loc, what + e.what());
    }
    std::vector<float> levels = desc.max_edge_pixels > 0.0f
                                    ? screen_edge_levels(welded, *out_.camera, desc.max_edge_pixels)
                                    : uniform_edge_levels(welded, desc.level);
    const double triangles = estimated_triangles(welded, levels);
    if (triangles > double(kMaxDisplacedTriangles)) {
      throw SceneError(desc.loc, what + "Embree would make about " +
                                     std::to_string(static_cast<uint64_t>(triangles)) +
                                     " triangles, more than " +
                                     std::to_string(kMaxDisplacedTriangles) +
                                     ": lower 'level' or raise 'max_edge_pixels'");
    }
    EmbreeDisplacement displacement{height_texture(desc.texture), desc.scale, nullptr, 0.0f};
    if (!desc.bump_texture.empty()) {
      displacement.bump_height = height_texture(desc.bump_texture);
      displacement.bump_scale = desc.bump_scale;
    }
    auto result = std::make_shared<const EmbreeSubdivisionShape>(
        object.name, shape.world_from_object(), std::move(welded), std::move(levels),
        std::move(displacement));
    Figures& figures = out_.figures[displacement_name(object.name)];
    figures.build_s += seconds_since(start);  // Embree tessellates within the BVH build
    figures.memory_bytes += result->memory_bytes();
    figures.extra_primitives += static_cast<size_t>(triangles);
    RefinementFigures& refinement =
        figures.refinement ? *figures.refinement : figures.refinement.emplace();
    refinement.triangles += static_cast<uint64_t>(triangles);
    refinement.vertex_bytes += result->memory_bytes();
    return result;
  }

  // The object's closest points, once every object's shapes exist: an analytic sphere's own,
  // else a query over its triangles (a tessellated shape's facets), whose bytes are its
  // triangles and Embree's copy and BVH.
  void measure_from_object(const std::string& name, DistanceTexture& texture) {
    const auto start = std::chrono::steady_clock::now();
    FileLoc object_loc;
    const std::string object = desc_.textures.at(name)->measured_object(&object_loc);
    const auto& shapes = object_shapes_[object];
    if (shapes.size() == 1) {
      if (std::shared_ptr<const ClosestSurface> exact = shapes[0]->exact_surface()) {
        texture.set_object(std::move(exact));
        out_.figures[texture_name(name)].build_s += seconds_since(start);
        return;
      }
    }
    auto mesh = std::make_shared<TriangleMesh>();
    for (const auto& shape : shapes) {
      if (!std::isfinite(shape->tessellation_error())) {
        report_warning("texture '" + name + "': object '" + object +
                       "' is measured from its control cage, not its limit surface");
      }
      const std::shared_ptr<const TriangleMesh> part = shape->triangles();
      const auto base = static_cast<unsigned>(mesh->positions.size());
      mesh->positions.insert(mesh->positions.end(), part->positions.begin(), part->positions.end());
      for (const glm::uvec3& t : part->triangles) mesh->triangles.push_back(t + base);
    }
    if (mesh->triangles.empty()) {
      throw SceneError(object_loc,
                       "texture '" + name + "': object '" + object + "' has no surface");
    }
    const int64_t embree_before = out_.device->allocated_bytes();
    texture.set_object(std::make_shared<ClosestPoint>(*out_.device, std::move(mesh)));
    const int64_t embree = std::max<int64_t>(0, out_.device->allocated_bytes() - embree_before);
    const size_t bytes = texture.memory_bytes() + size_t(embree);
    out_.structures["texture." + name].memory_bytes = bytes;
    Figures& figures = out_.figures[texture_name(name)];
    figures.memory_bytes = bytes;
    figures.build_s += seconds_since(start);
  }

  unsigned add_object_shape(const ObjectDesc& object, std::shared_ptr<const Shape> shape,
                            int material) {
    object_shapes_[object.name].push_back(shape);
    // Shapes that hold vertex arrays (meshes) are listed with them.
    if (!shape->tessellated())
      out_.structures["mesh." + object.name].memory_bytes += shape->memory_bytes();
    return add_shape(std::move(shape), material);
  }

  // A file's own material (a glTF base colour and normal map), its textures counted once
  // however many primitives share them.
  int file_material(const ObjectDesc& object, const FileMaterial& material) {
    for (const Texture* texture :
         {material.base_color_texture.get(), material.normal_texture.get()}) {
      if (!texture || !counted_textures_.insert(texture).second) continue;
      out_.structures["texture." + object.name].memory_bytes += texture->memory_bytes();
      out_.figures[object_textures_name(object.name)].memory_bytes += texture->memory_bytes();
    }
    out_.materials.push_back(std::make_shared<DiffuseMaterial>(
        material.base_color_factor, material.base_color_texture, BumpMap{},
        NormalMap{material.normal_texture, material.normal_scale}));
    return static_cast<int>(out_.materials.size()) - 1;
  }

  void build_object(const ObjectDesc& object) {
    auto start = std::chrono::steady_clock::now();
    ObjectSink sink(*this, object);
    object.shape->build(object, sink);
    auto mesh = out_.structures.find("mesh." + object.name);
    if (mesh != out_.structures.end()) mesh->second.build_s = seconds_since(start);
  }

  const SceneDesc& desc_;
  BuiltScene& out_;
  std::map<std::string, int> material_indices_;
  std::map<std::string, std::shared_ptr<const Texture>> textures_;
  std::set<const Texture*> counted_textures_;
  std::map<std::string, std::shared_ptr<BakedSolidTexture>> baked_;
  std::map<std::string, std::vector<std::shared_ptr<const Shape>>> baked_users_;
  int threads_;
  MemoryLedger* ledger_;  // null: no budget
  glm::mat4 eye_from_world_;  // the camera's view, a texgen's eye space
  std::map<std::string, std::vector<std::shared_ptr<MirrorMaterial>>> envmap_mirrors_;
  std::map<std::string, std::vector<std::shared_ptr<const Shape>>> envmap_users_;
  std::map<std::string, std::shared_ptr<DistanceTexture>> distances_;  // from an object
  std::map<std::string, std::vector<std::shared_ptr<const Shape>>> object_shapes_;
};

// Each displaced object's share of the scene's Embree bytes, by its share of the primitives
// (RefinementFigures::bvh_bytes).
void share_bvh_bytes(BuiltScene& built) {
  const double primitives = double(built.scene->primitive_count());
  if (!(primitives > 0.0)) return;
  for (auto& [name, figures] : built.figures) {
    if (!figures.refinement) continue;
    RefinementFigures& r = *figures.refinement;
    const double share = std::min(1.0, double(r.triangles) / primitives);
    r.bvh_bytes = static_cast<uint64_t>(share * double(built.scene->memory_bytes()));
  }
}

}  // namespace

Camera make_camera(const CameraDesc& desc, int width, int height) {
  CameraFrame frame = CameraFrame::look_at(desc.position, desc.look_at, desc.up);
  if (desc.type == CameraType::kPerspective)
    return Camera(Camera::Projection::kPerspective, frame, desc.fov_deg, width, height);
  return Camera(Camera::Projection::kOrthographic, frame, desc.height, width, height);
}

std::unique_ptr<BuiltScene> build_scene(const SceneDesc& desc, int threads,
                                        LightMapHistory* history, MemoryLedger* ledger) {
  auto start = std::chrono::steady_clock::now();
  auto out = std::make_unique<BuiltScene>();
  out->render = desc.render;
  if (desc.environment.color) out->render.background = *desc.environment.color;
  out->mirror_channel = has_mirror_channel(desc);
  out->device = std::make_unique<EmbreeDevice>(threads);
  out->scene = std::make_unique<EmbreeScene>(*out->device);
  // A displaced closed surface must show no see-through pixel, even where camera rays lie in
  // the plane of its refined edges (a sphere's meridians, a box's diagonals, seen head on).
  if (std::any_of(desc.objects.begin(), desc.objects.end(),
                  [](const auto& o) { return !o.second.displacement.texture.empty(); }))
    out->scene->set_watertight();
  out->build_times.device_s = seconds_since(start);
  auto shapes_start = std::chrono::steady_clock::now();
  out->camera =
      std::make_unique<Camera>(make_camera(desc.camera, desc.render.width, desc.render.height));
  Builder builder(desc, *out, threads, ledger);
  builder.build_objects();
  out->build_times.shapes_s = seconds_since(shapes_start);
  out->scene->commit();
  out->build_times.bvh_s = out->scene->build_s();
  auto shadows_start = std::chrono::steady_clock::now();
  out->structures["bvh"].memory_bytes = out->scene->memory_bytes();
  out->structures["bvh"].build_s = out->scene->build_s();
  share_bvh_bytes(*out);
  // After the scene's BVH is counted, so that their own Embree bytes are theirs.
  builder.measure_distances();

  for (const auto& [name, light_desc] : desc.lights) {
    auto light_start = std::chrono::steady_clock::now();
    std::unique_ptr<Light> light = light_desc->make();
    if (light_desc->projects_slide()) {  // its slide, read and mip-mapped
      Figures& slide = out->figures[light_slide_name(name)];
      slide.build_s = seconds_since(light_start);
      slide.memory_bytes = light->memory_bytes();
      out->structures["slide." + name] = {slide.memory_bytes, slide.build_s};
    }
    auto technique_start = std::chrono::steady_clock::now();
    std::unique_ptr<ShadowTechnique> technique = make_shadow_technique(light_desc->shadow);
    ShadowBuildContext context{*out->device,
                               *out->scene,
                               out->shapes,
                               light->shadow_light(),
                               out->scene->bounds_lower(),
                               out->scene->bounds_upper()};
    try {
      technique->build(context);
    } catch (const ShadowSetupError& e) {
      throw SceneError(light_desc->shadow.loc, "light '" + name + "': " + e.what());
    }
    TechniqueStats stats = technique->stats();
    for (const std::string& warning : stats.warnings)
      report_warning("light '" + name + "': " + warning);
    // Exact rays build nothing; list only techniques that hold something.
    const double build_s = seconds_since(technique_start);
    if (stats.memory_bytes > 0 || !technique->is_reference())
      out->structures["shadow." + name] = {stats.memory_bytes, build_s};
    Figures figures;
    figures.build_s = build_s;
    figures.memory_bytes = stats.memory_bytes;
    figures.extra_primitives = stats.extra_primitives;
    figures.light_view_rays = stats.light_view_rays;
    figures.warnings = stats.warnings;
    out->figures[light_shadow_name(name)] = std::move(figures);
    light->set_shadow(std::move(technique));
    out->lights.push_back(std::move(light));
  }
  out->build_times.shadows_s = seconds_since(shadows_start);
  auto lightmaps_start = std::chrono::steady_clock::now();
  build_lightmaps(desc, builder.object_shapes(), threads, *out, history, ledger);
  out->build_times.lightmaps_s = seconds_since(lightmaps_start);
  out->build_s = seconds_since(start);
  return out;
}

}  // namespace mapray
