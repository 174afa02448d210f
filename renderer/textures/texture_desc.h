// A texture type as the scene file sees it: its keys (a TextureDesc, read by the type's
// reader), how it makes its Texture, the approximation it declares (its setting, the
// reference's, how to_reference swaps it) and what it loads from files. Each type keeps all of
// them in its own file pair (image.h, checkerboard.h, ..., ramp.h); texture_types.cpp lists the
// types, one line per scene name. Nothing outside those files asks which type a texture is.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/core/errors.h"
#include "renderer/core/named_values.h"
#include "renderer/scene/family_tables.h"
#include "textures/solid/baked_solid.h"
#include "textures/texture.h"

namespace mapray {

class TableReader;
struct Approximation;

// What a texture that reads another texture or the camera needs from its scene.
struct TextureContext {
  // Another of the scene's textures, by name (the builder makes each once); a texgen's.
  std::function<std::shared_ptr<const Texture>(const std::string&)> named;
  glm::mat4 eye_from_world{1.0f};  // the camera's view: a texgen's eye space
};

// A solid texture stored in a narrow-band grid (textures/solid/baked_solid.h).
struct SolidBakeDesc {
  float voxel_size = 0.0f;  // in the texture's own units; 0: "auto", from the camera
  BakedSolidTexture::Sampling sampling = BakedSolidTexture::Sampling::kTrilinear;
  FileLoc loc;
};

// One [textures.NAME] table, as its type's reader found it. Immutable once read: to_reference
// replaces a texture's record with another.
class TextureDesc {
 public:
  virtual ~TextureDesc() = default;

  std::string name;  // NAME
  FileLoc loc;       // the table

  // Builds the texture, reading its files. Throws SceneError pointing into the scene file.
  virtual std::shared_ptr<Texture> make(const TextureContext& context) const = 0;
  // Adds its approximation (a filter, a bake) to `out`, or nothing when it is exact.
  // `in_use`: some object's material reads it.
  virtual void declare_approximation(bool in_use, std::vector<Approximation>& out) const;
  // What it will load from files, from their headers; none when it reads no file. Throws
  // SceneError for a file it cannot read.
  virtual std::optional<uint64_t> file_bytes() const { return std::nullopt; }

  // A colour looked up by uv (image, checkerboard, constant, ramp): what a texgen may feed.
  virtual bool is_uv_color() const { return false; }
  // For a height field (values in its amplitude's units, so no colour): what it is called in
  // messages ("sine"); else empty.
  virtual std::string_view height_field() const { return {}; }
  // The texture of the scene it reads (a texgen's), or empty.
  virtual std::string fed_texture() const { return {}; }
  // The object it measures a distance from (a distance texture's), or empty; `where` its key.
  virtual std::string measured_object(FileLoc* where = nullptr) const;
  // Its bake into a grid (a procedural solid's), or null.
  virtual const SolidBakeDesc* bake() const { return nullptr; }
  // Checks, once every texture is read, what it says of the others. Throws SceneError.
  virtual void check_textures(const TextureTable& textures) const;
};

// What a type's reader gets: the texture's table (it reads its own keys; the table's finish()
// then rejects the rest) and the folder its files resolve against.
struct TextureReading {
  TableReader& table;
  const std::string& scene_dir;
};

struct TextureType {
  std::string_view name;  // the scene's `type = "..."`
  std::shared_ptr<TextureDesc> (*read)(TextureReading& reading) = nullptr;
};

// Every type, by scene name.
const NamedValues<const TextureType*>& texture_types();

// Reads one [textures.NAME] table by its type's reader. Throws SceneError.
std::shared_ptr<const TextureDesc> read_texture(TableReader& table, const std::string& name,
                                                const std::string& scene_dir);

}  // namespace mapray
