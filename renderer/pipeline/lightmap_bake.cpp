#include "renderer/pipeline/lightmap_bake.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "renderer/core/sampling.h"
#include "renderer/lights/reaching_samples.h"
#include "shadows/shadow_technique.h"

namespace mapray {

namespace {

// The seed of every luxel's streams (a bake does not depend on the scene's render seed, so that
// a frame sequence that changes it keeps its maps).
constexpr uint64_t kLuxelSeed = 0x6c75786c;

// A light's own stream in every luxel, by its name (FNV-1a): what one light draws never shifts
// another's draws, so a light whose sample count changes leaves the others' contributions as
// they were.
uint64_t light_stream(const std::string& name) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : name) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
  return h | 1u;  // never stream 0, the points'
}

struct LuxelRow {
  uint32_t chart;
  int y;
};

class LuxelBaker {
 public:
  LuxelBaker(const LightMap& map, std::span<const Light* const> lights,
             const LightMapBakeSettings& settings)
      : map_(map), lights_(lights), settings_(settings) {
    for (const Light* light : lights) streams_.push_back(light_stream(light->name()));
  }

  // Luxel (x, y) of `chart`'s points: one jittered in each of its samples^2 strata, clamped
  // onto the chart.
  void points(const LightMapChart& chart, int x, int y, std::vector<glm::vec3>& out) const {
    const int n = settings_.samples;
    Rng rng(map_.index(chart, x, y), 0, kLuxelSeed);
    out.resize(size_t(n) * size_t(n));
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const glm::vec2 jitter = rng.next_2d();
        const glm::vec2 cell = (glm::vec2(x, y) + (glm::vec2(i, j) + jitter) / float(n));
        out[size_t(j) * n + i] = map_.atlas().surface_point(chart, cell * chart.luxel_size);
      }
    }
  }

  // Light l's mean irradiance over the luxel's points, from its own stream.
  glm::vec3 irradiance(const LightMapChart& chart, size_t luxel, size_t l,
                       std::span<const glm::vec3> at, ShadowQueryStats& stats) const {
    const Light& light = *lights_[l];
    const ShadowTechnique& shadow = light.shadow();
    Rng rng(luxel, streams_[l], kLuxelSeed);
    const glm::vec3 n = chart.normal;
    glm::vec3 sum(0.0f);
    for (const glm::vec3& q : at) {
      ShadingPoint point;
      point.position = q;
      point.geometric_normal = point.shading_normal = n;
      point.geometry_id = settings_.geometry_id;
      point.spawn_offset = spawn_offset(q, 0.0f);
      point.view_origin = settings_.view_origin;
      visit_reaching_samples(
          light, q, n, n, [&] { return rng.next_2d(); },
          [&](const LightAnswer& answer, float cosine) {
            const float v = shadow.visibility(point, answer.sample, stats);
            if (v > 0.0f) sum += answer.weight * (cosine * v);
            return true;
          });
    }
    return sum / float(at.size());
  }

 private:
  const LightMap& map_;
  std::span<const Light* const> lights_;
  const LightMapBakeSettings& settings_;
  std::vector<uint64_t> streams_;  // light_stream() of each light
};

// Where a light can add anything, from what shadow techniques know of it (shadow_light()): it
// says no only where its light provably adds exactly nothing, so that a luxel it cannot reach
// keeps the value a full re-bake would give it.
class LightReach {
 public:
  explicit LightReach(const Light& light) : light_(light.shadow_light()) {
    const float widest = light_.cone_half_angle_rad + kAngleMargin;
    cos_cone_ = std::cos(widest), sin_cone_ = std::sin(widest);
  }

  // Whether it can light the chart's plane at all: a light behind the plane (its position, all
  // of an area's corners, or a direction along it) gives every point of it a cosine <= 0; an
  // area light the whole chart lies behind cannot reach it either.
  // `corners`: of the chart's triangles, which every point it bakes lies on.
  bool may_light(const LightMapChart& chart, std::span<const glm::vec3> corners) const {
    const glm::vec3& n = chart.normal;
    if (light_.directional) return glm::dot(n, -light_.direction) > -kCosineMargin;
    const float scale = 1.0f + max_abs(light_.position) + max_abs(chart.origin);
    const float margin = kPlaneMargin * scale;
    if (!light_.has_area()) return glm::dot(n, light_.position - chart.origin) > -margin;
    bool light_in_front = false, chart_in_front = false;
    for (const glm::vec2 s :
         {glm::vec2(-0.5f), glm::vec2(0.5f, -0.5f), glm::vec2(-0.5f, 0.5f), glm::vec2(0.5f)}) {
      const glm::vec3 corner = light_.position + s.x * light_.edge_u + s.y * light_.edge_v;
      light_in_front |= glm::dot(n, corner - chart.origin) > -margin;
    }
    for (const glm::vec3& corner : corners)
      chart_in_front |= glm::dot(light_.direction, corner - light_.position) > -margin;
    return light_in_front && chart_in_front;
  }
  // Whether it can reach a point within radius of centre: not outside a spot's cone. The ball
  // subtends a half-angle phi (sin phi = radius / d) from the apex; it meets the cone when the
  // angle to its centre is at most the cone's plus phi, compared as cosines.
  bool may_reach(const glm::vec3& centre, float radius) const {
    if (!light_.has_cone()) return true;
    const glm::vec3 v = centre - light_.position;
    const float d = glm::length(v);
    if (!(d > radius)) return true;
    const float sin_phi = radius / d, cos_phi = std::sqrt(1.0f - sin_phi * sin_phi);
    const float cos_widest = cos_cone_ * cos_phi - sin_cone_ * sin_phi;  // cos(cone + phi)
    if (cos_cone_ * sin_phi + sin_cone_ * cos_phi < 0.0f) return true;   // cone + phi past pi
    return glm::dot(v, light_.direction) >= d * cos_widest;
  }

