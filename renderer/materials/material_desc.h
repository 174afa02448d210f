// A material type as the scene file sees it: its keys (a MaterialDesc, read by the type's
// reader), how it makes its Material, the approximation it declares and what it reads of the
// scene (textures, an environment map). Each type keeps them beside its Material, in its own
// file pair (diffuse_material.h, mirror_material.h); material_types.cpp lists the types, one
// line each. Nothing outside those files asks which type a material is.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/core/errors.h"
#include "renderer/core/named_values.h"
#include "renderer/materials/material.h"
#include "renderer/scene/family_tables.h"
#include "renderer/textures/texture_desc.h"

namespace mapray {

class MirrorMaterial;
class TableReader;
struct Approximation;
struct SceneDesc;

// What a material needs from the scene builder.
struct MaterialContext {
  // The scene's texture `name`, made once.
  std::function<std::shared_ptr<const Texture>(const std::string&)> texture;
  // A mirror whose reflections read environment map `map`, set once its map is made.
  std::function<void(const std::string& map, std::shared_ptr<MirrorMaterial>)> reads_map;
};

// One [materials.NAME] table, as its type's reader found it. Immutable once read: the
// reference and the captures replace a material's record with another.
class MaterialDesc {
 public:
  virtual ~MaterialDesc() = default;

  std::string name;  // NAME
  FileLoc loc;       // the table

  virtual std::shared_ptr<const Material> make(const MaterialContext& context) const = 0;
  // Adds its approximation (a bump) to `out`, or nothing.
  virtual void declare_approximation(const SceneDesc& scene,
                                     std::vector<Approximation>& out) const;
  // The scene textures it reads (its albedo, its bump height).
  virtual std::vector<std::string> textures() const { return {}; }
  // The environment map its reflections are looked up in instead of traced, or empty.
  virtual std::string reflection_map() const { return {}; }
  // The same material with its reflections traced, or null when it has none to trace or
  // traces them already.
  virtual std::shared_ptr<const MaterialDesc> with_traced_reflections() const { return nullptr; }
  // Checks, once read, what it says of the textures. Throws SceneError.
  virtual void check_textures(const TextureTable& textures) const;
};

// What a type's reader gets: the material's table (it reads its own keys; the table's finish()
// then rejects the rest) and the names its keys may refer to.
struct MaterialReading {
  TableReader& table;
  const std::vector<std::string>& texture_names;
  const std::vector<std::string>& envmap_names;
};

struct MaterialType {
  std::string_view name;  // the scene's `type = "..."`
  std::shared_ptr<MaterialDesc> (*read)(MaterialReading& reading) = nullptr;
};

// Every type, by scene name.
const NamedValues<const MaterialType*>& material_types();

// Reads one [materials.NAME] table by its type's reader. Throws SceneError.
std::shared_ptr<const MaterialDesc> read_material(TableReader& table, const std::string& name,
                                                  const std::vector<std::string>& texture_names,
                                                  const std::vector<std::string>& envmap_names);

// The names of the objects whose materials read environment map `name` (method "envmap").
std::vector<std::string> envmap_users(const SceneDesc& scene, const std::string& name);

}  // namespace mapray
