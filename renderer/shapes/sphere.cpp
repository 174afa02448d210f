#include "renderer/shapes/sphere.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

#include "renderer/core/closest_point.h"
#include "renderer/core/math_constants.h"
#include "renderer/scene/scene_desc.h"
#include "renderer/scene/value_checks.h"
#include "renderer/shapes/mesh_shape.h"

namespace mapray {

namespace {

// Level 9 is 5.2 M triangles, the most a benchmark of growth needs.
constexpr int kMaxTessellation = 9;

uint64_t tessellated_triangles(int level) {
  return 20ull << (2 * level);
}

// The sphere as a smooth-shaded icosphere of `level` in world space.
TriangleMesh tessellated_sphere(int level, float radius, const glm::mat4& world_from_object) {
  TriangleMesh mesh = unit_sphere_mesh(level).mesh;
  mesh.normals.reserve(mesh.positions.size());
  for (glm::vec3& p : mesh.positions) {
    mesh.normals.push_back(glm::normalize(p));
    p *= radius;
  }
  mesh.transform(world_from_object);
  return mesh;
}

}  // namespace

std::shared_ptr<const ShapeDesc> SphereDesc::read(ShapeReading& reading) {
  auto desc = std::make_shared<SphereDesc>();
  TableReader& r = reading.table;
  desc->radius = static_cast<float>(r.number("radius", desc->radius, length_range()));
  check_scaled_length(r, "radius", -1, desc->radius, reading.transform.scale.x);
  desc->tessellation =
      static_cast<int>(r.integer("tessellation", desc->tessellation, 0, kMaxTessellation));
  return desc;
}

void SphereDesc::build(const ObjectDesc& object, ShapeSink& sink) const {
  if (tessellation > 0) {
    const glm::mat4 world_from_object = object.transform.world_from_object();
    sink.add(std::make_shared<const MeshShape>(
        object.name, world_from_object,
        tessellated_sphere(tessellation, radius, world_from_object)));
    return;
  }
  // The scale is uniform (the loader checks), so the sphere stays a sphere.
  sink.add(std::make_shared<const SphereShape>(object.name, object.transform.world_from_object(),
                                               radius * std::abs(object.transform.scale.x)));
}

uint64_t SphereDesc::estimated_bytes() const {
  return tessellation > 0 ? tessellated_triangles(tessellation) * kEstimatedBytesPerTriangle : 0;
}

SphereShape::SphereShape(std::string object, const glm::mat4& world_from_object, float world_radius)
    : Shape(std::move(object), world_from_object),
      center_(world_from_object * glm::vec4(0, 0, 0, 1)),
      radius_(world_radius) {}

unsigned SphereShape::add_to(EmbreeScene& scene) const {
  return scene.add_sphere(center_, radius_);
}

void SphereShape::fill(std::span<const TracedRay> rays, HitFields fields,
                       std::span<SurfaceHit> hits) const {
  for (size_t i = 0; i < rays.size(); ++i) fill_one(rays[i], fields, hits[i]);
}

void SphereShape::fill_one(const TracedRay& traced, HitFields fields, SurfaceHit& hit) const {
  const Ray& ray = traced.ray;
  hit.shape = this;
  hit.t = traced.record.t;
  glm::vec3 n = glm::normalize(ray.origin + hit.t * ray.direction - center_);
  hit.position = center_ + radius_ * n;
  float side = glm::dot(n, ray.direction) > 0.0f ? -1.0f : 1.0f;
  hit.geometric_normal = hit.shading_normal = side * n;
  const bool footprint = traced.diff.valid || traced.cone.valid;
  if (footprint) hit.dp = hit_footprint(traced, hit.t, n);
  // The outward unit normal changes by dp / r across the footprint.
  hit.dn_dx = side * hit.dp.dp_dx / radius_;
  hit.dn_dy = side * hit.dp.dp_dy / radius_;
  fill_object_point(fields, hit);
  if (fields & kHitTangents) {
    hit.front_face = side > 0.0f;
    // p = c + r (sin(theta) cos(phi), cos(theta), sin(theta) sin(phi)), phi = 2 pi (u - 1/2),
    // theta = pi v.
    const glm::vec3 d = hit.position - center_;
    const float ring = std::sqrt(d.x * d.x + d.z * d.z);
    const float cos_phi = ring > 0.0f ? d.x / ring : 1.0f,
                sin_phi = ring > 0.0f ? d.z / ring : 0.0f;
    hit.dpdu = glm::two_pi<float>() * glm::vec3(-d.z, 0.0f, d.x);
    hit.dpdv = glm::pi<float>() * glm::vec3(d.y * cos_phi, -ring, d.y * sin_phi);
    hit.dndu = side * hit.dpdu / radius_;
    hit.dndv = side * hit.dpdv / radius_;
  }
  if (!(fields & kHitUv)) return;
  float ring = std::max(n.x * n.x + n.z * n.z, 1e-12f);
  hit.uv = {0.5f + std::atan2(n.z, n.x) * kInvTwoPi,
            std::acos(std::clamp(n.y, -1.0f, 1.0f)) * kInvPi};
  auto duv = [&](const glm::vec3& dp) {
    glm::vec3 dn = dp / radius_;
    return glm::vec2((n.x * dn.z - n.z * dn.x) / ring * kInvTwoPi,
                     -dn.y / std::sqrt(ring) * kInvPi);
  };
  hit.duv_dx = duv(hit.dp.dp_dx);
  hit.duv_dy = duv(hit.dp.dp_dy);
}

uint64_t SphereDesc::estimated_cage_triangles() const {
  return tessellation > 0 ? estimated_bytes() / kEstimatedBytesPerTriangle : 2 * 64 * 32;  // at most
}

namespace {

constexpr int kCageAround = 64, kCageRows = 32;

// Columns of cage row j (0 and kCageRows: the poles, as many as the ring next to them): 64
// around the middle, halved towards each pole down to 8 on its first ring. A pole of 64
// triangles makes the limit surface around it saddle-shaped (curvature near -5 a radius
// out), so that even a constant height folds it; 8 keep it round.
int cage_columns(int j) {
  const int from_pole = std::max(1, std::min(j, kCageRows - j));
  return std::min(kCageAround, 8 << (from_pole - 1));
}

// The triangles between rows j and j + 1, wound counter-clockwise seen from outside (the uv
// grid's u to the right, v down): a pole's fan, a strip of quads, or one where the columns
// double or halve.
void add_cage_strip(int j, const std::vector<unsigned>& first, std::vector<glm::uvec3>& out) {
  const auto top = [&](int i) { return first[size_t(j)] + unsigned(i); };
  const auto bottom = [&](int i) { return first[size_t(j) + 1] + unsigned(i); };
  const int n_top = cage_columns(j), n_bottom = cage_columns(j + 1);
  if (j == 0) {
    for (int i = 0; i < n_bottom; ++i) out.push_back({top(i), bottom(i + 1), bottom(i)});
  } else if (j + 1 == kCageRows) {
    for (int i = 0; i < n_top; ++i) out.push_back({top(i), top(i + 1), bottom(i + 1)});
  } else if (n_top == n_bottom) {
    for (int i = 0; i < n_top; ++i) {
      out.push_back({top(i), top(i + 1), bottom(i + 1)});
      out.push_back({top(i), bottom(i + 1), bottom(i)});
    }
  } else if (n_bottom == 2 * n_top) {
    for (int i = 0; i < n_top; ++i) {
      out.push_back({top(i), top(i + 1), bottom(2 * i + 1)});
      out.push_back({top(i), bottom(2 * i + 1), bottom(2 * i)});
      out.push_back({top(i + 1), bottom(2 * i + 2), bottom(2 * i + 1)});
    }
  } else {  // n_top == 2 * n_bottom
    for (int i = 0; i < n_bottom; ++i) {
      out.push_back({top(2 * i), top(2 * i + 1), bottom(i)});
      out.push_back({top(2 * i + 1), bottom(i + 1), bottom(i)});
      out.push_back({top(2 * i + 1), top(2 * i + 2), bottom(i + 1)});
    }
  }
}

}  // namespace

std::shared_ptr<const TriangleMesh> SphereShape::uv_cage() const {
  auto mesh = std::make_shared<TriangleMesh>();
  // The hits' uv: phi = 2 pi (u - 1/2), at -x for u = 0 and turning through -z, +x, +z;
  // theta = pi v from +y.
  // The seam's two columns and each pole's row are computed to the same bits, so that welding
  // closes them (sin(pi) in float is not 0).
  std::vector<unsigned> first;  // each row's first vertex
  for (int j = 0; j <= kCageRows; ++j) {
    first.push_back(unsigned(mesh->positions.size()));
    const float theta = glm::pi<float>() * float(j) / kCageRows;
    const float ring = (j == 0 || j == kCageRows) ? 0.0f : std::sin(theta);
    const float height = j == 0 ? 1.0f : j == kCageRows ? -1.0f : std::cos(theta);
    const int columns = cage_columns(j);
    for (int i = 0; i <= columns; ++i) {
      const float phi = glm::two_pi<float>() * (float(i % columns) / columns - 0.5f);
      mesh->positions.push_back(
          center_ + radius_ * glm::vec3(ring * std::cos(phi), height, ring * std::sin(phi)));
      mesh->uvs.push_back({float(i) / columns, float(j) / kCageRows});
    }
  }
  for (int j = 0; j < kCageRows; ++j) add_cage_strip(j, first, mesh->triangles);
  return mesh;
}

std::shared_ptr<const TriangleMesh> SphereShape::triangles() const {
  return std::make_shared<const TriangleMesh>(shadow_sphere(center_, radius_));
}

float SphereShape::tessellation_error() const {
  return shadow_unit_sphere().tolerance * radius_;
}

bool SphereShape::faces_away(const glm::vec3& p, const glm::vec3& d) const {
  return glm::dot(p - center_, d) < 0.0f;
}

std::shared_ptr<const ClosestSurface> SphereShape::exact_surface() const {
  return std::make_shared<SphereSurface>(center_, radius_);
}

}  // namespace mapray
