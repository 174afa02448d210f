#include "shadows/shadow_volume.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

#include "renderer/core/bounds.h"
#include "shadows/object_selection.h"

namespace mapray {

namespace {

constexpr unsigned kNone = std::numeric_limits<unsigned>::max();

struct Cell {
  int64_t x, y, z;
  bool operator==(const Cell& o) const { return x == o.x && y == o.y && z == o.z; }
};

struct CellHash {
  size_t operator()(const Cell& c) const {
    uint64_t h = static_cast<uint64_t>(c.x) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<uint64_t>(c.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<uint64_t>(c.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return static_cast<size_t>(h);
  }
};

// Merges vertices within eps of each other (per coordinate) and drops the triangles that
// collapse; the result has positions and triangles only. eps is 1e-6 of the mesh's size or
// distance from the origin: above the rounding of a corner computed once per face, far below
// any modelled feature.
TriangleMesh weld(const TriangleMesh& mesh) {
  TriangleMesh out;
  glm::vec3 lower(kInfinity), upper(-kInfinity);
  for (const glm::vec3& p : mesh.positions) {
    if (!all_finite(p)) continue;
    lower = glm::min(lower, p);
    upper = glm::max(upper, p);
  }
  if (!(lower.x <= upper.x)) return out;
  const float size = std::max({glm::length(upper - lower), max_abs(lower), max_abs(upper)});
  const float eps = std::max(1e-6f * size, std::numeric_limits<float>::min());
  std::unordered_map<Cell, std::vector<unsigned>, CellHash> grid;
  std::vector<unsigned> remap(mesh.positions.size(), kNone);
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3 p = mesh.positions[i];
    if (!all_finite(p)) continue;  // its triangles are dropped
    // Cells are eps wide, so a match within eps is in this cell or a neighbour.
    const Cell cell{static_cast<int64_t>(std::floor(p.x / eps)),
                    static_cast<int64_t>(std::floor(p.y / eps)),
                    static_cast<int64_t>(std::floor(p.z / eps))};
    unsigned found = kNone;
    for (int dx = -1; dx <= 1 && found == kNone; ++dx) {
      for (int dy = -1; dy <= 1 && found == kNone; ++dy) {
        for (int dz = -1; dz <= 1 && found == kNone; ++dz) {
          const auto it = grid.find({cell.x + dx, cell.y + dy, cell.z + dz});
          if (it == grid.end()) continue;
          for (unsigned j : it->second) {
            if (max_abs(out.positions[j] - p) <= eps) {
              found = j;
              break;
            }
          }
        }
      }
    }
    if (found == kNone) {
      found = static_cast<unsigned>(out.positions.size());
      out.positions.push_back(p);
      grid[cell].push_back(found);
    }
    remap[i] = found;
  }
  const size_t n = mesh.positions.size();
  for (const glm::uvec3& t : mesh.triangles) {
    if (t.x >= n || t.y >= n || t.z >= n) continue;
    const glm::uvec3 w(remap[t.x], remap[t.y], remap[t.z]);
    if (w.x == kNone || w.y == kNone || w.z == kNone) continue;
    if (w.x == w.y || w.y == w.z || w.z == w.x) continue;
    out.triangles.push_back(w);
  }
  return out;
}

// Distance from the origin to the triangle (u0, u1, u2) of unit vectors: how near the light a
// far triangle at distance D comes, in units of D.
float origin_distance(const glm::vec3& u0, const glm::vec3& u1, const glm::vec3& u2) {
  // Equidistant ends: the nearest point of an edge is its midpoint.
  const float edges =
      0.5f * std::min({glm::length(u0 + u1), glm::length(u1 + u2), glm::length(u2 + u0)});
  glm::vec3 n = glm::cross(u1 - u0, u2 - u0);
  const float length = glm::length(n);
  if (!(length > 0.0f)) return edges;
  n /= length;
  const float plane = glm::dot(n, u0);
  const glm::vec3 foot = plane * n;
  const bool inside = glm::dot(glm::cross(u1 - u0, foot - u0), n) >= 0.0f &&
                      glm::dot(glm::cross(u2 - u1, foot - u1), n) >= 0.0f &&
                      glm::dot(glm::cross(u0 - u2, foot - u2), n) >= 0.0f;
  return inside ? std::abs(plane) : edges;
}

// One directed-edge use: low -> high (+1) or high -> low (-1), by a light-facing triangle?
struct EdgeUse {
  uint64_t key;
  int direction;
  bool lit;
};

// Every triangle's three edge uses, sorted by edge so that the uses of one edge are adjacent.
std::vector<EdgeUse> sorted_edge_uses(const std::vector<glm::uvec3>& triangles,
                                      const std::vector<bool>& lit) {
  std::vector<EdgeUse> uses;
  uses.reserve(3 * triangles.size());
  for (size_t k = 0; k < triangles.size(); ++k) {
    const glm::uvec3 t = triangles[k];
    const unsigned corner[3] = {t.x, t.y, t.z};
    for (int e = 0; e < 3; ++e) {
      const unsigned u = corner[e], v = corner[(e + 1) % 3];
      const uint64_t key = (uint64_t(std::min(u, v)) << 32) | std::max(u, v);
      uses.push_back({key, u < v ? 1 : -1, lit[k]});
    }
  }
  std::sort(uses.begin(), uses.end(),
            [](const EdgeUse& a, const EdgeUse& b) { return a.key < b.key; });
  return uses;
}

// What the edges of a welded mesh say: defects for the warning, silhouettes for the sides.
struct EdgeSurvey {
  int boundary = 0, shared = 0, misoriented = 0;
  // Directed silhouette edges, each repeated |net| times: the net of the light-facing uses,
  // as the prisms' walls on the edge cancel in pairs.
  std::vector<std::pair<unsigned, unsigned>> silhouette;
};

EdgeSurvey survey_edges(const std::vector<glm::uvec3>& triangles, const std::vector<bool>& lit) {
  const std::vector<EdgeUse> uses = sorted_edge_uses(triangles, lit);
  EdgeSurvey survey;
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    int direction_sum = 0, net = 0;
    for (; j < uses.size() && uses[j].key == uses[i].key; ++j) {
      direction_sum += uses[j].direction;
      if (uses[j].lit) net += uses[j].direction;
    }
    const size_t count = j - i;
    if (count == 1) ++survey.boundary;
    if (count > 2) ++survey.shared;
    if (count == 2 && direction_sum != 0) ++survey.misoriented;
    const unsigned low = static_cast<unsigned>(uses[i].key >> 32);
    const unsigned high = static_cast<unsigned>(uses[i].key & 0xFFFFFFFFu);
    for (int r = 0; r < std::abs(net); ++r)
      survey.silhouette.push_back(net > 0 ? std::make_pair(low, high) : std::make_pair(high, low));
    i = j;
  }
  return survey;
}

// The warning for an open or non-2-manifold mesh; empty when it is neither.
std::string defect_warning(const std::string& object, const EdgeSurvey& survey) {
  if (survey.boundary == 0 && survey.shared == 0 && survey.misoriented == 0) return {};
  std::string warning = "shadow volume: mesh '" + object + "' is open (" +
                        std::to_string(survey.boundary) + " boundary edges) or not 2-manifold (" +
                        std::to_string(survey.shared) + " edges shared by more than two triangles";
  if (survey.misoriented > 0)
    warning += ", " + std::to_string(survey.misoriented) + " edges whose triangles are wound alike";
  warning +=
      "): its shadow volume is wrong where those edges are on the silhouette (light through "
      "them onto the back of its triangles casts nothing)";
  return warning;
}

}  // namespace

ShadowVolume::ShadowVolume(const ShadowSettings& settings)
    : zfail_(settings.counting == VolumeCounting::kZfail), occluders_(settings.occluders) {}

uint64_t ShadowVolume::add_volume(const TriangleMesh& mesh, const std::string& object,
                                  glm::vec3 lower, glm::vec3 upper, unsigned& volume_id) {
  const TriangleMesh welded = weld(mesh);
  const std::vector<bool> lit = light_facing(welded);
  const EdgeSurvey edges = survey_edges(welded.triangles, lit);
  if (std::string warning = defect_warning(object, edges); !warning.empty())
    warnings_.push_back(std::move(warning));
  const float far = far_distance(welded, lit, lower, upper, object);
  const TriangleMesh volume = extrude(welded, lit, edges.silhouette, far);
  if (volume.triangles.empty()) return 0;
  volume_id = volumes_->add_triangles(volume);
  return volume.triangles.size();
}

std::vector<bool> ShadowVolume::light_facing(const TriangleMesh& welded) const {
  std::vector<bool> lit(welded.triangles.size(), false);
  for (size_t k = 0; k < welded.triangles.size(); ++k) {
    const glm::uvec3 t = welded.triangles[k];
    const glm::vec3 a = welded.positions[t.x], b = welded.positions[t.y], c = welded.positions[t.z];
    const glm::vec3 n = glm::cross(b - a, c - a);
    if (light_.directional) {
      lit[k] = glm::dot(n, -light_.direction) > 0.0f;
    } else {
      // A triangle through the light has an empty prism (and a vertex at it, no direction).
      if (a == light_.position || b == light_.position || c == light_.position) continue;
      lit[k] = glm::dot(n, light_.position - (a + b + c) / 3.0f) > 0.0f;
    }
  }
  return lit;
}

float ShadowVolume::far_distance(const TriangleMesh& welded, const std::vector<bool>& lit,
                                 glm::vec3 lower, glm::vec3 upper, const std::string& object) {
  if (light_.directional) return far_plane_offset(lower, upper);
  return far_radius(welded, lit, lower, upper, object);
}

float ShadowVolume::far_plane_offset(glm::vec3 lower, glm::vec3 upper) const {
  float reach = -kInfinity;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p = box_corner(lower, upper, corner);
    reach = std::max(reach, glm::dot(p, light_.direction));
  }
  const glm::vec3 size = upper - lower;
  return reach + std::max(0.5f * glm::length(size),
                          1e-3f * std::max({1.0f, max_abs(lower), max_abs(upper)}));
}

