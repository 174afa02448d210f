// A light type as the scene file sees it: its keys (a LightDesc, read by the type's reader), how
// it makes its Light, the approximation it declares besides its shadow's and what it loads
// from files. Each type keeps them beside its Light, in its own file pair (point_light.h,
// spot_light.h, directional_light.h, rect_light.h, projector_light.h); light_types.cpp lists
// the types, one line each. Every light has a `shadow` table (ShadowDesc), read alike for all.
// Nothing outside those files asks which type a light is.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/core/errors.h"
#include "renderer/core/named_values.h"
#include "renderer/lights/light.h"
#include "renderer/scene/family_tables.h"
#include "shadows/shadow_settings.h"

namespace mapray {

class TableReader;
struct Approximation;

// The technique's settings (shadows/shadow_settings.h) and where the scene wrote them.
struct ShadowDesc : ShadowSettings {
  FileLoc loc;
};

// One [lights.NAME] table, as its type's reader found it. Immutable once read: the reference
// replaces a light's record with a changed copy (clone()).
class LightDesc {
 public:
  virtual ~LightDesc() = default;

  std::string name;  // NAME
  FileLoc loc;       // the table
  ShadowDesc shadow;

  // The light, without its shadow technique (build.cpp adds it). Throws SceneError for a
  // file it cannot read.
  virtual std::unique_ptr<Light> make() const = 0;
  virtual std::shared_ptr<LightDesc> clone() const = 0;
  // Adds its approximations besides its shadow method's (a projector's slide filter).
  virtual void declare_approximation(std::vector<Approximation>& out) const;
  // What it will load from files, from their headers; none when it reads no file. Throws
  // SceneError for a file it cannot read.
  virtual std::optional<uint64_t> file_bytes() const { return std::nullopt; }

  // It projects an image filtered per pixel (a projector): its shadow method counts a
  // projector's figures, and no light map can hold it.
  virtual bool projects_slide() const { return false; }
  // Its shadow map looks every way (a point light's cube).
  virtual bool omnidirectional() const { return false; }
  // It has an area, which PCSS sizes penumbrae by.
  virtual bool has_area() const { return false; }
  // The light with `samples` shadow rays per shading point instead of its own (an area
  // light's strata; a light sampled once ignores it).
  virtual std::unique_ptr<Light> make_with_samples(int samples) const;
};

// What a type's reader gets: the light's table (it reads its own keys; the shadow table and
// finish() follow) and the folder its files resolve against.
struct LightReading {
  TableReader& table;
  const std::string& scene_dir;
};

struct LightType {
  std::string_view name;  // the scene's `type = "..."`
  std::shared_ptr<LightDesc> (*read)(LightReading& reading) = nullptr;
};

// Every type, by scene name.
const NamedValues<const LightType*>& light_types();

// Reads one [lights.NAME] table by its type's reader, then its shadow table; shadow settings
// that name objects (occluders, receivers) must name some of object_names. Throws SceneError.
std::shared_ptr<const LightDesc> read_light(TableReader& table, const std::string& name,
                                            const std::vector<std::string>& object_names,
                                            const std::string& scene_dir);

}  // namespace mapray
