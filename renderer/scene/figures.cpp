#include "renderer/scene/figures.h"

namespace mapray {

namespace {

// Every lookup figure by name, in the schema's order.
std::vector<std::pair<std::string, double>> lookup_values(const LightQueryStats& q) {
  const double n = static_cast<double>(q.queries);
  return {{"queries", n},
          {"technique_s", q.technique_s},
          {"ray_s", q.ray_s},
          {"technique_ns_per_query", q.technique_ns_per_query()},
          {"ray_ns_per_query", q.ray_ns_per_query()},
          {"technique_to_ray_speedup", q.technique_s > 0 ? q.ray_s / q.technique_s : 0.0},
          {"technique_queries_per_s", q.technique_s > 0 ? n / q.technique_s : 0.0},
          {"ray_queries_per_s", q.ray_s > 0 ? n / q.ray_s : 0.0},
          {"traced_fraction", q.traced_fraction},
          {"mismatch_fraction", q.mismatch_fraction},
          {"false_shadow_fraction", q.false_shadow_fraction},
          {"false_lit_fraction", q.false_lit_fraction},
          {"visibility_rmse", q.visibility_rmse}};
}

std::vector<std::pair<std::string, double>> refinement_values(const RefinementFigures& r) {
  return {{"triangles", double(r.triangles)},
          {"refine_s", r.refine_s},
          {"displace_s", r.displace_s},
          {"vertex_bytes", double(r.vertex_bytes)},
          {"bvh_bytes", double(r.bvh_bytes)}};
}

std::vector<std::pair<std::string, double>> grid_values(const GridFigures& g) {
  return {{"voxel_size", g.voxel_size},
          {"active_voxels", double(g.active_voxels)},
          {"leaf_nodes", double(g.leaf_nodes)},
          {"dense_bytes", double(g.dense_bytes)},
          {"lookups_per_s", g.lookups_per_s},
          {"exact_per_s", g.exact_per_s},
          {"outside_fraction", g.outside_fraction}};
}

std::vector<std::pair<std::string, double>> projector_values(const ProjectorFigures& p) {
  return {{"lit_points", double(p.lit_points)}, {"behind_fraction", p.behind_fraction}};
}

std::vector<std::pair<std::string, double>> lightmap_values(const LightMapFigures& m) {
  return {{"luxel_size", m.luxel_size},
          {"charts", double(m.charts)},
          {"luxels", double(m.luxels)},
          {"atlas_luxels", double(m.atlas_luxels)},
          {"baked_luxels", double(m.baked_luxels)},
          {"shadow_rays", double(m.shadow_rays)},
          {"bake_s", m.bake_s}};
}

}  // namespace

nlohmann::json figures_json(const Figures& f) {
  nlohmann::json json = {{"build_s", f.build_s},
                         {"memory_bytes", f.memory_bytes},
                         {"extra_primitives", f.extra_primitives},
                         {"light_view_rays", f.light_view_rays},
                         {"warnings", f.warnings}};
  if (f.lookups) {
    nlohmann::json lookups = nlohmann::json::object();
    for (const auto& [name, value] : lookup_values(*f.lookups)) lookups[name] = value;
    lookups["queries"] = f.lookups->queries;  // an exact count, not a double
    json["lookups"] = lookups;
  }
  if (f.refinement) {
    const RefinementFigures& r = *f.refinement;
    json["refinement"] = {{"triangles", r.triangles},
                          {"refine_s", r.refine_s},
                          {"displace_s", r.displace_s},
                          {"vertex_bytes", r.vertex_bytes},
                          {"bvh_bytes", r.bvh_bytes}};
  }
  if (f.grid) {
    nlohmann::json grid = nlohmann::json::object();
    for (const auto& [name, value] : grid_values(*f.grid)) grid[name] = value;
    grid["active_voxels"] = f.grid->active_voxels;  // exact counts, not doubles
    grid["leaf_nodes"] = f.grid->leaf_nodes;
    grid["dense_bytes"] = f.grid->dense_bytes;
    json["grid"] = grid;
  }
  if (f.projector) {
    json["projector"] = {{"lit_points", f.projector->lit_points},
                         {"behind_fraction", f.projector->behind_fraction}};
  }
  if (f.lightmap) {
    const LightMapFigures& m = *f.lightmap;
    json["lightmap"] = {{"luxel_size", m.luxel_size},
                        {"charts", m.charts},
                        {"luxels", m.luxels},
                        {"atlas_luxels", m.atlas_luxels},
                        {"baked_luxels", m.baked_luxels},
                        {"shadow_rays", m.shadow_rays},
                        {"bake_s", m.bake_s}};
  }
  return json;
}

std::vector<std::pair<std::string, double>> figure_columns(const Figures& f, FigureGroups groups) {
  std::vector<std::pair<std::string, double>> columns = {
      {"build_s", f.build_s},
      {"memory_bytes", static_cast<double>(f.memory_bytes)},
      {"extra_primitives", static_cast<double>(f.extra_primitives)},
      {"light_view_rays", static_cast<double>(f.light_view_rays)}};
  if (groups.lookups) {
    for (auto& [name, value] : lookup_values(f.lookups.value_or(LightQueryStats{})))
      columns.emplace_back("lookups." + name, value);
  }
  if (groups.refinement) {
    for (auto& [name, value] : refinement_values(f.refinement.value_or(RefinementFigures{})))
      columns.emplace_back("refinement." + name, value);
  }
  if (groups.grid) {
    for (auto& [name, value] : grid_values(f.grid.value_or(GridFigures{})))
      columns.emplace_back("grid." + name, value);
  }
  if (groups.projector) {
    for (auto& [name, value] : projector_values(f.projector.value_or(ProjectorFigures{})))
      columns.emplace_back("projector." + name, value);
  }
  if (groups.lightmap) {
    for (auto& [name, value] : lightmap_values(f.lightmap.value_or(LightMapFigures{})))
      columns.emplace_back("lightmap." + name, value);
  }
  return columns;
}

}  // namespace mapray