float ShadowVolume::far_radius(const TriangleMesh& welded, const std::vector<bool>& lit,
                               glm::vec3 lower, glm::vec3 upper, const std::string& object) {
  float reach = 0.0f;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p = box_corner(lower, upper, corner);
    reach = std::max(reach, glm::length(p - light_.position));
  }
  reach = std::max(reach, 1e-3f);
  float scale = std::max(2.0f, 1.5f / std::max(nearest_far_approach(welded, lit), 1e-30f));
  if (scale > kMaxFarScale) {
    scale = kMaxFarScale;
    warnings_.push_back("shadow volume: mesh '" + object +
                        "' has triangles spanning nearly 180 degrees from the light: its "
                        "volume ends inside the scene bounds");
  }
  return scale * reach;
}

float ShadowVolume::nearest_far_approach(const TriangleMesh& welded,
                                         const std::vector<bool>& lit) const {
  float nearest = 1.0f;
  for (size_t k = 0; k < welded.triangles.size(); ++k) {
    if (!lit[k]) continue;
    const glm::uvec3 t = welded.triangles[k];
    nearest =
        std::min(nearest, origin_distance(glm::normalize(welded.positions[t.x] - light_.position),
                                          glm::normalize(welded.positions[t.y] - light_.position),
                                          glm::normalize(welded.positions[t.z] - light_.position)));
  }
  return nearest;
}