 private:
  static constexpr float kCosineMargin = 1e-6f;
  static constexpr float kPlaneMargin = 1e-4f;
  static constexpr float kAngleMargin = 1e-3f;
  ShadowLight light_;
  float cos_cone_ = 1.0f, sin_cone_ = 0.0f;  // of the cone's half-angle and its margin
};

// The corners of a chart's triangles (and of its rectangle).
void chart_corners(const TriangleMesh& mesh, const LightMapChart& chart,
                   std::vector<glm::vec3>& out) {
  out.clear();
  for (uint32_t t : chart.triangles)
    for (int k = 0; k < 3; ++k) out.push_back(mesh.positions[mesh.triangles[t][k]]);
  // A rectangle chart's points lie on its rectangle, which may reach past its triangles.
  if (chart.rectangle) {
    for (glm::vec2 s : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(0, 1), glm::vec2(1, 1)})
      out.push_back(chart.origin + s.x * chart.extent.x * chart.axis_u +
                    s.y * chart.extent.y * chart.axis_v);
  }
}

// What a partial re-bake does with one light's layer: copy it whole (the light did not change),
// bake it whole (unchanged, yet the previous map has no layer of it), or bake the luxels the
// light can reach as it was or as it is and copy the others (zero for a light that is new).
class LayerPlan {
 public:
  enum Kind { kCopy, kBake, kCull };

  LayerPlan(const Light& light, const LightMapRebake& rebake, const LightMapAtlas& atlas) {
    const std::vector<LightMapChart>& charts = atlas.charts();
    previous_ = rebake.previous;
    previous_layer_ = previous_->layer_of(light.name());
    for (const auto* list : {&rebake.before, &rebake.after})
      for (const Light* changed : *list)
        if (changed->name() == light.name()) reaches_.emplace_back(*changed);
    if (reaches_.empty()) {
      // Unchanged: its layer as it was, or (not one the previous map held) baked whole.
      kind_ = previous_layer_ == LightMap::kNoLayer ? kBake : kCopy;
      return;
    }
    kind_ = kCull;
    chart_reaches_.resize(charts.size());
    std::vector<glm::vec3> corners;
    for (size_t c = 0; c < charts.size(); ++c) {
      // Every point a chart's luxels bake lies on its triangles: inside one ball around their
      // corners, and a cone that misses the ball skips the chart.
      const LightMapChart& chart = charts[c];
      chart_corners(atlas.mesh(), chart, corners);
      glm::vec3 centre(0.0f);
      for (const glm::vec3& p : corners) centre += p;
      centre /= float(corners.size());
      float radius = 0.0f;
      for (const glm::vec3& p : corners) radius = std::max(radius, glm::length(p - centre));
      radius = radius * 1.001f + 1e-6f;
      for (size_t r = 0; r < reaches_.size(); ++r)
        if (reaches_[r].may_light(chart, corners) && reaches_[r].may_reach(centre, radius))
          chart_reaches_[c].push_back(r);
    }
  }
  Kind kind() const { return kind_; }
  // The previous bake's value of this light's layer at a luxel: zero for a light it did not
  // hold (a light that is new cannot have lit it).
  glm::vec3 previous(size_t luxel) const {
    if (previous_layer_ == LightMap::kNoLayer) return glm::vec3(0.0f);
    return previous_->at(luxel, previous_layer_);
  }
  bool chart_may_change(uint32_t chart) const { return !chart_reaches_[chart].empty(); }
  // Whether the light, as it was or is, may reach a point within radius of centre on the chart.
  bool may_change(uint32_t chart, const glm::vec3& centre, float radius) const {
    for (size_t r : chart_reaches_[chart])
      if (reaches_[r].may_reach(centre, radius)) return true;
    return false;
  }

 private:
  Kind kind_ = kBake;
  const LightMap* previous_ = nullptr;
  size_t previous_layer_ = LightMap::kNoLayer;
  std::vector<LightReach> reaches_;
  std::vector<std::vector<size_t>> chart_reaches_;
};

