#include "shadows/shadow_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "renderer/core/bounds.h"
#include "shadows/light_view.h"

namespace mapray {

uint64_t ShadowMap::estimated_bytes(const ShadowSettings& settings, bool omnidirectional) {
  const uint64_t texels = uint64_t(settings.resolution) * uint64_t(settings.resolution);
  return texels * sizeof(float) * (omnidirectional ? 6 : 1);
}

namespace {

// Cube faces in the order face_of() returns them: +x, -x, +y, -y, +z, -z.
constexpr int kCubeFaces = 6;
const glm::vec3 kCubeForward[kCubeFaces] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                            {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};

// Taps of a (2r + 1)^2 kernel inside the map: depth row j, tap k (from the kernel's corner)
// passes when it is at least its threshold first + k * step_i + j * step_j, and is near when
// it lies within `band` of it (counted only when Near, for the hybrid technique).
struct TapCounts {
  int lit = 0;
  int near = 0;
};

template <bool Near>
inline TapCounts count_kernel_taps(int r, const float* corner, int stride, float first,
                                   float step_i, float step_j, float band) {
  TapCounts counts;
  for (int j = 0; j <= 2 * r; ++j) {
    const float* row = corner + static_cast<size_t>(j) * stride;
    const float row_first = first + step_j * static_cast<float>(j);
    for (int k = 0; k <= 2 * r; ++k) {
      const float threshold = row_first + step_i * static_cast<float>(k);
      counts.lit += row[k] >= threshold;
      if constexpr (Near) counts.near += std::abs(row[k] - threshold) < band;
    }
  }
  return counts;
}

template <bool Near>
TapCounts count_taps(int r, const float* corner, int stride, float first, float step_i,
                     float step_j, float band) {
  switch (r) {  // the usual widths with the radius known, so the loops unroll (3x3, 5x5, 7x7)
    case 1:
      return count_kernel_taps<Near>(1, corner, stride, first, step_i, step_j, band);
    case 2:
      return count_kernel_taps<Near>(2, corner, stride, first, step_i, step_j, band);
    case 3:
      return count_kernel_taps<Near>(3, corner, stride, first, step_i, step_j, band);
    default:
      return count_kernel_taps<Near>(r, corner, stride, first, step_i, step_j, band);
  }
}

// min(tan(theta), kMaxBiasTan) for the slope bias, from |to_light|^2 and
// n . to_light = |to_light| cos(theta); the cap where the light grazes or is behind.
inline float bias_tan(float to_light_length2, float n_dot_l) {
  if (!(n_dot_l > 0.0f)) return ShadowMap::kMaxBiasTan;
  const float sin_length = std::sqrt(std::max(0.0f, to_light_length2 - n_dot_l * n_dot_l));
  return std::min(sin_length / n_dot_l, ShadowMap::kMaxBiasTan);
}

}  // namespace

ShadowMap::ShadowMap(const ShadowSettings& settings)
    : resolution_(std::max(1, settings.resolution)),
      constant_bias_(settings.constant_bias),
      slope_bias_(settings.slope_bias),
      normal_offset_(settings.normal_offset),
      pcf_radius_(settings.filter == ShadowFilter::kPcf ? std::max(0, settings.pcf_size / 2) : 0),
      pcss_(settings.filter == ShadowFilter::kPcss) {}

void ShadowMap::add_perspective_face(const glm::vec3& eye, const glm::vec3& forward,
                                     const glm::vec3& up, float half_angle) {
  Face& face = faces_[face_count_++];
  face.orthographic = false;
  face.light_from_world = glm::lookAt(eye, eye + forward, up);
  // Only x and y of the projection are used (depth is the Euclidean distance), so near and far
  // only need to be positive and ordered.
  face.clip_from_light = glm::perspective(2.0f * half_angle, 1.0f, 1e-3f, 1e3f);
  face.light_rotation = glm::mat3(face.light_from_world);
  face.world_from_light_rotation = glm::transpose(face.light_rotation);
  face.clip_from_world = face.clip_from_light * face.light_from_world;
  face.tan_half_fov = std::tan(half_angle);
  face.texel_per_depth = 2.0f * face.tan_half_fov / resolution_;
}

void ShadowMap::build_cube(const glm::vec3& eye) {
  cube_ = true;
  for (int f = 0; f < kCubeFaces; ++f) {
    add_perspective_face(eye, kCubeForward[f], axis_not_parallel_to(kCubeForward[f]),
                         glm::radians(45.0f));
  }
}

void ShadowMap::build_orthographic(const ShadowBuildContext& context) {
  const glm::vec3 lower = context.scene_lower, upper = context.scene_upper;
  const glm::vec3 centre = 0.5f * (lower + upper);
  Face& face = faces_[face_count_++];
  face.orthographic = true;
  face.light_from_world =
      glm::lookAt(centre, centre + light_direction_, axis_not_parallel_to(light_direction_));
  face.light_rotation = glm::mat3(face.light_from_world);
  face.world_from_light_rotation = glm::transpose(face.light_rotation);
  const Bounds view = transformed_bounds(face.light_from_world, lower, upper);
  glm::vec3 view_lower = view.lower, view_upper = view.upper;
  // A margin so that surfaces on the bounds fall inside the map, not on its edge.
  const float pad = 1e-3f * std::max(1.0f, glm::length(view_upper - view_lower));
  view_lower -= pad;
  view_upper += pad;
  face.near_z = view_upper.z;  // view space looks down -z: the largest z is nearest the light
  face.clip_from_light = glm::ortho(view_lower.x, view_upper.x, view_lower.y, view_upper.y,
                                    -view_upper.z, -view_lower.z);
  face.light_from_clip = glm::inverse(face.clip_from_light);
  face.clip_from_world = face.clip_from_light * face.light_from_world;
  face.half_extent = 0.5f * glm::vec2(view_upper - view_lower);
  face.ortho_texel_size = 2.0f * std::max(face.half_extent.x, face.half_extent.y) / resolution_;
}

void ShadowMap::render_face(Face& face, const EmbreeScene& scene) const {
  const int n = resolution_;
  face.depth.assign(static_cast<size_t>(n) * n, kInfinity);
  const glm::mat4 world_from_light = glm::inverse(face.light_from_world);
  render_light_view(n, [&](int i, int j, glm::vec2 ndc) {
    Ray ray;
    if (face.orthographic) {
      glm::vec4 view = face.light_from_clip * glm::vec4(ndc.x, ndc.y, 0.0f, 1.0f);
      view.z = face.near_z;
      view.w = 1.0f;
      ray.origin = glm::vec3(world_from_light * view);
      ray.direction = light_direction_;
    } else {
      const glm::vec3 view_dir =
          glm::normalize(glm::vec3(ndc.x * face.tan_half_fov, ndc.y * face.tan_half_fov, -1.0f));
      ray.origin = light_position_;
      ray.direction = glm::normalize(face.world_from_light_rotation * view_dir);
    }
    ray.tmin = 0.0f;
    ray.tmax = kInfinity;
    HitRecord hit;
    if (scene.intersect(ray, hit)) face.depth[static_cast<size_t>(j) * n + i] = hit.t;
  });
}

void ShadowMap::build(const ShadowBuildContext& context) {
  face_count_ = 0;
  cube_ = false;
  for (Face& face : faces_) face.depth.clear();
  light_position_ = context.light.position;
  light_direction_ = glm::normalize(context.light.direction);
  // PCSS sizes penumbrae by the light's width: a rectangle's equal-area square.
  const ShadowLight& light = context.light;
  light_size_ =
      light.has_area() ? std::sqrt(glm::length(light.edge_u) * glm::length(light.edge_v)) : 0.0f;
  if (light.directional) {
    build_orthographic(context);
  } else if (light.has_cone() && light.cone_half_angle_rad <= kMaxSpotHalfAngle) {
    add_perspective_face(light_position_, light_direction_, axis_not_parallel_to(light_direction_),
                         light.cone_half_angle_rad);
  } else {
    // Points, wide spots, and an area light's centre as a point (approximation, see header).
    build_cube(light_position_);
  }
  const double bytes = double(face_count_) * resolution_ * resolution_ * sizeof(float);
  if (bytes > double(kMaxMapBytes)) {
    char message[160];
    std::snprintf(message, sizeof(message),
                  "a %d-face %d^2 shadow map needs %.1f GiB, over the %.0f GiB budget: lower "
                  "'resolution'",
                  face_count_, resolution_, bytes / double(1ull << 30),
                  double(kMaxMapBytes) / double(1ull << 30));
    face_count_ = 0;
    throw ShadowSetupError(message);
  }
  for (int f = 0; f < face_count_; ++f) render_face(faces_[f], context.scene);
}

int ShadowMap::face_of(const glm::vec3& p) const {
  return cube_ ? face_of_direction(p - light_position_) : 0;
}

int ShadowMap::face_of_direction(const glm::vec3& v) const {
  if (!cube_) return 0;
  const glm::vec3 a = glm::abs(v);
  if (a.x >= a.y && a.x >= a.z) return v.x >= 0.0f ? 0 : 1;
  if (a.y >= a.z) return v.y >= 0.0f ? 2 : 3;
  return v.z >= 0.0f ? 4 : 5;
}

float ShadowMap::visibility_at(const ShadingPoint& point, const LightSample& /*sample*/,
                               ShadowQueryStats& /*stats*/) const {
  return lookup(point, -1.0f).visibility;
}

void ShadowMap::visibility(std::span<const ShadingPoint> points,
                           std::span<const LightSample> /*samples*/, std::span<float> visible,
                           ShadowQueryStats& /*stats*/) const {
  lookups(points, -1.0f, visible, {});
}

void ShadowMap::lookups(std::span<const ShadingPoint> points, float unsure_band,
                        std::span<float> visible, std::span<uint8_t> unsure) const {
  const bool asks_unsure = !unsure.empty();
  // The wide path covers one perspective map filtered by "none" or "pcf"; PCSS, cube and
  // orthographic maps look up point by point.
  // (The wide kernel reads a lane off the common case at the map's corner, so the kernel must
  // fit in the map.)
  const bool wide = face_count_ == 1 && !cube_ && !faces_[0].orthographic && !pcss_ &&
                    2 * pcf_radius_ + 1 <= resolution_;
  const SimdLanes lanes = wide ? simd_lanes_ : SimdLanes::kScalar;
  if (lanes == SimdLanes::kScalar) {
    for (size_t i = 0; i < points.size(); ++i) {
      const Lookup answer = lookup(points[i], asks_unsure ? unsure_band : -1.0f);
      visible[i] = answer.visibility;
      if (asks_unsure) unsure[i] = answer.unsure;
    }
    return;
  }
  const size_t width = lanes == SimdLanes::k16 ? 16 : 8;
  for (size_t first = 0; first < points.size(); first += width) {
    const int count = static_cast<int>(std::min(width, points.size() - first));
    uint8_t* unsure_out = asks_unsure ? unsure.data() + first : nullptr;
    if (lanes == SimdLanes::k16) {
      wide_lookups_16(points.data() + first, count, unsure_band, visible.data() + first,
                      unsure_out);
    } else {
      wide_lookups_8(points.data() + first, count, unsure_band, visible.data() + first,
                     unsure_out);
    }
  }
}

float ShadowMap::plane_depth_along(const Face& face, float ndc_x, float ndc_y,
                                   const glm::vec3& view_normal, float plane_offset,
                                   float fallback) {
  const glm::vec3 dir(ndc_x * face.tan_half_fov, ndc_y * face.tan_half_fov, -1.0f);
  const float denominator = glm::dot(dir, view_normal);
  // A ray that runs along the plane or away from it never meets it: keep the point's depth
  // (as a flat kernel would) rather than compare with infinity.
  return denominator < -1e-6f ? plane_offset / denominator * glm::length(dir) : fallback;
}

ShadowMap::SeamTap ShadowMap::seam_tap(const Face& face, float ndc_x, float ndc_y,
                                       const glm::vec3& view_normal, float plane_offset,
                                       float fallback) const {
  SeamTap tap;
  tap.plane_depth = plane_depth_along(face, ndc_x, ndc_y, view_normal, plane_offset, fallback);
  const glm::vec3 world_dir =
      face.world_from_light_rotation *
      glm::vec3(ndc_x * face.tan_half_fov, ndc_y * face.tan_half_fov, -1.0f);
  const Face& other = faces_[face_of_direction(world_dir)];
  // Cube faces share the light as their origin, so a direction needs only the rotation.
  const glm::vec3 view = other.light_rotation * world_dir;
  if (!(view.z < 0.0f)) return tap;
  const float scale = 0.5f * resolution_ / (-view.z * other.tan_half_fov);
  const int n = resolution_;
  const int i = std::clamp(static_cast<int>(std::floor(view.x * scale + 0.5f * n)), 0, n - 1);
  const int j = std::clamp(static_cast<int>(std::floor(view.y * scale + 0.5f * n)), 0, n - 1);
  tap.stored = other.depth[static_cast<size_t>(j) * n + i];
  return tap;
}

inline bool ShadowMap::project(const ShadingPoint& point, Projected& out) const {
  // Everything below is in the light's view space, where the light (a rect light's centre for
  // its cube map) is the origin and, for the orthographic map, shines along -z.
  const Face* face = &faces_[face_of(point.position)];
  const glm::vec3 view_p = glm::vec3(face->light_from_world * glm::vec4(point.position, 1.0f));
  const glm::vec3 to_light = face->orthographic ? glm::vec3(0.0f, 0.0f, 1.0f) : -view_p;
  const float to_light_length2 = glm::dot(to_light, to_light);
  if (!(to_light_length2 > 0.0f)) return false;
  glm::vec3 normal = point.geometric_normal;  // world space, turned to face the light
  glm::vec3 view_normal = face->light_rotation * normal;
  float n_dot_l = glm::dot(view_normal, to_light);  // cos(theta) * |to_light|
  if (n_dot_l < 0.0f) {
    normal = -normal;
    view_normal = -view_normal;
    n_dot_l = -n_dot_l;
  }
  const float texel = face->orthographic ? face->ortho_texel_size
                                         : face->texel_per_depth * std::max(-view_p.z, 0.0f);
  const float offset = normal_offset_ * texel;
  glm::vec3 view_q = view_p + view_normal * offset;
  glm::vec3 q = point.position + normal * offset;
  if (cube_) {  // the offset may cross into the next face
    const Face* q_face = &faces_[face_of(q)];
    if (q_face != face) {
      face = q_face;
      view_q = glm::vec3(face->light_from_world * glm::vec4(q, 1.0f));
      view_normal = face->light_rotation * normal;
    }
  }
  // The lookup proper: the light's 4x4 view-projection.
  const glm::vec4 clip = face->clip_from_world * glm::vec4(q, 1.0f);
  if (!(clip.w > 0.0f)) return false;  // behind the light (w = -view z; ortho w = 1)
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  if (!cube_ && !(std::abs(ndc.x) <= 1.0f && std::abs(ndc.y) <= 1.0f)) return false;
  const float depth = face->orthographic ? face->near_z - view_q.z : glm::length(view_q);
  if (face->orthographic && depth < 0.0f) return false;
  const float tan_theta = bias_tan(to_light_length2, n_dot_l);
  // Field by field: GCC 12 builds an aggregate assignment in a temporary and copies it, which
  // made lookups about 10% slower (spot-bench).
  out.face = face;
  out.view_q = view_q;
  out.view_normal = view_normal;
  out.ndc = ndc;
  out.depth = depth;
  out.texel = texel;
  out.total_bias = constant_bias_ + slope_bias_ * texel * tan_theta;
  return true;
}

inline glm::vec2 ShadowMap::plane_depth_gradient(const Projected& p, float plane_offset) {
  const Face& face = *p.face;
  if (face.orthographic) {
    // A lateral step l moves the plane's depth by (l . m) / m_z; one ndc unit is half_extent.
    if (p.view_normal.z > 1e-6f)
      return glm::vec2(p.view_normal) / p.view_normal.z * face.half_extent;
    return glm::vec2(0.0f);
  }
  // Along dir = (x t, y t, -1) the plane is at depth D = (q . m) |dir| / (dir . m), so
  // d ln D / dx = t dir_x / |dir|^2 - t m_x / (dir . m), with dir = q / -q.z at q itself;
  // with D = |q| = depth that is t (-q.z) (q_x / |q| - |q| m_x / (q . m)).
  const float w = -p.view_q.z;
  if (!(plane_offset < -1e-6f * w)) return glm::vec2(0.0f);
  return face.tan_half_fov * w *
         (glm::vec2(p.view_q) / p.depth - glm::vec2(p.view_normal) * (p.depth / plane_offset));
}

inline ShadowMap::Lookup ShadowMap::kernel_lookup(const Projected& p, int ci, int cj, float band,
                                                  bool want_unsure) const {
  // Each tap compares against the depth the receiver's tangent plane has along that tap's
  // texel-centre ray (receiver-plane depth): without it, taps k texels out on a plane tilted by
  // theta sit k * w * tan(theta) deeper and a wide kernel brings acne back. Across a few texels
  // that depth is linear in the texel offset (exactly for the orthographic map; to first order
  // in the kernel's angle, 2.5e-3 rad for 5 taps of a 2048 map, for perspective ones), so its
  // gradient at q gives every tap's depth and the loop is a load and a compare.
  const float plane_offset = glm::dot(p.view_q, p.view_normal);  // the light is the view origin
  const glm::vec2 gradient = plane_depth_gradient(p, plane_offset);
  const int n = resolution_;
  const float max_change =
      ((pcss_ ? kMaxPcssRadius : pcf_radius_) + 1) * 1.5f * p.texel * kMaxBiasTan;
  const float scale = 2.0f / n;
  const float step_i = gradient.x * scale, step_j = gradient.y * scale;
  const float centre_depth = p.depth + gradient.x * ((ci + 0.5f) * scale - 1.0f - p.ndc.x) +
                             gradient.y * ((cj + 0.5f) * scale - 1.0f - p.ndc.y);
  const int r = pcf_radius_;
  auto receiver = [&] {
    return Receiver{p.face,       ci,         cj,           p.depth,      p.texel,
                    p.total_bias, band,       want_unsure,  centre_depth, step_i,
                    step_j,       max_change, plane_offset, p.view_normal};
  };
  if (pcss_) return pcss(receiver());
  const bool kernel_inside = ci >= r && ci + r < n && cj >= r && cj + r < n;
  const int taps = (2 * r + 1) * (2 * r + 1);
  // The common case, a kernel inside the face on a receiver whose tap depths need no clamping:
  // per row, a threshold that grows by step_i per tap, compared with contiguous depths.
  const float spread = (std::abs(step_i) + std::abs(step_j)) * static_cast<float>(r);
  if (kernel_inside && std::abs(centre_depth - p.depth) + spread <= max_change) {
    const float* corner = p.face->depth.data() + static_cast<size_t>(cj - r) * n + (ci - r);
    const float first = centre_depth - (step_i + step_j) * static_cast<float>(r) - p.total_bias;
    const TapCounts counts = want_unsure
                                 ? count_taps<true>(r, corner, n, first, step_i, step_j, band)
                                 : count_taps<false>(r, corner, n, first, step_i, step_j, band);
    return {static_cast<float>(counts.lit) / static_cast<float>(taps),
            want_unsure && (counts.near > 0 || (counts.lit != 0 && counts.lit != taps))};
  }
  return edge_pcf(receiver());
}

ShadowMap::Lookup ShadowMap::lookup(const ShadingPoint& point, float unsure_band) const {
  const Lookup lit{1.0f, false};
  if (face_count_ == 0 || !all_finite(point.position)) return lit;
  Projected p;
  if (!project(point, p)) return lit;
  const bool want_unsure = unsure_band >= 0.0f;
  const float band = want_unsure ? unsure_band * std::max(p.total_bias, p.texel) : 0.0f;
  const int n = resolution_;
  const int ci = std::clamp(static_cast<int>(std::floor((p.ndc.x + 1.0f) * 0.5f * n)), 0, n - 1);
  const int cj = std::clamp(static_cast<int>(std::floor((p.ndc.y + 1.0f) * 0.5f * n)), 0, n - 1);
  if (pcf_radius_ == 0 && !pcss_) {
    const float threshold = p.depth - p.total_bias;
    const float stored = p.face->depth[static_cast<size_t>(cj) * n + ci];
    return {stored >= threshold ? 1.0f : 0.0f, want_unsure && std::abs(stored - threshold) < band};
  }
  return kernel_lookup(p, ci, cj, band, want_unsure);
}

void ShadowMap::tap(const Receiver& rc, int di, int dj, float& stored, float& tap_depth) const {
  const Face& face = *rc.face;
  const int n = resolution_;
  const float scale = 2.0f / n;
  const int i = rc.ci + di, j = rc.cj + dj;
  auto clamp_change = [&](float d) {
    return std::clamp(d, rc.depth - rc.max_change, rc.depth + rc.max_change);
  };
  if (i >= 0 && i < n && j >= 0 && j < n) {
    stored = face.depth[static_cast<size_t>(j) * n + i];
    const bool linear =
        face.orthographic || (std::abs(di) <= kLinearTaps && std::abs(dj) <= kLinearTaps);
    tap_depth = clamp_change(linear ? rc.centre_depth + rc.step_i * static_cast<float>(di) +
                                          rc.step_j * static_cast<float>(dj)
                                    : plane_depth_along(face, (i + 0.5f) * scale - 1.0f,
                                                        (j + 0.5f) * scale - 1.0f, rc.view_normal,
                                                        rc.plane_offset, rc.depth));
  } else if (cube_) {
    const SeamTap seam = seam_tap(face, (i + 0.5f) * scale - 1.0f, (j + 0.5f) * scale - 1.0f,
                                  rc.view_normal, rc.plane_offset, rc.depth);
    stored = seam.stored;
    tap_depth = clamp_change(seam.plane_depth);
  } else {
    const int ic = std::clamp(i, 0, n - 1), jc = std::clamp(j, 0, n - 1);
    stored = face.depth[static_cast<size_t>(jc) * n + ic];
    tap_depth = clamp_change(rc.centre_depth + rc.step_i * static_cast<float>(ic - rc.ci) +
                             rc.step_j * static_cast<float>(jc - rc.cj));
  }
}

ShadowMap::Lookup ShadowMap::edge_pcf(const Receiver& rc) const {
  const int r = pcf_radius_;
  const int taps = (2 * r + 1) * (2 * r + 1);
  int lit_taps = 0;
  bool unsure = false;
  for (int dj = -r; dj <= r; ++dj) {
    for (int di = -r; di <= r; ++di) {
      float stored, tap_depth;
      tap(rc, di, dj, stored, tap_depth);
      const float tap_threshold = tap_depth - rc.total_bias;
      lit_taps += stored >= tap_threshold ? 1 : 0;
      if (rc.want_unsure && std::abs(stored - tap_threshold) < rc.band) unsure = true;
    }
  }
  if (rc.want_unsure && lit_taps != 0 && lit_taps != taps) unsure = true;
  return {static_cast<float>(lit_taps) / static_cast<float>(taps), unsure};
}

ShadowMap::Lookup ShadowMap::pcss(const Receiver& rc) const {
  const float depth = rc.depth, texel = rc.texel, total_bias = rc.total_bias, band = rc.band;
  const bool want_unsure = rc.want_unsure;
  // Blocker search over the light's extent seen at the receiver's depth (blockers nearer the
  // light than half the receiver's distance are partly missed), on a grid of kPcssGrid^2 taps.
  const int half = kPcssGrid / 2;
  const float search = std::clamp(0.5f * light_size_ / texel, 1.0f, float(kMaxPcssRadius));
  float blocker_sum = 0.0f;
  int blockers = 0;
  bool near = false;  // a tap within the hybrid's band of its threshold
  for (int gj = -half; gj <= half; ++gj) {
    for (int gi = -half; gi <= half; ++gi) {
      float stored, tap_depth;
      tap(rc, static_cast<int>(std::lround(gi * search / half)),
          static_cast<int>(std::lround(gj * search / half)), stored, tap_depth);
      if (stored < tap_depth - total_bias) {
        blocker_sum += stored;
        ++blockers;
      }
      if (want_unsure && std::abs(stored - (tap_depth - total_bias)) < band) near = true;
    }
  }
  if (blockers == 0) return {1.0f, near};
  // Similar triangles: a light of width L, blockers at d_b, receiver at d_r cast a penumbra
  // L (d_r - d_b) / d_b wide on the receiver; the kernel spans it.
  const float blocker_depth = std::max(blocker_sum / blockers, 1e-6f);
  const float penumbra = light_size_ * std::max(depth - blocker_depth, 0.0f) / blocker_depth;
  const float radius = std::clamp(0.5f * penumbra / texel, 1.0f, float(kMaxPcssRadius));
  int lit = 0;
  for (int gj = -half; gj <= half; ++gj) {
    for (int gi = -half; gi <= half; ++gi) {
      float stored, tap_depth;
      tap(rc, static_cast<int>(std::lround(gi * radius / half)),
          static_cast<int>(std::lround(gj * radius / half)), stored, tap_depth);
      lit += stored >= tap_depth - total_bias;
      if (want_unsure && std::abs(stored - (tap_depth - total_bias)) < band) near = true;
    }
  }
  const int taps = kPcssGrid * kPcssGrid;
  return {static_cast<float>(lit) / static_cast<float>(taps),
          want_unsure && (near || (lit != 0 && lit != taps))};
}

TechniqueStats ShadowMap::stats() const {
  TechniqueStats stats;
  for (int f = 0; f < face_count_; ++f) {
    stats.memory_bytes += faces_[f].depth.size() * sizeof(float);
  }
  stats.extra_primitives = 0;
  stats.light_view_rays = static_cast<uint64_t>(face_count_) * resolution_ * resolution_;
  return stats;
}

}  // namespace mapray