glm::vec3 ShadowVolume::far_point(const glm::vec3& p, float far) const {
  if (light_.directional) return p + light_.direction * (far - glm::dot(p, light_.direction));
  return light_.position + far * glm::normalize(p - light_.position);
}

TriangleMesh ShadowVolume::extrude(const TriangleMesh& welded, const std::vector<bool>& lit,
                                   const std::vector<std::pair<unsigned, unsigned>>& silhouette,
                                   float far) const {
  TriangleMesh volume;
  // Each welded vertex is copied at most once to each end, when a face first uses it.
  std::vector<unsigned> near_index(welded.positions.size(), kNone),
      far_index(welded.positions.size(), kNone);
  auto near_vertex = [&](unsigned v) {
    if (near_index[v] == kNone) {
      near_index[v] = static_cast<unsigned>(volume.positions.size());
      volume.positions.push_back(welded.positions[v]);
    }
    return near_index[v];
  };
  auto far_vertex = [&](unsigned v) {
    if (far_index[v] == kNone) {
      far_index[v] = static_cast<unsigned>(volume.positions.size());
      volume.positions.push_back(far_point(welded.positions[v], far));
    }
    return far_index[v];
  };
  auto emit = [&](unsigned a, unsigned b, unsigned c) {
    const glm::vec3 n = glm::cross(volume.positions[b] - volume.positions[a],
                                   volume.positions[c] - volume.positions[a]);
    // Zero area (a side quad of an edge pointing at the light) has no crossings to count.
    if (all_finite(n) && glm::dot(n, n) > 0.0f) volume.triangles.push_back({a, b, c});
  };
  for (size_t k = 0; k < welded.triangles.size(); ++k) {
    if (!lit[k]) continue;
    const glm::uvec3 t = welded.triangles[k];
    emit(near_vertex(t.x), near_vertex(t.y), near_vertex(t.z));  // front cap
    emit(far_vertex(t.x), far_vertex(t.z), far_vertex(t.y));     // far cap, reversed
  }
  // The light-facing triangle walks a -> b; its wall walks b -> a, outwards.
  for (const auto& [a, b] : silhouette) {
    const unsigned na = near_vertex(a), nb = near_vertex(b);
    const unsigned fa = far_vertex(a), fb = far_vertex(b);
    emit(nb, na, fa);
    emit(nb, fa, fb);
  }
  return volume;
}