// A ball around every point luxel (x, y) bakes: of a rectangle chart, around its square
// clamped onto the chart; otherwise around the points themselves.
void luxel_ball(const LightMapChart& chart, int x, int y, std::span<const glm::vec3> points,
                glm::vec3& centre, float& radius) {
  if (chart.rectangle) {
    const glm::vec2 lo =
        glm::clamp(glm::vec2(x, y) * chart.luxel_size, glm::vec2(0.0f), chart.extent);
    const glm::vec2 hi =
        glm::clamp(glm::vec2(x + 1, y + 1) * chart.luxel_size, glm::vec2(0.0f), chart.extent);
    const glm::vec2 mid = 0.5f * (lo + hi);
    centre = chart.origin + mid.x * chart.axis_u + mid.y * chart.axis_v;
    radius = 0.5f * glm::length(hi - lo) * (1.0f + 1e-4f) + 1e-6f;
    return;
  }
  centre = glm::vec3(0.0f);
  for (const glm::vec3& q : points) centre += q;
  centre /= float(points.size());
  radius = 0.0f;
  for (const glm::vec3& q : points) radius = std::max(radius, glm::length(q - centre));
  radius = radius * (1.0f + 1e-4f) + 1e-6f;
}

}  // namespace

LightMapBakeStats bake_light_map(LightMap& map, std::span<const Light* const> lights,
                                 const LightMapBakeSettings& settings,
                                 const LightMapRebake* rebake) {
  const auto start = std::chrono::steady_clock::now();
  constexpr int g = LightMapAtlas::kGutter;
  const std::vector<LightMapChart>& charts = map.atlas().charts();
  const LightMapAtlas& atlas = map.atlas();
  // A chart's rows with its gutter, or a file layout's atlas rows (chart kNoChart: each texel's
  // owner says).
  std::vector<LuxelRow> rows;
  if (atlas.file_layout()) {
    for (int y = 0; y < atlas.height(); ++y) rows.push_back({LightMapAtlas::kNoChart, y});
  } else {
    for (uint32_t c = 0; c < charts.size(); ++c)
      for (int y = -g; y < charts[c].luxels.y + g; ++y) rows.push_back({c, y});
  }
  LightMapBakeStats stats;
  stats.luxels = atlas.baked_luxel_count();
  std::vector<LayerPlan> plans;
  if (rebake) {
    for (const Light* light : lights) plans.emplace_back(*light, *rebake, atlas);
  }
  const auto plan = [&](size_t l) { return plans.empty() ? LayerPlan::kBake : plans[l].kind(); };
  const LuxelBaker baker(map, lights, settings);
  std::atomic<uint64_t> baked{0}, rays{0};
  tbb::task_arena arena(settings.threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, rows.size()), [&](const auto& range) {
      std::vector<glm::vec3> points;
      ShadowQueryStats shadow_stats;
      uint64_t baked_here = 0;
      // Bakes the luxel (x, y) of chart c: the layers the plan asks for.
      const auto bake_luxel = [&](uint32_t c, int x, int y) {
        const LightMapChart& chart = charts[c];
        const size_t luxel = map.index(chart, x, y);
        bool have_points = false, have_ball = false, any = false;
        glm::vec3 centre(0.0f);
        float radius = 0.0f;
        for (size_t l = 0; l < lights.size(); ++l) {
          const LayerPlan::Kind kind = plan(l);
          if (kind == LayerPlan::kCopy) {
            map.at(luxel, l) = plans[l].previous(luxel);
            continue;
          }
          if (kind == LayerPlan::kCull) {
            bool may_change = plans[l].chart_may_change(c);
            if (may_change) {
              if (!chart.rectangle && !have_points)
                baker.points(chart, x, y, points), have_points = true;
              if (!have_ball) luxel_ball(chart, x, y, points, centre, radius), have_ball = true;
              may_change = plans[l].may_change(c, centre, radius);
            }
            if (!may_change) {
              map.at(luxel, l) = plans[l].previous(luxel);
              continue;
            }
          }
          if (!have_points) baker.points(chart, x, y, points), have_points = true;
          map.at(luxel, l) = baker.irradiance(chart, luxel, l, points, shadow_stats);
          any = true;
        }
        baked_here += any ? 1 : 0;
      };
      for (size_t r = range.begin(); r != range.end(); ++r) {
        const int y = rows[r].y;
        if (rows[r].chart == LightMapAtlas::kNoChart) {
          for (int x = 0; x < atlas.width(); ++x)
            if (atlas.owner(x, y) != LightMapAtlas::kNoChart) bake_luxel(atlas.owner(x, y), x, y);
          continue;
        }
        for (int x = -g; x < charts[rows[r].chart].luxels.x + g; ++x)
          bake_luxel(rows[r].chart, x, y);
      }
      baked += baked_here;
      rays += shadow_stats.rays;
    });
  });
  stats.baked = baked;
  stats.shadow_rays = rays;
  stats.bake_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

}  // namespace mapray
