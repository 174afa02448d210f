// One render of a scene description: build what it uses, trace every pixel, return the film.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "renderer/core/image.h"
#include "renderer/integrator/built_scene.h"
#include "renderer/integrator/pixel_sums.h"
#include "renderer/integrator/render_options.h"
#include "renderer/integrator/render_unit.h"
#include "renderer/scene/figures.h"
#include "renderer/scene/lightmap_history.h"
#include "renderer/scene/scene_desc.h"

namespace mapray {

struct RenderResult {
  // Channels (integrator.h's FilmChannel): R, G, B, coverage (fraction of samples whose
  // primary hit was shaded by direct light), depth, N.x, N.y, N.z, lod (mean mip level of the
  // textured albedo lookups at camera ray hits), then vis.NAME per light (mean visibility 0..1
  // over the light samples that reach the pixel), then reach.NAME per light (fraction of
  // samples that do), and last mirror_in_mirror in scenes that declare environment maps.
  Image film;
  RowBand rows;  // the film's rows in the whole frame (all of them unless a unit's band)
  // With a unit's sample range: each pixel's sums as words (pixel_sums.h), row by row,
  // sum_nodes.size() nodes per pixel (the film's channels are then zero), and what finishes
  // them once merged.
  std::vector<SampleNode> sum_nodes;
  std::vector<uint32_t> sum_words;
  PixelFinish finish;
  double render_s = 0.0;  // tracing and shading only
  double build_s = 0.0;   // everything built before the frame
  uint64_t camera_rays = 0;
  uint64_t shadow_rays = 0;
  uint64_t reflection_rays = 0;
  uint64_t peak_rss_bytes = 0;
  std::map<std::string, StructureStats> structures;
  std::vector<std::string> light_names;
  // Per approximation (approximation.h names them): its cost, and with
  // RenderOptions::light_queries its lookups against the reference's.
  std::map<std::string, Figures> figures;

  uint64_t total_rays() const { return camera_rays + shadow_rays + reflection_rays; }
  uint64_t total_memory_bytes() const {
    uint64_t sum = 0;
    for (const auto& [name, s] : structures) sum += s.memory_bytes;
    return sum;
  }
};

// Throws SceneError (bad assets found at build), RuntimeFailure (Embree).
RenderResult render_scene(const SceneDesc& scene, const RenderOptions& options);

}  // namespace mapray
