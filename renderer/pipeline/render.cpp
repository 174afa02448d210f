#include "renderer/pipeline/render.h"

#include <sys/resource.h>

#include "renderer/core/text.h"
#include "renderer/core/warnings.h"
#include "renderer/integrator/frame.h"
#include "renderer/integrator/light_queries.h"
#include "renderer/lights/projector_light.h"
#include "renderer/pipeline/build.h"
#include "renderer/pipeline/memory_budget.h"
#include "renderer/scene/approximation.h"

namespace mapray {

namespace {

uint64_t peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<uint64_t>(usage.ru_maxrss) * 1024u;  // Linux reports KiB
}

}  // namespace

RenderResult render_scene(const SceneDesc& desc, const RenderOptions& options) {
  MemoryLedger ledger = budget_ledger(desc, options.max_memory_bytes, options.films_held);
  std::unique_ptr<BuiltScene> scene =
      build_scene(desc, resolve_threads(options.threads), options.lightmaps, &ledger);
  FrameOutput frame = render_frame(*scene, options);
  RenderResult result;
  result.film = std::move(frame.film);
  result.rows = frame.rows;
  result.sum_nodes = std::move(frame.sum_nodes);
  result.sum_words = std::move(frame.sum_words);
  result.finish = Integrator(*scene).pixel_finish();
  result.render_s = frame.render_s;
  result.build_s = scene->build_s;
  result.camera_rays = frame.counts.camera;
  result.shadow_rays = frame.counts.shadow;
  result.reflection_rays = frame.counts.reflection;
  result.structures = scene->structures;
  result.figures = scene->figures;
  for (const auto& [name, texture] : scene->grid_textures) {
    const double outside = texture->outside_fraction();
    Figures& figures = result.figures[texture_name(name)];
    if (!figures.grid) figures.grid.emplace();
    figures.grid->outside_fraction = outside;
    if (outside > 0.0) {
      report_warning("texture '" + name + "': " + format_number(100.0 * outside, "%.3g") +
                     "% of its lookups fell outside its grid's stored voxels and read its "
                     "background");
    }
  }
  for (const auto& light : scene->lights) {
    result.light_names.push_back(light->name());
    const auto* projector = dynamic_cast<const ProjectorLight*>(light.get());
    if (!projector) continue;
    ProjectorFigures& figures =
        result.figures[light_shadow_name(light->name())].projector.emplace();
    figures.lit_points = projector->lit_points();
    figures.behind_fraction =
        figures.lit_points > 0 ? double(projector->behind_points()) / figures.lit_points : 0.0;
    if (projector->behind_points() > 0) {
      report_warning("projector '" + light->name() +
                     "': " + format_number(100.0 * figures.behind_fraction, "%.3g") +
                     "% of the points it lit lie behind it (back projection: method \"none\" "
                     "has no depth test)");
    }
  }
  if (options.light_queries) {
    for (const LightQueryStats& q : light_query_stats(*scene, resolve_threads(options.threads), 1))
      result.figures[light_shadow_name(q.light)].lookups = q;
  }
  result.peak_rss_bytes = peak_rss_bytes();
  return result;
}

}  // namespace mapray
