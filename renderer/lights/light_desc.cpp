#include "renderer/lights/light_desc.h"

#include <algorithm>

#include "renderer/scene/approximation.h"
#include "renderer/scene/value_checks.h"
#include "shadows/shadow_factory.h"

namespace mapray {

namespace {

// A string or an array of strings, each the name of an object in the scene.
std::vector<std::string> read_object_list(TableReader& table, std::string_view key,
                                          const std::vector<std::string>& object_names) {
  const toml::node* node = table.get(key);
  if (!node) return {};
  std::vector<const toml::node*> items;
  if (const toml::array* array = node->as_array()) {
    for (const toml::node& item : *array) items.push_back(&item);
  } else {
    items.push_back(node);
  }
  if (items.empty()) table.fail(*node, "'" + std::string(key) + "' names no object");
  std::vector<std::string> names;
  for (const toml::node* item : items) {
    const std::string& name = table.as_string(*item, "'" + std::string(key) + "' entries");
    if (std::find(object_names.begin(), object_names.end(), name) == object_names.end())
      table.fail(*item,
                 "no object named '" + name + "' in [objects]" + did_you_mean(name, object_names));
    names.push_back(name);
  }
  return names;
}

// The light's `shadow` table. Every method's keys are read and checked whatever the method.
ShadowDesc read_shadow(TableReader& light, bool has_area,
                       const std::vector<std::string>& object_names) {
  ShadowDesc shadow;
  shadow.loc = light.loc();
  std::optional<TableReader> table = light.table("shadow");
  if (!table) return shadow;
  shadow.loc = table->loc();
  shadow.method = table->choice("method", shadow.method, shadow_method_names());
  // Every method's keys are read and checked whatever the method, so that a `--set` or a
  // sweep can switch methods on a scene written for another; a method ignores the others.
  shadow.resolution = static_cast<int>(
      table->integer("resolution", shadow.resolution, 16, kMaxShadowMapResolution));
  shadow.constant_bias = static_cast<float>(
      table->number("constant_bias", shadow.constant_bias, Range::closed(0, kMaxCoordinate)));
  shadow.slope_bias =
      static_cast<float>(table->number("slope_bias", shadow.slope_bias, Range::closed(0, 1000)));
  shadow.normal_offset = static_cast<float>(
      table->number("normal_offset", shadow.normal_offset, Range::closed(0, 1000)));
  shadow.filter = table->choice("filter", shadow.filter, shadow_filter_names());
  if (shadow.filter == ShadowFilter::kPcss && !has_area)
    table->fail(table->loc_of("filter"),
                "'filter' \"pcss\" sizes penumbrae by the light's area: it needs a rect light");
  shadow.pcf_size = static_cast<int>(table->integer("pcf_size", shadow.pcf_size, 1, 31));
  if (shadow.pcf_size % 2 == 0)
    table->fail(table->loc_of("pcf_size"),
                "'pcf_size' must be odd (a kernel centred on the texel), got " +
                    std::to_string(shadow.pcf_size));
  shadow.band = static_cast<float>(table->number("band", shadow.band, Range::closed(0, 100)));
  shadow.counting = table->choice("counting", shadow.counting, volume_counting_names());
  shadow.occluders = read_object_list(*table, "occluders", object_names);
  shadow.receivers = read_object_list(*table, "receivers", object_names);
  if (table->get("receiver")) {
    shadow.receiver = table->required_string("receiver");
    check_reference(*table, "receiver", shadow.receiver, object_names, "object");
  }
  if (const std::string missing = missing_shadow_keys(shadow); !missing.empty())
    table->fail(table->loc(), missing);
  table->finish();
  return shadow;
}

}  // namespace

void LightDesc::declare_approximation(std::vector<Approximation>&) const {}

std::unique_ptr<Light> LightDesc::make_with_samples(int) const {
  return make();
}

std::shared_ptr<const LightDesc> read_light(TableReader& table, const std::string& name,
                                            const std::vector<std::string>& object_names,
                                            const std::string& scene_dir) {
  const LightType* type = table.required_choice<const LightType*>("type", light_types());
  LightReading reading{table, scene_dir};
  std::shared_ptr<LightDesc> light = type->read(reading);
  light->name = name;
  light->loc = table.loc();
  light->shadow = read_shadow(table, light->has_area(), object_names);
  table.finish();
  return light;
}

}  // namespace mapray
