#include "renderer/shapes/cylinder.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

#include "renderer/core/math_constants.h"
#include "renderer/scene/scene_desc.h"
#include "renderer/scene/value_checks.h"

namespace mapray {

std::shared_ptr<const ShapeDesc> CylinderDesc::read(ShapeReading& reading) {
  auto desc = std::make_shared<CylinderDesc>();
  TableReader& r = reading.table;
  const float scale = reading.transform.scale.x;
  desc->radius = static_cast<float>(r.number("radius", desc->radius, length_range()));
  check_scaled_length(r, "radius", -1, desc->radius, scale);
  desc->height = static_cast<float>(r.number("height", desc->height, length_range()));
  check_scaled_length(r, "height", -1, desc->height, scale);
  desc->capped = r.boolean("capped", desc->capped);
  return desc;
}

void CylinderDesc::build(const ObjectDesc& object, ShapeSink& sink) const {
  const float scale = std::abs(object.transform.scale.x);
  sink.add(std::make_shared<const CylinderShape>(object.name, object.transform.world_from_object(),
                                                 radius * scale, height * scale, capped));
}

CylinderShape::CylinderShape(std::string object, const glm::mat4& world_from_object,
                             float world_radius, float world_height, bool capped)
    : Shape(std::move(object), world_from_object),
      center_(world_from_object * glm::vec4(0, 0, 0, 1)),
      axis_(glm::normalize(glm::vec3(world_from_object[1]))),
      e1_(glm::normalize(glm::vec3(world_from_object[0]))),
      // Right-handed whatever the transform, so the tessellation stays wound outwards.
      e2_(glm::cross(e1_, axis_)),
      radius_(world_radius),
      half_height_(0.5f * world_height),
      capped_(capped) {}

unsigned CylinderShape::add_to(EmbreeScene& scene) const {
  return scene.add_analytic(*this);
}

glm::vec3 CylinderShape::local(const glm::vec3& v) const {
  return {glm::dot(v, e1_), glm::dot(v, axis_), glm::dot(v, e2_)};
}

void CylinderShape::bounds(glm::vec3& lower, glm::vec3& upper) const {
  // Per world axis: the caps' centres +- half the height along it, plus the discs' reach.
  const glm::vec3 a = glm::abs(axis_);
  const glm::vec3 disc = radius_ * glm::sqrt(glm::max(glm::vec3(0.0f), 1.0f - axis_ * axis_));
  const glm::vec3 extent = half_height_ * a + disc;
  // Float slack: the boxes must hold every point crossings() reports.
  const glm::vec3 slack = 1e-5f * (extent + glm::abs(center_)) + 1e-6f;
  lower = center_ - extent - slack;
  upper = center_ + extent + slack;
}

int CylinderShape::crossings(const Ray& ray, Crossing* out) const noexcept {
  const glm::vec3 o = local(ray.origin - center_), d = local(ray.direction);
  int count = 0;
  auto add = [&](float t, const glm::vec3& normal, glm::vec2 uv) {
    if (std::isfinite(t) && count < kMaxCrossings) out[count++] = {t, normal, uv};
  };
  // Side: x^2 + z^2 = R^2 with |y| <= H (the stable quadratic of pbrt and Numerical Recipes).
  const float a = d.x * d.x + d.z * d.z;
  const float b = 2.0f * (o.x * d.x + o.z * d.z);
  const float c = o.x * o.x + o.z * o.z - radius_ * radius_;
  const float discriminant = b * b - 4.0f * a * c;
  if (a > 0.0f && discriminant >= 0.0f) {
    const float q = -0.5f * (b + std::copysign(std::sqrt(discriminant), b));
    for (float t : {q / a, c / q}) {
      const glm::vec3 p = o + t * d;
      if (!(std::abs(p.y) <= half_height_)) continue;
      const glm::vec2 uv(0.5f + std::atan2(p.z, p.x) * kInvTwoPi,
                         (p.y + half_height_) / (2.0f * half_height_));
      add(t, p.x * e1_ + p.z * e2_, uv);
    }
  }
  if (capped_ && d.y != 0.0f) {
    for (float side : {1.0f, -1.0f}) {
      const float t = (side * half_height_ - o.y) / d.y;
      const glm::vec3 p = o + t * d;
      if (!(p.x * p.x + p.z * p.z <= radius_ * radius_)) continue;
      add(t, side * axis_, 0.5f + glm::vec2(p.x, p.z) / (2.0f * radius_));
    }
  }
  std::sort(out, out + count, [](const Crossing& x, const Crossing& y) { return x.t < y.t; });
  return count;
}

glm::vec3 CylinderShape::outward_normal(const glm::vec3& p) const {
  const glm::vec3 q = local(p - center_);
  const float rho = std::sqrt(q.x * q.x + q.z * q.z);
  const bool on_cap = capped_ && std::abs(std::abs(q.y) - half_height_) < std::abs(rho - radius_);
  if (on_cap || !(rho > 0.0f)) return q.y >= 0.0f ? axis_ : -axis_;
  return (q.x * e1_ + q.z * e2_) / rho;
}

bool CylinderShape::faces_away(const glm::vec3& p, const glm::vec3& d) const {
  return glm::dot(outward_normal(p), d) < 0.0f;
}

void CylinderShape::fill(std::span<const TracedRay> rays, HitFields fields,
                         std::span<SurfaceHit> hits) const {
  for (size_t i = 0; i < rays.size(); ++i) fill_one(rays[i], fields, hits[i]);
}

void CylinderShape::fill_one(const TracedRay& traced, HitFields fields, SurfaceHit& hit) const {
  const Ray& ray = traced.ray;
  hit.shape = this;
  hit.t = traced.record.t;
  const glm::vec3 ng = traced.record.geometric_normal;
  // Embree reports the part's outward normal: along the axis on a cap.
  const bool cap = std::abs(glm::dot(ng, axis_)) > 0.5f * glm::length(ng);
  glm::vec3 p = ray.origin + hit.t * ray.direction;
  glm::vec3 q = local(p - center_);
  glm::vec3 n;
  if (cap) {
    n = q.y >= 0.0f ? axis_ : -axis_;
  } else {
    // Onto the exact surface, as the sphere does: the point's own rounding is gone.
    const float rho = std::sqrt(q.x * q.x + q.z * q.z);
    n = rho > 0.0f ? (q.x * e1_ + q.z * e2_) / rho : e1_;
    p = center_ + q.y * axis_ + radius_ * n;
    q = local(p - center_);
  }
  hit.position = p;
  const float side = glm::dot(n, ray.direction) > 0.0f ? -1.0f : 1.0f;
  hit.geometric_normal = hit.shading_normal = side * n;
  if (traced.diff.valid || traced.cone.valid) hit.dp = hit_footprint(traced, hit.t, n);
  if (!cap) {
    // The outward normal turns with the footprint's component around the axis.
    auto turn = [&](const glm::vec3& dp) {
      return side * (dp - glm::dot(dp, axis_) * axis_) / radius_;
    };
    hit.dn_dx = turn(hit.dp.dp_dx);
    hit.dn_dy = turn(hit.dp.dp_dy);
  }
  fill_object_point(fields, hit);
  if (fields & kHitTangents) {
    hit.front_face = side > 0.0f;
    if (cap) {
      hit.dpdu = 2.0f * radius_ * e1_;
      hit.dpdv = 2.0f * radius_ * e2_;
      hit.dndu = hit.dndv = glm::vec3(0.0f);
    } else {
      hit.dpdu = glm::two_pi<float>() * (-q.z * e1_ + q.x * e2_);
      hit.dpdv = 2.0f * half_height_ * axis_;
      hit.dndu = side * hit.dpdu / radius_;
      hit.dndv = glm::vec3(0.0f);
    }
  }
  if (!(fields & kHitUv)) return;
  auto duv = [&](const glm::vec3& dp) {
    const glm::vec3 dl = local(dp);
    if (cap) return glm::vec2(dl.x, dl.z) / (2.0f * radius_);
    const float ring = std::max(q.x * q.x + q.z * q.z, 1e-30f);
    return glm::vec2((q.x * dl.z - q.z * dl.x) / ring * kInvTwoPi, dl.y / (2.0f * half_height_));
  };
  hit.uv = cap ? 0.5f + glm::vec2(q.x, q.z) / (2.0f * radius_)
               : glm::vec2(0.5f + std::atan2(q.z, q.x) * kInvTwoPi,
                           (q.y + half_height_) / (2.0f * half_height_));
  hit.duv_dx = duv(hit.dp.dp_dx);
  hit.duv_dy = duv(hit.dp.dp_dy);
}

int cylinder_cage_rows(float radius, float height) {
  const double rows = double(height) / (glm::two_pi<double>() * double(radius) / 64.0);
  if (!(rows < 4096.0)) return 4096;  // also a NaN
  return std::max(1, static_cast<int>(std::lround(rows)));
}

uint64_t CylinderDesc::estimated_cage_triangles() const {
  return 2 * 64 * uint64_t(cylinder_cage_rows(radius, height)) + (capped ? 2 * 64 : 0);
}

std::shared_ptr<const TriangleMesh> CylinderShape::uv_cage() const {
  constexpr int kAround = 64;
  const int rows = cylinder_cage_rows(radius_, 2.0f * half_height_);
  auto mesh = std::make_shared<TriangleMesh>();
  // The hits' uv: phi = 2 pi (u - 1/2), at -e1 for u = 0 and turning through -e2, e1, e2; v
  // from the bottom. Every ring vertex is computed the same way wherever it appears (the seam,
  // the caps' rims), so that welding closes the cage.
  auto ring_point = [&](int i, float y) {
    const float phi = glm::two_pi<float>() * (float(i % kAround) / kAround - 0.5f);
    return center_ + y * axis_ + radius_ * (std::cos(phi) * e1_ + std::sin(phi) * e2_);
  };
  auto height = [&](int j) {
    return j == rows ? half_height_ : -half_height_ + 2.0f * half_height_ * float(j) / rows;
  };
  for (int j = 0; j <= rows; ++j) {
    for (int i = 0; i <= kAround; ++i) {
      mesh->positions.push_back(ring_point(i, height(j)));
      mesh->uvs.push_back({float(i) / kAround, float(j) / rows});
    }
  }
  // Outwards is p_v x p_u here (phi turns from e1 towards e2 about the axis).
  auto index = [](int i, int j) { return static_cast<unsigned>(j * (kAround + 1) + i); };
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < kAround; ++i) {
      mesh->triangles.push_back({index(i, j), index(i, j + 1), index(i + 1, j)});
      mesh->triangles.push_back({index(i + 1, j), index(i, j + 1), index(i + 1, j + 1)});
    }
  }
  if (!capped_) return mesh;
  for (const float side : {-1.0f, 1.0f}) {
    const unsigned centre = static_cast<unsigned>(mesh->positions.size());
    mesh->positions.push_back(center_ + side * half_height_ * axis_);
    mesh->uvs.push_back(glm::vec2(0.5f));
    for (int i = 0; i < kAround; ++i) {
      mesh->positions.push_back(ring_point(i, side * half_height_));
      const float phi = glm::two_pi<float>() * (float(i) / kAround - 0.5f);
      mesh->uvs.push_back(0.5f + 0.5f * glm::vec2(std::cos(phi), std::sin(phi)));
    }
    for (int i = 0; i < kAround; ++i) {
      const unsigned a = centre + 1 + i, b = centre + 1 + (i + 1) % kAround;
      // The top faces +axis, the bottom -axis.
      mesh->triangles.push_back(side > 0.0f ? glm::uvec3(centre, b, a) : glm::uvec3(centre, a, b));
    }
  }
  return mesh;
}