void ShadowVolume::build(const ShadowBuildContext& context) {
  volumes_ = std::make_unique<EmbreeScene>(context.device);
  volume_info_.clear();
  volume_of_.assign(context.shapes.size(), kNone);
  extra_primitives_ = 0;
  warnings_.clear();
  light_ = Light{};
  light_.directional = context.light.directional;
  light_.position = context.light.position;  // a rect light's centre (header)
  const float dir_length = glm::length(context.light.direction);
  if (dir_length > 0.0f && std::isfinite(dir_length))
    light_.direction = context.light.direction / dir_length;

  std::vector<bool> selected(context.shapes.size(), true);
  if (!occluders_.empty()) selected = select_objects(context.shapes, occluders_, "occluder");

  // World-space meshes first: the far distance needs bounds that hold every occluder.
  std::vector<std::shared_ptr<const TriangleMesh>> meshes(context.shapes.size());
  glm::vec3 lower = context.scene_lower, upper = context.scene_upper;
  if (!(lower.x <= upper.x && lower.y <= upper.y && lower.z <= upper.z)) {
    lower = glm::vec3(kInfinity);
    upper = glm::vec3(-kInfinity);
  }
  for (size_t id = 0; id < context.shapes.size(); ++id) {
    if (!selected[id] || !context.shapes[id]) continue;
    meshes[id] = context.shapes[id]->triangles();
    if (const TriangleMesh* mesh = meshes[id].get()) {
      for (const glm::vec3& p : mesh->positions) {
        if (!all_finite(p)) continue;
        lower = glm::min(lower, p);
        upper = glm::max(upper, p);
      }
    }
  }
  if (!(lower.x <= upper.x)) {  // nothing casts
    volumes_->commit();
    return;
  }
  for (size_t id = 0; id < context.shapes.size(); ++id) {
    const TriangleMesh* mesh = meshes[id].get();
    if (!mesh) continue;
    const Shape& shape = *context.shapes[id];
    unsigned volume_id = kNone;
    const uint64_t added = add_volume(*mesh, shape.object(), lower, upper, volume_id);
    if (added == 0) continue;
    volume_of_[id] = volume_id;
    if (volume_info_.size() <= volume_id) volume_info_.resize(volume_id + 1);
    volume_info_[volume_id] = {shape.knows_self_shadowing() ? &shape : nullptr};
    extra_primitives_ += added;
  }
  volumes_->commit();
}

bool ShadowVolume::counting_ray(const ShadingPoint& point, Ray& ray) const {
  if (!volumes_ || !all_finite(point.position) || !all_finite(point.view_origin)) return false;
  const glm::vec3 n = all_finite(point.geometric_normal) ? point.geometric_normal : glm::vec3(0.0f);
  // The shadow ray's origin (header): off the surface to the light's side.
  const glm::vec3 q = spawn_origin(point.position, n, to_light(point.position), point.spawn_offset);
  // Embree rejects rays starting beyond about 1.8e18; nothing is built out there.
  constexpr float kFarthest = 1e18f;
  if (!(max_abs(q) < kFarthest && max_abs(point.view_origin) < kFarthest)) return false;
  const glm::vec3 d = q - point.view_origin;
  const float length = glm::length(d);
  ray.tmin = 0.0f;
  if (!zfail_) {
    if (!(length > 0.0f) || !std::isfinite(length)) return false;  // the eye is the point
    ray.origin = point.view_origin;
    ray.direction = d / length;
    ray.tmax = length;
  } else {
    // W(q) does not depend on the direction; away from the eye is the usual one.
    ray.origin = q;
    ray.direction = length > 0.0f && std::isfinite(length) ? d / length : glm::vec3(0, -1, 0);
    ray.tmax = kInfinity;
  }
  return true;
}

