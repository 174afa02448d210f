// Direct lighting plus perfect-mirror bounces, traced and shaded in waves: a block of pixels
// times a range of their samples (path_wave.h). Camera rays go to Embree as coherent 16-wide
// packets (one sample over a 4x4 pixel block each), hits are filled per shape and shaded per
// material as spans, light samples and shadow queries go per light as spans, and mirror
// bounces form the wave's next depth.
//
// Every pixel sample draws from its own deterministic stream (sampling.h) and the pixel's
// samples are summed in a fixed order, so a pixel's value never depends on threads, tiles or
// waves.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "renderer/core/ray.h"
#include "renderer/core/ray_log.h"
#include "renderer/core/sampling.h"
#include "renderer/core/shape.h"
#include "renderer/core/surface_hit.h"
#include "renderer/integrator/built_scene.h"
#include "renderer/integrator/film_channels.h"
#include "renderer/integrator/pixel_sums.h"
#include "renderer/integrator/sample_tree.h"
#include "renderer/integrator/stage_cycles.h"
#include "renderer/materials/material.h"
#include "shadows/shadow_technique.h"

namespace mapray {

struct RayCounts {
  uint64_t camera = 0;
  uint64_t shadow = 0;
  uint64_t reflection = 0;
  // Samples whose radiance came out NaN (a defect): they count as black, so the pixel stays
  // finite.
  uint64_t nan_samples = 0;
  StageCycles stages;  // when the render times its stages
  void add(const RayCounts& o) {
    camera += o.camera;
    shadow += o.shadow;
    reflection += o.reflection;
    nan_samples += o.nan_samples;
    stages.add(o.stages);
  }
};

// What a shadow technique is told about a hit. Written in place by the renderer (one per lit
// hit): a copy from the stack would stall on store forwarding.
inline void set_shading_point(const SurfaceHit& hit, ShadingPoint& point) {
  point.position = hit.position;
  point.geometric_normal = hit.geometric_normal;
  point.shading_normal = hit.shading_normal;
  point.dp_dx = hit.dp.dp_dx;
  point.dp_dy = hit.dp.dp_dy;
  point.geometry_id = hit.geometry_id;
  point.spawn_offset = spawn_offset(hit.position, hit.t);
  point.view_origin = hit.ray_origin;
}
inline ShadingPoint shading_point(const SurfaceHit& hit) {
  ShadingPoint point;
  set_shading_point(hit, point);
  return point;
}

// A rectangle of the film: [x0, x1) x [y0, y1).
struct PixelRect {
  int x0, y0, x1, y1;
};

struct PathWave;
class BlockFilm;

class Integrator {
 public:
  // time_stages: each wave's stages are timed into the counts (stage_cycles.h). colour_only:
  // the film holds R, G and B, and nothing else is summed.
  explicit Integrator(const BuiltScene& scene, bool time_stages = false, bool colour_only = false);

  std::vector<std::string> channel_names() const;
  int channel_count() const {
    return colour_only_ ? kColourChannels
                        : film_channel_count(scene_.lights.size(), scene_.mirror_channel);
  }

  // Renders every sample of every pixel in rect; pixel(x, y) is where (x, y)'s channels go.
  // log, when given, receives every ray traced, in the batches traced.
  template <typename PixelOut>
  void render_rect(const PixelRect& rect, PixelOut&& pixel, RayCounts& counts, RayLog* log) const {
    for (int by = rect.y0; by < rect.y1; by += kBlockSize) {
      for (int bx = rect.x0; bx < rect.x1; bx += kBlockSize) {
        const PixelRect block{bx, by, std::min(bx + kBlockSize, rect.x1),
                              std::min(by + kBlockSize, rect.y1)};
        glm::ivec2 pixels[kBlockSize * kBlockSize];
        float* outs[kBlockSize * kBlockSize];
        const int n = block_pixels(block, pixels);
        for (int i = 0; i < n; ++i) outs[i] = pixel(pixels[i].x, pixels[i].y);
        render_block(pixels, n, outs, all_samples(), nullptr, counts, log);
      }
    }
  }
  // Renders samples `range` (chunk-aligned, sample_tree.h) of every pixel in rect; store(x, y,
  // sums) receives (x, y)'s sums, one per node of sample_range_nodes(range, spp), unfinished.
  template <typename Store>
  void render_rect_sums(const PixelRect& rect, SampleRange range, Store&& store,
                        RayCounts& counts) const {
    std::vector<std::vector<PixelSums>> sums(kBlockSize * kBlockSize);
    std::vector<PixelSums>* node_outs[kBlockSize * kBlockSize];
    for (size_t i = 0; i < sums.size(); ++i) node_outs[i] = &sums[i];
    for (int by = rect.y0; by < rect.y1; by += kBlockSize) {
      for (int bx = rect.x0; bx < rect.x1; bx += kBlockSize) {
        const PixelRect block{bx, by, std::min(bx + kBlockSize, rect.x1),
                              std::min(by + kBlockSize, rect.y1)};
        glm::ivec2 pixels[kBlockSize * kBlockSize];
        const int n = block_pixels(block, pixels);
        render_block(pixels, n, nullptr, range, node_outs, counts, nullptr);
        for (int i = 0; i < n; ++i) store(pixels[i].x, pixels[i].y, sums[i]);
      }
    }
  }
  const PixelFinish& pixel_finish() const { return finish_; }
  // One pixel (for tests). A wave of one ray is traced with rtcIntersect1, not as a packet, so
  // a pixel may differ from the frame's in the last bits where packets round differently.
  void render_pixel(int x, int y, float* out, RayCounts& counts, RayLog* log) const {
    render_rect(
        PixelRect{x, y, x + 1, y + 1}, [&](int, int) { return out; }, counts, log);
  }