// triangles() puts its vertices at R s and its chords' midpoints at R s cos(pi / N).
float CylinderShape::tessellation_error() const {
  const float c = std::cos(glm::pi<float>() / kSegments);
  return radius_ * (1.0f - c) / (1.0f + c);
}

std::shared_ptr<const TriangleMesh> CylinderShape::triangles() const {
  auto mesh = std::make_shared<TriangleMesh>();
  // Vertices at R s and chord midpoints at R s cos(pi / N): s = 2 / (1 + cos) centres the error.
  const float inner = std::cos(glm::pi<float>() / kSegments);
  const float r = radius_ * 2.0f / (1.0f + inner);
  for (int ring = 0; ring < 2; ++ring) {
    const float y = ring == 0 ? -half_height_ : half_height_;
    for (int k = 0; k < kSegments; ++k) {
      const float phi = glm::two_pi<float>() * static_cast<float>(k) / kSegments;
      mesh->positions.push_back(center_ + y * axis_ +
                                r * (std::cos(phi) * e1_ + std::sin(phi) * e2_));
    }
  }
  // Wound so that cross(b - a, c - a) points outwards (phi turns from e1 towards e2).
  auto index = [](int ring, int k) {
    return static_cast<unsigned>(ring * kSegments + (k % kSegments));
  };
  for (int k = 0; k < kSegments; ++k) {
    mesh->triangles.push_back({index(0, k), index(1, k), index(0, k + 1)});
    mesh->triangles.push_back({index(0, k + 1), index(1, k), index(1, k + 1)});
  }
  if (capped_) {
    const unsigned bottom = static_cast<unsigned>(mesh->positions.size());
    mesh->positions.push_back(center_ - half_height_ * axis_);
    mesh->positions.push_back(center_ + half_height_ * axis_);
    for (int k = 0; k < kSegments; ++k) {
      mesh->triangles.push_back({bottom, index(0, k), index(0, k + 1)});
      mesh->triangles.push_back({bottom + 1, index(1, k + 1), index(1, k)});
    }
  }
  return mesh;
}

}  // namespace mapray
