// The paths of one wave: a block of pixels times a range of their samples, traced together
// depth by depth (camera rays, then mirror bounces), so that tracing, hit filling, shading,
// light sampling and shadow queries each run over a span (integrator_wave.cpp,
// integrator_lighting.cpp). The arrays are
// indexed by path; a thread keeps one wave and reuses its storage.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/core/sampling.h"
#include "renderer/core/shape.h"
#include "renderer/core/surface_hit.h"
#include "renderer/integrator/built_scene.h"
#include "renderer/integrator/stage_cycles.h"
#include "renderer/lights/light.h"
#include "renderer/materials/material.h"
#include "shadows/shadow_technique.h"

namespace mapray {

struct PathWave {
  struct Path {
    int pixel = 0;  // index into pixels
    int sample = 0;
    Rng rng;
    glm::vec3 throughput{1.0f};
    glm::vec3 radiance{0.0f};       // what the path carries back once done
    glm::vec2 to_centre{0.0f};      // from the sample to its stratum's centre, in pixels
    bool tracing = false;           // has a ray to trace at the current depth
    bool mirror_in_mirror = false;  // its camera ray's mirror reflected a mirror (traced)
  };
  // What a path's camera ray found, for its pixel's AOVs.
  struct Primary {
    bool hit = false, shaded = false, textured = false;
    float t = 0.0f, level = 0.0f;
    glm::vec3 normal{0.0f};
  };

  std::vector<glm::ivec2> pixels;
  std::vector<Path> paths;      // sample-major: paths[(s - first sample) * pixels + p]
  std::vector<glm::vec2> film;  // where the camera ray leaves the film, in pixels
  std::vector<TracedRay> traced;
  std::vector<SurfaceHit> hits;
  std::vector<Shading> shading;
  std::vector<TextureQuery> queries;
  std::vector<Primary> primary;
  std::vector<float> light_sums;  // per path: visibility sums, then reaching counts, per light

  // Tracing: the paths with a ray at this depth, traced as one batch.
  std::vector<uint32_t> active;
  std::vector<Ray> batch_rays;  // only for a ray log: the batch's rays in order
  std::vector<uint8_t> found;  // per path, at this depth
  std::vector<uint32_t> turning;  // the paths whose mirrors turn their rays at this depth

  // Direct light: the paths shaded diffuse at this depth, and their queries.
  std::vector<uint32_t> lit;
  std::vector<ShadingPoint> points;              // per lit path
  std::vector<glm::vec3> direct;                 // per lit path
  std::vector<LightQuery> light_queries;         // per lit path and light sample
  std::vector<LightFootprint> light_footprints;  // the same, for lights that filter by them
  std::vector<LightAnswer> answers;
  std::vector<float> cos_shading;
  std::vector<int32_t> request;  // which visibility answer a sample reads, -1 if none reaches
  std::vector<uint32_t> request_owner;  // the lit path (index into lit) of each answer
  std::vector<ShadingPoint> request_points;
  std::vector<LightSample> request_samples;
  std::vector<float> visible;
  // Light maps: per lit path, the map that covers its hit (or null); per light, the lit paths
  // (indices into lit) that sample it because no map holds it for them.
  std::vector<const GeometryLightMap*> lightmap;
  std::vector<uint32_t> sampling;

  StageLaps laps;  // where the wave's cycles go, when the render asks
};

}  // namespace mapray
