#include <cmath>

#include "renderer/core/text.h"
#include "renderer/lights/light_desc.h"
#include "renderer/pipeline/approximations.h"
#include "renderer/report/compare_report.h"

namespace mapray {

namespace {

// JSON has no infinity or NaN; they become null and the caller explains why in "notes".
nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json memory_json(const RenderResult& result) {
  nlohmann::json memory = nlohmann::json::object();
  for (const auto& [name, stats] : result.structures) memory[name] = stats.memory_bytes;
  return memory;
}

}  // namespace

std::string shadow_method(const SceneDesc& scene, const std::string& light) {
  auto it = scene.lights.find(light);
  return it == scene.lights.end()
             ? std::string()
             : std::string(name_of(shadow_method_names(), it->second->shadow.method));
}

bool swapped(const Approximation& a, const std::optional<std::string>& only) {
  return !only || *only == a.name;
}

nlohmann::json make_report_json(const ReportInputs& in) {
  using nlohmann::json;
  json notes = json::array();
  const ImageMetrics& m = in.comparison.image;
  if (std::isinf(m.psnr_db)) {
    notes.push_back("metrics.psnr_db is null: the images are identical, PSNR is +infinity");
  }
  if (std::isnan(m.rmse) || std::isnan(m.ssim)) {
    notes.push_back("a metric is null: a film holds NaN pixels");
  }

  json report;
  report["scene"] = in.scene_path;
  json overrides = json::array();
  for (const Override& o : in.overrides)
    overrides.push_back({{"path", o.path}, {"value", o.value}});
  report["overrides"] = overrides;
  report["width"] = in.reference.film.width();
  report["height"] = in.reference.film.height();
  report["metrics"] = {{"rmse", finite_or_null(m.rmse)},
                       {"psnr_db", finite_or_null(m.psnr_db)},
                       {"ssim", finite_or_null(m.ssim)}};
  // The error on the mirror pixels alone (mirror_pixels.h): what an environment map changes.
  // Split by what the traced reflection shows: a mirror, or the surroundings alone.
  auto masked = [&](const MaskedError& e) {
    return nlohmann::json{{"pixels", e.pixels},
                          {"rmse", finite_or_null(e.rmse)},
                          {"psnr_db", finite_or_null(e.psnr_db)}};
  };
  const MirrorError& mirrors = in.comparison.mirrors;
  report["mirrors"] = masked(mirrors.all);
  report["mirrors"]["mirror_in_mirror"] = masked(mirrors.mirror_in_mirror);
  report["mirrors"]["surroundings"] = masked(mirrors.surroundings);
  // Pixels whose primary hits lie on different surfaces (silhouette_split.h), and the rest.
  const SilhouetteSplit& s = in.comparison.silhouette;
  report["silhouette"] = {{"pixels", s.silhouette_pixels},
                          {"fraction", s.pixels > 0 ? double(s.silhouette_pixels) / s.pixels : 0.0},
                          {"rmse", finite_or_null(s.silhouette_rmse)},
                          {"interior_rmse", finite_or_null(s.interior_rmse)},
                          {"share_of_squared_error", finite_or_null(s.silhouette_share)}};
  if (const std::optional<ErrorSources>& e = in.comparison.sources) {
    report["error_sources"] = {
        {"silhouette", finite_or_null(e->silhouette)},
        {"self_shadowing", finite_or_null(e->self_shadowing)},
        {"self_occlusion_and_shading", finite_or_null(e->self_occlusion_and_shading)}};
  }

  // Each approximation as written, its reference, and its figures (figures.h) in the
  // approximate render; a shadow technique's lookups are its queries alone against exact rays
  // on the same primary hits.
  json approximations = json::object();
  for (const Approximation& a : mapray::approximations(in.approx_scene)) {
    auto figures = in.approx.figures.find(a.name);
    approximations[a.name] = {
        {"setting", a.setting},
        {"reference", a.reference},
        {"is_reference", a.is_reference},
        {"in_use", a.in_use},
        {"swapped", swapped(a, in.only)},
        {"figures",
         figures_json(figures == in.approx.figures.end() ? Figures{} : figures->second)}};
  }
  report["approximations"] = approximations;
  report["only"] = in.only ? json(*in.only) : json(nullptr);

  json lights = json::object();
  for (const auto& [name, v] : in.comparison.lights) {
    lights[name] = {
        {"shadow_method",
         {{"approx", shadow_method(in.approx_scene, name)},
          {"reference", shadow_method(in.reference_scene, name)}}},
        {"visibility",
         {{"mismatch_fraction", v.mismatch_fraction},
          {"false_shadow_fraction", v.false_shadow_fraction},
          {"false_lit_fraction", v.false_lit_fraction},
          {"rmse", v.visibility_rmse},
          {"shading_pixels", v.shading_pixels}}},
    };
  }
  report["lights"] = lights;
  report["time_s"] = {{"approx", in.approx.render_s},
                      {"reference", in.reference.render_s},
                      {"approx_build", in.approx.build_s},
                      {"reference_build", in.reference.build_s}};
  report["spp"] = {{"approx", in.approx_scene.render.spp},
                   {"reference", in.reference_scene.render.spp}};
  report["rays"] = {{"approx", in.approx.total_rays()}, {"reference", in.reference.total_rays()}};
  report["memory_bytes"] = {{"approx", memory_json(in.approx)},
                            {"reference", memory_json(in.reference)}};
  report["memory_total_bytes"] = {{"approx", in.approx.total_memory_bytes()},
                                  {"reference", in.reference.total_memory_bytes()}};
  report["error_scale"] = in.error_scale;
  json worst = json::array();
  for (const ErrorRegion& r : in.worst)
    worst.push_back({{"x0", r.pixels.x0},
                     {"y0", r.pixels.y0},
                     {"x1", r.pixels.x1},
                     {"y1", r.pixels.y1},
                     {"mean_error", r.mean_error}});
  report["worst_regions"] = worst;
  report["notes"] = notes;
  return report;
}

}  // namespace mapray
