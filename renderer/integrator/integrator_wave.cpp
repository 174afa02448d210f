// The integrator's waves: paths started per block of pixels, traced as batches depth by depth,
// and summed into their pixels in sample order (integrator.h).
#include <algorithm>
#include <cmath>
#include <optional>

#include "renderer/integrator/block_film.h"
#include "renderer/integrator/integrator.h"
#include "renderer/integrator/path_wave.h"
#include "textures/environment/environment_map.h"

namespace mapray {

namespace {

// The texture lookup at a hit: its footprint, and its object-space point when asked for.
TextureQuery texture_query(const SurfaceHit& hit, HitFields fields, glm::vec2 to_footprint_centre) {
  TextureQuery query;
  query.to_footprint_centre = to_footprint_centre;
  query.uv = hit.uv;
  query.duv_dx = hit.duv_dx;
  query.duv_dy = hit.duv_dy;
  query.p = hit.position;
  query.dp_dx = hit.dp.dp_dx;
  query.dp_dy = hit.dp.dp_dy;
  if ((fields & kHitObjectPoint) && hit.shape) {
    const glm::mat3 object_from_world(hit.shape->object_from_world());
    query.p_object = hit.object_point;
    query.dp_object_dx = object_from_world * hit.dp.dp_dx;
    query.dp_object_dy = object_from_world * hit.dp.dp_dy;
    query.object_from_world = &hit.shape->object_from_world();
  }
  return query;
}

// Runs of consecutive paths in [0, count) for which take(i) holds and key(i) is the same:
// visit(first, end) for each, in order.
template <typename Take, typename Key, typename Visit>
void for_each_run(size_t count, Take&& take, Key&& key, Visit&& visit) {
  size_t i = 0;
  while (i < count) {
    if (!take(i)) {
      ++i;
      continue;
    }
    size_t end = i + 1;
    while (end < count && take(end) && key(end) == key(i)) ++end;
    visit(i, end);
    i = end;
  }
}

}  // namespace

int Integrator::block_pixels(const PixelRect& block, glm::ivec2* pixels) {
  int n = 0;
  for (int py = block.y0; py < block.y1; py += kPacketBlockSize)
    for (int px = block.x0; px < block.x1; px += kPacketBlockSize)
      for (int y = py; y < std::min(py + kPacketBlockSize, block.y1); ++y)
        for (int x = px; x < std::min(px + kPacketBlockSize, block.x1); ++x) pixels[n++] = {x, y};
  return n;
}

void Integrator::render_block(const glm::ivec2* pixels, int count, float* const* outs,
                              SampleRange range, std::vector<PixelSums>* const* node_outs,
                              RayCounts& counts, RayLog* log) const {
  static_assert(kBlockSize * kBlockSize <= BlockFilm::kMaxPixels);
  // One wave and one block film per thread, their storage kept from block to block.
  thread_local PathWave wave;
  thread_local BlockFilm film;
  wave.laps.start(time_stages_ ? &counts.stages : nullptr);
  wave.pixels.assign(pixels, pixels + count);
  film.start(count, channel_count());
  std::vector<PixelSums> nodes[kBlockSize * kBlockSize];  // per pixel: its closed chunks
  const int spp = scene_.render.spp;
  // Waves end at chunk boundaries, so a chunk's waves (and packets) are the same whichever
  // range of samples it is rendered in; with spp <= kSampleChunk nothing is cut.
  const int per_wave = std::clamp(kWavePaths / count, 1, spp);
  for (int s0 = range.begin; s0 < range.end;) {
    const int chunk_end = (s0 / kSampleChunk + 1) * kSampleChunk;
    const int s1 = std::min({range.end, s0 + per_wave, chunk_end});
    trace_wave(wave, s0, s1, counts, log);
    add_wave_to_pixels(wave, range.begin, film, nodes, counts);
    wave.laps.end(Stage::kFilm);
    s0 = s1;
  }
  const int last_chunk = (range.end - 1) / kSampleChunk;
  const bool one_chunk = range.begin / kSampleChunk == last_chunk;
  if (!node_outs && one_chunk) {
    // The common case, spp <= kSampleChunk: the one chunk's sums are the pixel's.
    film.finish(finish_, outs);
    wave.laps.end(Stage::kFilm);
    return;
  }
  const std::vector<SampleNode> targets =
      node_outs ? sample_range_nodes(range, spp) : std::vector{sample_tree_root(spp)};
  for (int i = 0; i < count; ++i) {
    close_chunk(film, i, nodes[i], last_chunk);
    if (node_outs) {
      node_outs[i]->clear();
      for (const SampleNode& target : targets) node_outs[i]->push_back(node_sums(nodes[i], target));
      continue;
    }
    film.put(i, node_sums(nodes[i], targets[0]));
  }
  if (!node_outs) film.finish(finish_, outs);
  wave.laps.end(Stage::kFilm);
}

void Integrator::close_chunk(BlockFilm& film, int pixel, std::vector<PixelSums>& nodes,
                             int chunk) const {
  nodes.push_back(film.take(pixel, {0, chunk}));
  // Siblings become their parent as soon as both are closed (a binary counter), so a pixel holds
  // about two nodes per level.
  for (size_t n = nodes.size(); n >= 2; n = nodes.size()) {
    const SampleNode left = nodes[n - 2].node, right = nodes[n - 1].node;
    if (left.level != right.level || left.index % 2 != 0 || right.index != left.index + 1) break;
    PixelSums parent = add_pixel_sums(nodes[n - 2], nodes[n - 1]);
    parent.node = {left.level + 1, left.index / 2};
    nodes.resize(n - 2);
    nodes.push_back(std::move(parent));
  }
}

PixelSums Integrator::node_sums(const std::vector<PixelSums>& nodes, SampleNode target) const {
  std::vector<SampleNode> closed;
  for (const PixelSums& node : nodes) closed.push_back(node.node);
  std::optional<PixelSums> sum = sum_sample_node<PixelSums>(
      closed, scene_.render.spp, target, [&](size_t i) { return nodes[i]; }, add_pixel_sums);
  // Every chunk of the range was closed, and a target is a node of the range.
  sum->node = target;
  return *sum;
}

void Integrator::trace_wave(PathWave& wave, int s0, int s1, RayCounts& counts, RayLog* log) const {
  start_paths(wave, s0, s1);
  wave.laps.end(Stage::kGenerate);
  for (int depth = 0;; ++depth) {
    wave.active.clear();
    for (uint32_t i = 0; i < wave.paths.size(); ++i)
      if (wave.paths[i].tracing) wave.active.push_back(i);
    if (wave.active.empty()) return;
    (depth == 0 ? counts.camera : counts.reflection) += wave.active.size();
    trace_active(wave, log);
    wave.laps.end(Stage::kTrace);
    end_missed_paths(wave);
    wave.laps.end(Stage::kMiss);
    fill_hits(wave);
    wave.laps.end(Stage::kFill);
    shade_hits(wave, depth);
    wave.laps.end(Stage::kShade);
    light_diffuse_paths(wave, depth, counts, log);  // its own laps: light, shadow
    bounce_mirror_paths(wave, depth);
    wave.laps.end(Stage::kBounce);
  }
}

void Integrator::start_paths(PathWave& wave, int s0, int s1) const {
  const size_t pixels = wave.pixels.size();
  const size_t count = pixels * static_cast<size_t>(s1 - s0);
  wave.paths.resize(count);
  wave.traced.resize(count);
  wave.hits.resize(count);
  wave.shading.resize(count);
  wave.queries.resize(count);
  wave.found.resize(count);
  // Only a primary hit's fields are read, and every light writes its sums of a shaded one.
  wave.primary.resize(count);
  wave.light_sums.resize(count * 2 * scene_.lights.size());
  // Three tight passes rather than one long one, so that the processor overlaps the paths'
  // divisions and square roots: streams and film points, camera rays, footprints.
  wave.film.resize(count);
  size_t i = 0;
  const uint64_t width = static_cast<uint64_t>(scene_.render.width);
  for (int s = s0; s < s1; ++s) {
    const uint64_t sample_key = rng_seed_.sample_key(static_cast<uint64_t>(s));
    for (size_t p = 0; p < pixels; ++p, ++i) {
      PathWave::Path& path = wave.paths[i];
      const glm::ivec2 pixel = wave.pixels[p];
      path.pixel = static_cast<int>(p);
      path.sample = s;
      const uint64_t pixel_index = static_cast<uint64_t>(pixel.y) * width + pixel.x;
      path.rng = Rng(pixel_index, sample_key, rng_seed_);
      const glm::vec2 jitter = path.rng.next_2d();
      wave.film[i] = glm::vec2(pixel) + stratified_sample(s, strata_, jitter);
      path.to_centre = glm::vec2(0.5f) - jitter;
      path.throughput = glm::vec3(1.0f);
      path.radiance = glm::vec3(0.0f);
      path.tracing = true;
      path.mirror_in_mirror = false;
      wave.primary[i].hit = false;
    }
  }
  // The record is Embree's to fill; a footprint is set only when asked for.
  for (i = 0; i < count; ++i) {
    TracedRay& traced = wave.traced[i];
    scene_.camera->generate(wave.film[i].x, wave.film[i].y, traced.ray);
    traced.diff.valid = false;
    traced.cone.valid = false;
  }
  if (!needs_footprint_) return;
  // Footprints are the sample's stratum, not the whole pixel (else N samples blur N-fold).
  const glm::vec2 stratum = 1.0f / glm::vec2(strata_);
  for (i = 0; i < count; ++i) {
    TracedRay& traced = wave.traced[i];
    camera_footprint(traced.ray, wave.film[i], stratum, traced.diff, traced.cone);
  }
}

void Integrator::trace_active(PathWave& wave, RayLog* log) const {
  // Loaded into packets from the paths' own records and their hits written back in place.
  scene_.scene->intersect_traced(wave.traced, wave.active);
  if (log) {
    wave.batch_rays.resize(wave.active.size());
    for (size_t k = 0; k < wave.active.size(); ++k)
      wave.batch_rays[k] = wave.traced[wave.active[k]].ray;
    log->add(wave.batch_rays, false);
  }
  std::fill(wave.found.begin(), wave.found.end(), 0);
  for (const uint32_t i : wave.active)
    wave.found[i] = wave.traced[i].record.geom_id != RTC_INVALID_GEOMETRY_ID;
}

namespace {

// The angle a ray's footprint spans: its cone's spread, or the largest change of its
// direction per pixel step; 0 when it has neither.
float footprint_angle(const TracedRay& traced) {
  if (traced.diff.valid) {
    return std::max(glm::length(traced.diff.ddirection_dx), glm::length(traced.diff.ddirection_dy));
  }
  return traced.cone.valid ? std::abs(traced.cone.spread) : 0.0f;
}

}  // namespace

void Integrator::end_missed_paths(PathWave& wave) const {
  for (const uint32_t i : wave.active) {
    PathWave::Path& path = wave.paths[i];
    const TracedRay& traced = wave.traced[i];
    glm::vec3 emitted(0.0f);
    const float t = wave.found[i] ? traced.record.t : kInfinity;
    if (!visible_lights_.empty() && nearest_emission(traced.ray, t, emitted)) {
      path.radiance = path.radiance + path.throughput * emitted;
    } else if (!wave.found[i]) {  // out of the scene: its surroundings
      const glm::vec3 surroundings =
          scene_.environment
              ? scene_.environment->lookup(traced.ray.direction, footprint_angle(traced))
              : scene_.render.background;
      path.radiance = path.radiance + path.throughput * surroundings;
    } else {
      continue;
    }
    path.tracing = false;
    wave.found[i] = 0;
  }
}

inline void Integrator::start_hit(const TracedRay& traced, SurfaceHit& hit) const {
  // Fresh: a shape writes only what it computes (a flat mesh no normal change, a mesh without
  // uv no uv), and a wave's slot last held another path's hit.
  hit = SurfaceHit{};
  hit.ray_origin = traced.ray.origin;
  hit.geometry_id = traced.record.geom_id;
  hit.material = scene_.geometry_material[hit.geometry_id];
}

void Integrator::fill_hit(const TracedRay& traced, SurfaceHit& hit) const {
  start_hit(traced, hit);
  scene_.shapes[hit.geometry_id]->fill({&traced, 1}, hit_fields_[hit.material], {&hit, 1});
}

void Integrator::fill_hits(PathWave& wave) const {
  // Each run of consecutive hits on one shape is filled as one span.
  for_each_run(
      wave.paths.size(), [&](size_t i) { return wave.found[i] != 0; },
      [&](size_t i) { return wave.traced[i].record.geom_id; },
      [&](size_t first, size_t end) {
        for (size_t i = first; i < end; ++i) start_hit(wave.traced[i], wave.hits[i]);
        const SurfaceHit& hit = wave.hits[first];
        scene_.shapes[hit.geometry_id]->fill({wave.traced.data() + first, end - first},
                                             hit_fields_[hit.material],
                                             {wave.hits.data() + first, end - first});
      });
}

glm::vec2 Integrator::footprint_offset(const PathWave& wave, size_t i, int depth,
                                       bool cones) const {
  // A differential's steps follow the pixel's axes, so the sample's offset in the stratum
  // carries over to the footprint; a cone's must be found (camera rays only: after a bounce
  // the cone is centred on the sample).
  const TracedRay& traced = wave.traced[i];
  const PathWave::Path& path = wave.paths[i];
  glm::vec2 offset(0.0f);
  if (traced.diff.valid) offset = path.to_centre;
  if (traced.cone.valid && depth == 0 && cones) {
    const glm::vec2 centre = glm::vec2(wave.pixels[path.pixel]) +
                             stratified_sample(path.sample, strata_, glm::vec2(0.5f));
    offset = cone_footprint_centre(wave.hits[i], centre);
  }
  return offset;
}

void Integrator::shade_hits(PathWave& wave, int depth) const {
  for_each_run(
      wave.paths.size(), [&](size_t i) { return wave.found[i] != 0; },
      [&](size_t i) { return wave.hits[i].material; },
      [&](size_t first, size_t end) {
        const int m = wave.hits[first].material;
        const HitFields fields = hit_fields_[m];
        const size_t n = end - first;
        std::span<const TextureQuery> queries;
        if (fields) {
          for (size_t i = first; i < end; ++i) {
            const glm::vec2 offset = footprint_offset(wave, i, depth, (fields & kHitUv) != 0);
            wave.queries[i] = texture_query(wave.hits[i], fields, offset);
          }
          queries = {wave.queries.data() + first, n};
        }
        // Fresh too: a material sets only what applies (an untextured one no level).
        std::fill(wave.shading.begin() + first, wave.shading.begin() + end, Shading{});
        scene_.materials[m]->shade({wave.hits.data() + first, n}, queries, depth == 0,
                                   {wave.shading.data() + first, n});
        if (depth > 0 || colour_only_) return;
        for (size_t i = first; i < end; ++i) {
          PathWave::Primary& primary = wave.primary[i];
          const Shading& shading = wave.shading[i];
          primary.hit = true;
          primary.t = wave.hits[i].t;
          primary.normal = wave.hits[i].shading_normal;
          primary.shaded = shading.scattering == Scattering::kDiffuse;
          primary.textured = primary.shaded && shading.textured;
          primary.level = shading.level;
        }
      });
}

void Integrator::bounce_mirror_paths(PathWave& wave, int depth) const {
  std::vector<uint32_t>& turning = wave.turning;
  turning.clear();
  for (const uint32_t i : wave.active) {
    PathWave::Path& path = wave.paths[i];
    if (!path.tracing) continue;  // ended by a miss, a light or direct lighting
    path.tracing = false;
    // Still tracing at depth 1: the camera ray's mirror reflected a mirror.
    path.mirror_in_mirror |= depth == 1;
    if (depth >= scene_.render.max_depth) continue;
    path.throughput *= wave.shading[i].reflectance;
    if (path.throughput != glm::vec3(0.0f)) turning.push_back(i);
  }
  // Each run of paths on one material turns its rays in one call.
  for_each_run(
      turning.size(), [](size_t) { return true; },
      [&](size_t k) { return wave.shading[turning[k]].material; },
      [&](size_t first, size_t end) {
        wave.shading[turning[first]].material->scatter(
            wave.hits, {turning.data() + first, end - first}, wave.traced);
      });
  for (const uint32_t i : turning) {
    PathWave::Path& path = wave.paths[i];
    const Shading& shading = wave.shading[i];
    const TracedRay& traced = wave.traced[i];
    if (shading.environment) {  // looked up instead of traced: the path ends here
      path.radiance =
          path.radiance + path.throughput * shading.environment->lookup(traced.ray.direction,
                                                                        footprint_angle(traced));
      continue;
    }
    path.tracing = true;
  }
}

void Integrator::add_wave_to_pixels(const PathWave& wave, int range_begin, BlockFilm& film,
                                    std::vector<PixelSums>* nodes, RayCounts& counts) const {
  const size_t lights = scene_.lights.size();
  const size_t pixels = wave.pixels.size();
  double* const red = film.radiance(0);
  double* const green = film.radiance(1);
  double* const blue = film.radiance(2);
  int* const hits = film.primary_hits();
  int* const shaded = film.shaded();
  int* const textured = film.textured();
  // A colour-only film sums no other channel.
  const auto sums = [&](int c) { return colour_only_ ? nullptr : film.channel(c); };
  float* const depth = sums(kDepth);
  float* const nx = sums(kNormalX);
  float* const ny = sums(kNormalY);
  float* const nz = sums(kNormalZ);
  float* const lod = sums(kLod);
  float* const mirror = scene_.mirror_channel ? sums(channel_count() - 1) : nullptr;
  // Sample-major, a sample's paths in pixel order: every pixel receives its samples in order.
  for (size_t first = 0; first < wave.paths.size(); first += pixels) {
    const int sample = wave.paths[first].sample;
    if (sample % kSampleChunk == 0 && sample != range_begin) {
      for (size_t p = 0; p < pixels; ++p)
        close_chunk(film, static_cast<int>(p), nodes[p], sample / kSampleChunk - 1);
    }
    for (size_t p = 0; p < pixels; ++p) {
      const size_t i = first + p;
      const PathWave::Path& path = wave.paths[i];
      // Each sample is clamped to the float maximum (a NaN one, a defect, counts as black);
      // their sum is taken in double so that even spp samples of that maximum do not overflow.
      if (glm::any(glm::isnan(path.radiance))) {
        ++counts.nan_samples;
      } else {
        const glm::vec3 radiance = glm::min(path.radiance, glm::vec3(kMaxRadiance));
        red[p] += static_cast<double>(radiance.x);
        green[p] += static_cast<double>(radiance.y);
        blue[p] += static_cast<double>(radiance.z);
      }
      if (colour_only_) continue;
      const PathWave::Primary& primary = wave.primary[i];
      if (!primary.hit) continue;
      if (mirror) mirror[p] += path.mirror_in_mirror ? 1.0f : 0.0f;
      ++hits[p];
      depth[p] += primary.t;
      nx[p] += primary.normal.x;
      ny[p] += primary.normal.y;
      nz[p] += primary.normal.z;
      if (!primary.shaded) continue;
      ++shaded[p];
      if (primary.textured) {
        ++textured[p];
        lod[p] += primary.level;
      }
      const float* light_sums = wave.light_sums.data() + i * 2 * lights;
      for (size_t l = 0; l < 2 * lights; ++l) film.channel(kFirstLight + l)[p] += light_sums[l];
    }
  }
}

}  // namespace mapray