  // Closest hit with its differential geometry; false on a miss. The footprint comes from diff
  // when it is valid, else from cone when that is; with neither there is none.
  bool intersect(const Ray& ray, const RayDifferential& diff, const RayCone& cone,
                 SurfaceHit& hit) const;

 private:
  // Pixels per side of a wave's block, and of a packet's (one packet is one sample over a
  // packet block); a wave holds about kWavePaths paths.
  static constexpr int kBlockSize = 16;
  static constexpr int kPacketBlockSize = 4;
  static constexpr int kWavePaths = 256;
  SampleRange all_samples() const { return {0, scene_.render.spp}; }

  // The block's pixels in wave order (packet blocks row by row, pixels row by row in each);
  // returns how many.
  static int block_pixels(const PixelRect& block, glm::ivec2* pixels);
  // Samples `range` of the pixels. Without node_outs, outs[i] receives pixels[i]'s channels
  // (range is then every sample); with them, node_outs[i] receives its sums per range node and
  // outs is not read.
  void render_block(const glm::ivec2* pixels, int count, float* const* outs, SampleRange range,
                    std::vector<PixelSums>* const* node_outs, RayCounts& counts, RayLog* log) const;
  // The pixel's current chunk becomes a node of its closed ones (merged with its left
  // sibling up the tree).
  void close_chunk(BlockFilm& film, int pixel, std::vector<PixelSums>& nodes, int chunk) const;
  // A pixel's sums over `target` from its closed nodes.
  PixelSums node_sums(const std::vector<PixelSums>& nodes, SampleNode target) const;
  // Samples [s0, s1) of the wave's pixels, traced to the end of their paths.
  void trace_wave(PathWave& wave, int s0, int s1, RayCounts& counts, RayLog* log) const;
  void start_paths(PathWave& wave, int s0, int s1) const;
  // The active paths' rays traced as one batch; found says which hit.
  void trace_active(PathWave& wave, RayLog* log) const;
  // Ends the paths that met a visible light or nothing; the others are hits to shade.
  void end_missed_paths(PathWave& wave) const;
  void fill_hits(PathWave& wave) const;
  void shade_hits(PathWave& wave, int depth) const;
  // The direct light of every path shaded diffuse at this depth, which ends them.
  void light_diffuse_paths(PathWave& wave, int depth, RayCounts& counts, RayLog* log) const;
  // One light's samples and shadow queries for the lit paths `subset` names (indices into the
  // wave's lit paths), or for all of them when it is empty.
  void light_batch(PathWave& wave, size_t light, std::span<const uint32_t> subset, int depth,
                   ShadowQueryStats& stats) const;
  // Which lit paths a light map covers (the wave's lightmap); false when none is.
  bool find_lightmaps(PathWave& wave) const;
  // The covered paths' direct light from their maps.
  void add_lightmaps(PathWave& wave) const;
  // A primary hit's visibility sums of the lights its map holds: none sampled, none counted.
  void clear_lightmapped_sums(PathWave& wave) const;
  // Mirror paths go on (next depth) or end.
  void bounce_mirror_paths(PathWave& wave, int depth) const;
  // Adds the wave's finished samples to their pixels, in sample order.
  void add_wave_to_pixels(const PathWave& wave, int range_begin, BlockFilm& film,
                          std::vector<PixelSums>* nodes, RayCounts& counts) const;

  // The camera ray's footprint: one stratum of the pixel, as a differential or a cone.
  void camera_footprint(const Ray& ray, glm::vec2 film, glm::vec2 stratum, RayDifferential& diff,
                        RayCone& cone) const;
  // The centre of a camera cone's footprint at hit, in steps of its two axes; `centre` is the
  // film position of the sample's stratum centre.
  glm::vec2 cone_footprint_centre(const SurfaceHit& hit, glm::vec2 centre) const;
  // From path i's sample to the centre of its footprint at this depth's hit, in steps of the
  // footprint's axes (what a filter centres on); `cones` also finds it for a camera cone.
  glm::vec2 footprint_offset(const PathWave& wave, size_t i, int depth, bool cones) const;
  // A fresh hit for a traced ray whose record holds Embree's hit: what the caller sets (ray
  // origin, geometry, material) before the shape fills the rest.
  void start_hit(const TracedRay& traced, SurfaceHit& hit) const;
  // The whole hit, from the shape.
  void fill_hit(const TracedRay& traced, SurfaceHit& hit) const;
  // The emitting surface a ray meets before tmax (a rect light's front face), if any.
  bool nearest_emission(const Ray& ray, float tmax, glm::vec3& radiance) const;

  const BuiltScene& scene_;
  RngSeed rng_seed_;
  glm::ivec2 strata_;
  PixelFinish finish_;
  // Ray differentials cost a third of a camera ray's shading; only footprint filters read
  // them, so a scene without any (or a reference, whose lookups are point samples) skips them.
  bool needs_footprint_ = false;
  bool time_stages_ = false;
  bool colour_only_ = false;
  std::vector<const Light*> visible_lights_;  // lights camera and mirror rays can see
  std::vector<HitFields> hit_fields_;         // by material: what its shading reads from a hit
};

}  // namespace mapray
