#include "renderer/lights/light_reader.h"

#include <algorithm>

#include "renderer/scene/value_checks.h"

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
ShadowDesc read_shadow(TableReader& light, LightType light_type,
                       const std::vector<std::string>& object_names) {
  ShadowDesc shadow;
  shadow.loc = light.loc();
  std::optional<TableReader> table = light.table("shadow");
  if (!table) return shadow;
  shadow.loc = table->loc();
  shadow.method = table->choice("method", shadow.method, shadow_method_names());
  const ShadowMethod method = shadow.method;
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
  if (shadow.filter == ShadowFilter::kPcss && light_type != LightType::kRect)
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
    const std::string receiver = table->required_string("receiver");
    check_reference(*table, "receiver", receiver, object_names, "object");
    if (method == ShadowMethod::kPlanar) shadow.receivers = {receiver};
  }
  if (method == ShadowMethod::kPlanar) {
    if (!table->get("receiver"))
      table->fail(table->loc(), "planar shadows need 'receiver': the plane they fall on");
  }
  if (method == ShadowMethod::kProjective && shadow.occluders.empty())
    table->fail(table->loc(), "projective shadows need 'occluders': the objects in the image");
  table->finish();
  return shadow;
}

}  // namespace

LightDesc read_light(TableReader& r, const std::vector<std::string>& object_names,
                     const std::string& scene_dir) {
  LightDesc light;
  light.loc = r.loc();
  light.type = r.required_choice<LightType>("type", {{"point", LightType::kPoint},
                                                     {"spot", LightType::kSpot},
                                                     {"directional", LightType::kDirectional},
                                                     {"rect", LightType::kRect},
                                                     {"projector", LightType::kProjector}});
  const Range power = Range::at_least(0);
  switch (light.type) {
    case LightType::kPoint:
      light.position = r.vec3("position", light.position, coordinate_range());
      light.intensity = r.scalar_or_vec3("intensity", light.intensity, power);
      break;
    case LightType::kSpot:
      light.position = r.vec3("position", light.position, coordinate_range());
      light.look_at = r.vec3("look_at", light.look_at, coordinate_range());
      light.intensity = r.scalar_or_vec3("intensity", light.intensity, power);
      light.inner_angle_deg =
          static_cast<float>(r.number("inner_angle", light.inner_angle_deg, Range::open(0, 90)));
      light.outer_angle_deg =
          static_cast<float>(r.number("outer_angle", light.outer_angle_deg, Range::open(0, 90)));
      require_look_direction(r, light.position, light.look_at);
      if (light.inner_angle_deg > light.outer_angle_deg) {
        r.fail(r.loc_of(r.get("inner_angle") ? "inner_angle" : "outer_angle"),
               "'inner_angle' (" + format_float(light.inner_angle_deg) +
                   ") must be <= 'outer_angle' (" + format_float(light.outer_angle_deg) + ")");
      }
      break;
    case LightType::kDirectional:
      light.direction = r.vec3("direction", light.direction, Range::any());
      require_direction(r, "direction", light.direction);
      light.irradiance = r.scalar_or_vec3("irradiance", light.irradiance, power);
      break;
    case LightType::kRect:
      light.position = r.vec3("position", light.position, coordinate_range());
      light.look_at = r.vec3("look_at", light.look_at, coordinate_range());
      light.size = r.vec2("size", light.size, length_range());
      light.radiance = r.scalar_or_vec3("radiance", light.radiance, power);
      light.samples = static_cast<int>(r.integer("samples", light.samples, 1, kMaxLightSamples));
      require_look_direction(r, light.position, light.look_at);
      break;
    case LightType::kProjector:
      light.position = r.vec3("position", light.position, coordinate_range());
      light.look_at = r.vec3("look_at", light.look_at, coordinate_range());
      light.up = r.vec3("up", light.up, Range::any());
      // Below 179: a float of 180 would turn the tangent of its half negative.
      light.fov_deg = static_cast<float>(r.number("fov", light.fov_deg, Range::open(0, 179)));
      light.intensity = r.scalar_or_vec3("intensity", light.intensity, power);
      light.image = read_asset_file(r, "image", "projector image", scene_dir, light.image_loc);
      light.image_filter = r.choice("filter", light.image_filter, image_filter_names());
      {
        const glm::vec3 axis = require_look_direction(r, light.position, light.look_at);
        const glm::vec3 up = require_direction(r, "up", light.up);
        // The image's right is normalize(axis x up): it must be a direction too.
        if (!(glm::length(glm::cross(axis, up)) > 1e-3f))
          r.fail(r.loc_of("up"), "'up' must not be parallel to the projector's axis");
        light.up = up;
      }
      break;
  }
  light.shadow = read_shadow(r, light.type, object_names);
  r.finish();
  return light;
}

}  // namespace mapray
