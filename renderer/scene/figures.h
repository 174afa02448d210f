// The one schema of an approximation's cost and error, written by compare (report.json), sweep
// (sweep.csv columns) and bench (bench.json) alike, keyed by the approximation's name
// (renderer/scene/approximation.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderer/scene/light_query_stats.h"

namespace mapray {

// A displaced object's refinement: what its triangles cost.
struct RefinementFigures {
  uint64_t triangles = 0;
  double refine_s = 0.0;      // topology, refinement or tessellation, limit evaluation
  double displace_s = 0.0;    // heights, moved vertices, normals
  uint64_t vertex_bytes = 0;  // its displaced mesh's arrays (the Embree peer: its cage's)
  // Its share of the Embree scene's bytes, by its triangles' share of the scene's primitives:
  // Embree reports one figure for the whole scene (the BVH and the buffers it copied; a
  // displaced mesh's buffers are shared, not copied, the Embree peer's small cage is copied).
  uint64_t bvh_bytes = 0;
};

// A baked solid texture's grid (textures/solid/baked_solid.h).
struct GridFigures {
  double voxel_size = 0.0;  // the grid's (a bake's "auto" resolved)
  uint64_t active_voxels = 0;
  uint64_t leaf_nodes = 0;
  uint64_t dense_bytes = 0;  // a dense grid over the band's bounding box (VdbGrid::dense_bytes)
  // Lookups per second on one thread at the band's surface points: the grid's, and the exact
  // function's at the same points.
  double lookups_per_s = 0.0;
  double exact_per_s = 0.0;
  double outside_fraction = 0.0;  // of the frame's lookups, outside the stored voxels
};

// A projector light's frame (renderer/lights/projector_light.h): the shading points it reached
// (before its shadow method's test and the facing test), and the share of them behind it (back
// projection, only without a depth test).
struct ProjectorFigures {
  uint64_t lit_points = 0;
  double behind_fraction = 0.0;
};

// A light map's bake (textures/lightmap/light_map.h), over the object's meshes.
struct LightMapFigures {
  double luxel_size = 0.0;  // the asked one, or resolution's (world units)
  uint64_t charts = 0;
  uint64_t luxels = 0;        // in the charts and their gutters
  uint64_t atlas_luxels = 0;  // the atlases' (packing wastes the rest)
  uint64_t baked_luxels = 0;  // this build's (a partial re-bake keeps the others)
  uint64_t shadow_rays = 0;   // the bake's
  double bake_s = 0.0;
};

struct Figures {
  // What the build made for it.
  double build_s = 0.0;
  uint64_t memory_bytes = 0;
  uint64_t extra_primitives = 0;  // geometry it generated (shadow volumes, projected shadows)
  uint64_t light_view_rays = 0;   // rays traced from a light at build (maps, images)
  std::vector<std::string> warnings;
  // Its queries alone against the reference's at the same points (light_queries.h), when the
  // approximation answers queries that can be timed on their own (shadow techniques).
  std::optional<LightQueryStats> lookups;
  std::optional<RefinementFigures> refinement;  // a displaced object's
  std::optional<GridFigures> grid;              // a baked solid texture's
  std::optional<ProjectorFigures> projector;    // a projector light's shadow method
  std::optional<LightMapFigures> lightmap;      // a light-mapped object's
};

// The optional groups of figures an approximation has, which a sweep's columns include (zero
// where a configuration did not measure them), so that the columns do not depend on it.
struct FigureGroups {
  bool lookups = false;
  bool refinement = false;
  bool grid = false;
  bool projector = false;
  bool lightmap = false;
};

// {"build_s", "memory_bytes", "extra_primitives", "light_view_rays", "warnings", "lookups": {
// "queries", "technique_s", "ray_s", "technique_ns_per_query", "ray_ns_per_query",
// "technique_to_ray_speedup", "technique_queries_per_s", "ray_queries_per_s",
// "traced_fraction", "mismatch_fraction", "false_shadow_fraction", "false_lit_fraction",
// "visibility_rmse"}, "refinement": {"triangles", "refine_s", "displace_s", "vertex_bytes",
// "bvh_bytes"}, "grid": {"voxel_size", "active_voxels", "leaf_nodes", "dense_bytes",
// "lookups_per_s", "exact_per_s", "outside_fraction"}, "projector": {"lit_points",
// "behind_fraction"}, "lightmap": {"luxel_size", "charts", "luxels", "atlas_luxels",
// "baked_luxels", "shadow_rays", "bake_s"}}; the optional groups only when measured.
nlohmann::json figures_json(const Figures& figures);

// The same numbers as named columns, in that order ("lookups.mismatch_fraction", ...), with
// the optional groups `groups` names.
std::vector<std::pair<std::string, double>> figure_columns(const Figures& figures,
                                                           FigureGroups groups);

}  // namespace mapray