int ShadowVolume::crossings_along(const Ray& ray, unsigned skip_geometry) const {
  thread_local std::vector<HitRecord> hits;
  volumes_->all_hits(ray, hits);
  int sum = 0;
  for (const HitRecord& hit : hits) {
    if (hit.geom_id == skip_geometry) continue;
    // Embree's geometric normal is cross(v1 - v0, v2 - v0): the outward normal as built.
    const float s = glm::dot(ray.direction, hit.geometric_normal);
    sum += s < 0.0f ? 1 : (s > 0.0f ? -1 : 0);
  }
  return zfail_ ? -sum : sum;
}

unsigned ShadowVolume::skipped_volume(const ShadingPoint& point) const {
  if (point.geometry_id < volume_of_.size()) {
    const unsigned v = volume_of_[point.geometry_id];
    if (v != kNone && volume_info_[v].exact) return v;
  }
  return kNone;
}

bool ShadowVolume::faces_away_exactly(const ShadingPoint& point) const {
  const unsigned v = skipped_volume(point);
  // Exact self-shadowing of the analytic surface, towards the light the volume uses.
  return v != kNone && volume_info_[v].exact->faces_away(point.position, to_light(point.position));
}

int ShadowVolume::crossing_count(const ShadingPoint& point) const {
  Ray ray;
  // Most rays cross no volume face at all: an occlusion query settles those without the
  // all-hits traversal (a count of zero).
  if (!counting_ray(point, ray) || !volumes_->occluded(ray)) return 0;
  return crossings_along(ray, skipped_volume(point));
}

float ShadowVolume::visibility_at(const ShadingPoint& point, const LightSample& /*sample*/,
                                  ShadowQueryStats& /*stats*/) const {
  if (!volumes_ || !all_finite(point.position)) return 1.0f;
  if (faces_away_exactly(point)) return 0.0f;
  return crossing_count(point) == 0 ? 1.0f : 0.0f;
}

void ShadowVolume::visibility(std::span<const ShadingPoint> points,
                              std::span<const LightSample> /*samples*/, std::span<float> visible,
                              ShadowQueryStats& /*stats*/) const {
  // visibility_at's steps, with the occlusion pre-tests of the whole span traced as packets.
  thread_local std::vector<Ray> rays;
  thread_local std::vector<uint32_t> which;
  thread_local std::vector<uint8_t> crossed;
  std::fill(visible.begin(), visible.end(), 1.0f);
  if (!volumes_) return;  // nothing casts
  rays.clear();
  which.clear();
  for (size_t i = 0; i < points.size(); ++i) {
    if (!all_finite(points[i].position)) continue;
    if (faces_away_exactly(points[i])) {
      visible[i] = 0.0f;
      continue;
    }
    Ray ray;
    if (!counting_ray(points[i], ray)) continue;
    rays.push_back(ray);
    which.push_back(uint32_t(i));
  }
  if (rays.empty()) return;
  crossed.resize(rays.size());
  volumes_->occluded_batch(rays, crossed);
  for (size_t k = 0; k < rays.size(); ++k) {
    if (!crossed[k]) continue;
    const uint32_t i = which[k];
    if (crossings_along(rays[k], skipped_volume(points[i])) != 0) visible[i] = 0.0f;
  }
}

TechniqueStats ShadowVolume::stats() const {
  TechniqueStats s;
  s.memory_bytes = (volumes_ ? volumes_->memory_bytes() : 0) +
                   volume_info_.capacity() * sizeof(Volume) +
                   volume_of_.capacity() * sizeof(unsigned);
  s.extra_primitives = extra_primitives_;
  s.warnings = warnings_;
  return s;
}

}  // namespace mapray
