#include "renderer/lights/projector_light.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "renderer/core/errors.h"
#include "renderer/core/image.h"
#include "renderer/lights/point_light.h"
#include "renderer/scene/approximation.h"
#include "renderer/scene/memory_ledger.h"
#include "renderer/scene/value_checks.h"

namespace mapray {

namespace {

// A projector's image as linear RGB (read_linear_rgb), clamped at its edges (nothing is
// projected outside it), read with its filter.
std::shared_ptr<const ImageTexture> read_slide(const ProjectorLightDesc& d) {
  Image image;
  try {
    image = read_linear_rgb(d.image);
  } catch (const IoError& e) {
    throw SceneError(d.image_loc,
                     "light '" + d.name + "': cannot read image '" + d.image + "': " + e.message());
  }
  ImageSampling sampling;
  sampling.filter = d.image_filter;
  sampling.wrap = WrapMode::kClamp;
  try {
    return std::make_shared<ImageTexture>(image, sampling);
  } catch (const std::invalid_argument& e) {
    throw SceneError(d.image_loc, "light '" + d.name + "': image '" + d.image + "': " + e.what());
  }
}

}  // namespace

std::shared_ptr<LightDesc> ProjectorLightDesc::read(LightReading& reading) {
  TableReader& r = reading.table;
  auto desc = std::make_shared<ProjectorLightDesc>();
  desc->position = r.vec3("position", desc->position, coordinate_range());
  desc->look_at = r.vec3("look_at", desc->look_at, coordinate_range());
  desc->up = r.vec3("up", desc->up, Range::any());
  // Below 179: a float of 180 would turn the tangent of its half negative.
  desc->fov_deg = static_cast<float>(r.number("fov", desc->fov_deg, Range::open(0, 179)));
  desc->intensity = r.scalar_or_vec3("intensity", desc->intensity, Range::at_least(0));
  desc->image =
      read_asset_file(r, "image", "projector image", reading.scene_dir, desc->image_loc);
  desc->image_filter = r.choice("filter", desc->image_filter, image_filter_names());
  const glm::vec3 axis = require_look_direction(r, desc->position, desc->look_at);
  const glm::vec3 up = require_direction(r, "up", desc->up);
  // The image's right is normalize(axis x up): it must be a direction too.
  if (!(glm::length(glm::cross(axis, up)) > 1e-3f))
    r.fail(r.loc_of("up"), "'up' must not be parallel to the projector's axis");
  desc->up = up;
  return desc;
}

std::unique_ptr<Light> ProjectorLightDesc::make() const {
  // Without a depth test the bare texture matrix also projects behind the projector.
  return std::make_unique<ProjectorLight>(name, position, look_at, up, fov_deg, read_slide(*this),
                                          intensity, shadow.method == shadow_method("none"));
}

std::shared_ptr<LightDesc> ProjectorLightDesc::clone() const {
  return std::make_shared<ProjectorLightDesc>(*this);
}

// Its slide's filter: bilinear at level 0 is the reference, supersampled.
void ProjectorLightDesc::declare_approximation(std::vector<Approximation>& out) const {
  out.push_back({light_slide_name(name), setting("filter", image_filter_names(), image_filter),
                 setting("filter", image_filter_names(), kReferenceImageFilter),
                 image_filter == kReferenceImageFilter, true, false, [name = name](SceneDesc& s) {
                   auto reference = std::make_shared<ProjectorLightDesc>(
                       dynamic_cast<const ProjectorLightDesc&>(*s.lights.at(name)));
                   reference->image_filter = kReferenceImageFilter;
                   s.lights.at(name) = reference;
                 }});
}

std::optional<uint64_t> ProjectorLightDesc::file_bytes() const {
  try {
    const ImageHeader header = read_image_header(image);
    const bool pyramid =
        image_filter == TextureFilter::kTrilinear || image_filter == TextureFilter::kEwa;
    const double bytes =
        double(header.width) * double(header.height) * 12.0 * (pyramid ? kPyramidFactor : 1.0);
    return saturated_bytes(bytes);
  } catch (const IoError& e) {
    throw SceneError(image_loc,
                     "light '" + name + "': cannot read image '" + image + "': " + e.message());
  }
}

ProjectorLight::ProjectorLight(std::string name, const glm::vec3& position,
                               const glm::vec3& look_at, const glm::vec3& up, float fov_deg,
                               std::shared_ptr<const ImageTexture> image,
                               const glm::vec3& intensity, bool back_projection)
    : Light(std::move(name), 1),
      position_(position),
      intensity_(intensity),
      image_(std::move(image)),
      back_projection_(back_projection) {
  forward_ = glm::normalize(look_at - position);
  right_ = glm::normalize(glm::cross(forward_, up));
  up_ = glm::cross(right_, forward_);
  tan_y_ = std::tan(glm::radians(fov_deg) * 0.5f);
  tan_x_ = tan_y_ * float(image_->width()) / float(image_->height());
}

bool ProjectorLight::project(const glm::vec3& p, glm::vec2& st, float& q) const {
  const glm::vec3 v = p - position_;
  q = glm::dot(v, forward_);
  if (!(q > 0.0f) && !(back_projection_ && q < 0.0f)) return false;
  const float u = glm::dot(v, right_) / tan_x_, w = glm::dot(v, up_) / tan_y_;
  st = glm::vec2(0.5f + 0.5f * u / q, 0.5f - 0.5f * w / q);
  return st.x >= 0.0f && st.x <= 1.0f && st.y >= 0.0f && st.y <= 1.0f;
}

glm::vec2 ProjectorLight::image_differential(const glm::vec3& p, float q,
                                             const glm::vec3& dp) const {
  // From s = 1/2 + x / (2 q tan_x), t = 1/2 - y / (2 q tan_y), x, y, q linear in p.
  const glm::vec3 v = p - position_;
  const float x = glm::dot(v, right_), y = glm::dot(v, up_);
  const float dx = glm::dot(dp, right_), dy = glm::dot(dp, up_), dq = glm::dot(dp, forward_);
  return glm::vec2((dx * q - x * dq) / (2.0f * q * q * tan_x_),
                   -(dy * q - y * dq) / (2.0f * q * q * tan_y_));
}

glm::vec3 ProjectorLight::colour(const glm::vec3& p, glm::vec2 st, float q,
                                 const LightFootprint* footprint) const {
  TextureQuery query;
  query.uv = st;
  if (footprint) {
    query.duv_dx = image_differential(p, q, footprint->dp.dp_dx);
    query.duv_dy = image_differential(p, q, footprint->dp.dp_dy);
    query.to_footprint_centre = footprint->to_centre;
  }
  return image_->filtered(query);
}

void ProjectorLight::sample(std::span<const LightQuery> queries,
                            std::span<LightAnswer> answers) const {
  answer(queries, {}, answers);
}

void ProjectorLight::sample_with_footprints(std::span<const LightQuery> queries,
                                            std::span<const LightFootprint> footprints,
                                            std::span<LightAnswer> answers) const {
  assert(footprints.size() == queries.size());
  answer(queries, footprints, answers);
}

void ProjectorLight::answer(std::span<const LightQuery> queries,
                            std::span<const LightFootprint> footprints,
                            std::span<LightAnswer> answers) const {
  uint64_t lit = 0, behind = 0;
  for (size_t i = 0; i < queries.size(); ++i) {
    LightAnswer& a = answers[i];
    glm::vec2 st;
    float q = 0.0f, dist2 = 0.0f;
    a.reached =
        project(queries[i].p, st, q) && sample_towards(position_, queries[i].p, a.sample, dist2);
    if (!a.reached) continue;
    const LightFootprint* footprint = footprints.empty() ? nullptr : &footprints[i];
    const glm::vec3 power = intensity_ * colour(queries[i].p, st, q, footprint);
    a.reached = power != glm::vec3(0.0f);
    if (!a.reached) continue;
    a.weight = light_weight(power, 1.0f, dist2);
    ++lit;
    behind += q < 0.0f;
  }
  lit_.fetch_add(lit, std::memory_order_relaxed);
  behind_.fetch_add(behind, std::memory_order_relaxed);
}

ShadowLight ProjectorLight::shadow_light() const {
  ShadowLight light;
  light.position = position_;
  light.direction = forward_;
  // The cone around the image's corners (a map of the cone covers the whole frustum).
  light.cone_half_angle_rad = std::atan(std::sqrt(tan_x_ * tan_x_ + tan_y_ * tan_y_));
  return light;
}

}  // namespace mapray
