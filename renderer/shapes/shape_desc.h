// A shape type as the scene file sees it: its keys (a ShapeDesc, read by the type's reader)
// and how it builds its Shapes. Each type keeps all three in its own file pair (plane.h,
// box.h, sphere.h, cylinder.h, gltf_mesh.h); shape_types.cpp lists the types, one line each.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/core/named_values.h"
#include "renderer/core/shape.h"

namespace mapray {

class Texture;
class TableReader;
struct Approximation;
struct ObjectDesc;
struct TransformDesc;

// A glTF file's own material, as far as mapray reads it.
struct FileMaterial {
  glm::vec3 base_color_factor{1.0f};
  std::shared_ptr<const Texture> base_color_texture;  // null: none
  std::shared_ptr<const Texture> normal_texture;      // linear; null: none
  float normal_scale = 1.0f;
};

// Where a built object's shapes go (the scene builder): with the object's material, or, for a
// glTF mesh without one, with its file's own.
class ShapeSink {
 public:
  virtual ~ShapeSink() = default;
  virtual void add(std::shared_ptr<const Shape> shape) = 0;
  virtual void add_with_file_material(std::shared_ptr<const Shape> shape,
                                      const FileMaterial& material) = 0;
};

// One object's shape keys, as its type's reader found them. Immutable once read.
class ShapeDesc {
 public:
  virtual ~ShapeDesc() = default;
  // Adds the object's shapes, in world space, to `sink`. Throws SceneError for assets that
  // turn out unreadable.
  virtual void build(const ObjectDesc& object, ShapeSink& sink) const = 0;
  // What its built shapes will hold (vertices, indices and their share of the BVH), estimated
  // before building for the memory budget; 0 for shapes that hold next to nothing.
  virtual uint64_t estimated_bytes() const { return 0; }
  // The triangles of its displacement cage (Shape::uv_cage), estimated likewise.
  virtual uint64_t estimated_cage_triangles() const;
  // Whether its cage's triangles pair up into the quads it was made of (a glTF mesh exported
  // from quads), so that a displacement may refine it as Catmull-Clark quads.
  virtual bool pairs_quads() const { return false; }
  // Approximations of its own beyond the object's (a glTF mesh's textures), for object
  // `object` of the scene (approximations.h lists them).
  virtual void declare_approximation(const std::string& object, const ObjectDesc& desc,
                                     std::vector<Approximation>& out) const {
    (void)object;
    (void)desc;
    (void)out;
  }
};

// What a type's reader gets: the object's table (it reads its own keys; the table's finish()
// then rejects the rest), the object's transform, and the folder assets resolve against.
struct ShapeReading {
  TableReader& table;
  const TransformDesc& transform;
  const std::string& scene_dir;
};

struct ShapeType {
  std::string_view name;  // the scene's `type = "..."`
  // The transform's scale must be one number, so that a round shape stays round.
  bool uniform_scale = false;
  // `material` may be omitted: the file brings its own (glTF meshes).
  bool own_materials = false;
  std::shared_ptr<const ShapeDesc> (*read)(ShapeReading& reading) = nullptr;
};

// Every type, by scene name (the factory).
const NamedValues<const ShapeType*>& shape_types();

}  // namespace mapray
