#include "renderer/commands/compare.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <nlohmann/json.hpp>

#include "renderer/analysis/heatmap.h"
#include "renderer/core/errors.h"
#include "renderer/core/text.h"
#include "renderer/parts/part_file.h"
#include "renderer/pipeline/approximations.h"
#include "renderer/pipeline/memory_budget.h"
#include "renderer/report/compare_report.h"

namespace mapray {
namespace {

namespace fs = std::filesystem;

Image display_rgb(const Image& film) {
  // The PNGs show radiance only; the EXRs keep the AOVs.
  return film.select({"R", "G", "B"});
}

// The worst squares of the error (an eighth of the image's shorter side, at least 8 pixels),
// cropped from both films and the error image: crop_K_approx.png, crop_K_reference.png and
// crop_K_error.png, K = 1, 2, 3.
std::vector<ErrorRegion> write_worst_crops(const Image& approx, const Image& reference,
                                           const Image& error, float scale,
                                           const std::string& out_dir) {
  const int side = std::max(8, std::min(error.width(), error.height()) / 8);
  const std::vector<ErrorRegion> worst = worst_regions(error, 3, side);
  for (size_t k = 0; k < worst.size(); ++k) {
    const PixelRegion& r = worst[k].pixels;
    const std::string base = (fs::path(out_dir) / ("crop_" + std::to_string(k + 1))).string();
    write_image(display_rgb(approx.crop(r.x0, r.y0, r.x1, r.y1)), base + "_approx.png");
    write_image(display_rgb(reference.crop(r.x0, r.y0, r.x1, r.y1)), base + "_reference.png");
    write_heat_pixels(error.crop(r.x0, r.y0, r.x1, r.y1), scale, base + "_error.png");
  }
  return worst;
}

ErrorSources split_sources(const RenderResult& approx, const RenderResult& reference,
                           const RenderResult& unshadowed,
                           const std::optional<PixelRegion>& region) {
  auto measured = [&](const Image& film) {
    return region ? film.crop(region->x0, region->y0, region->x1, region->y1) : film;
  };
  const Image a = measured(approx.film), r = measured(reference.film);
  return error_sources(a, r, measured(unshadowed.film), silhouette_mask(a, r));
}

// The error image with the silhouette mask as a second channel.
Image error_with_mask(const Image& error, const Image& silhouette) {
  Image out(error.width(), error.height(), {"error", "silhouette"});
  for (int y = 0; y < error.height(); ++y) {
    for (int x = 0; x < error.width(); ++x) {
      out.at(x, y, 0) = error.at(x, y, 0);
      out.at(x, y, 1) = silhouette.at(x, y, 0);
    }
  }
  return out;
}

// What a compare's parts share beyond the scene.
std::string compare_settings(const CompareOptions& options) {
  return "reference_spp=" +
         (options.reference_spp ? std::to_string(*options.reference_spp) : std::string("scene")) +
         "\nonly=" + options.only.value_or("") + "\n";
}

std::string reference_part_path(const CompareOptions& options, int tile) {
  return (fs::path(options.out_dir) / "parts" / ("reference-" + std::to_string(tile) + ".exr"))
      .string();
}

// A reference band's costs, for the report once merged.
nlohmann::json reference_costs(const RenderResult& r) {
  nlohmann::json structures = nlohmann::json::array();
  for (const auto& [name, s] : r.structures)
    structures.push_back({name, s.memory_bytes, s.build_s});
  return {{"render_s", r.render_s},
          {"build_s", r.build_s},
          {"camera_rays", r.camera_rays},
          {"shadow_rays", r.shadow_rays},
          {"reflection_rays", r.reflection_rays},
          {"structures", structures},
          {"lights", r.light_names}};
}

// The reference from its merged parts: the film, the costs added up.
RenderResult reference_from(MergedFilm& merged, const SceneDesc& scene,
                            const CompareOptions& options, const std::string& dir) {
  if (merged.parts.front().job != job_digest("compare", scene, compare_settings(options)))
    throw UsageError("compare --merge: the parts in " + dir +
                     " are of another scene, settings or build than this compare");
  RenderResult reference;
  reference.film = std::move(merged.film);
  for (const PartHeader& part : merged.parts) {
    const nlohmann::json& costs = part.extra;
    reference.render_s += costs.at("render_s").get<double>();
    reference.build_s = std::max(reference.build_s, costs.at("build_s").get<double>());
    reference.camera_rays += costs.at("camera_rays").get<uint64_t>();
    reference.shadow_rays += costs.at("shadow_rays").get<uint64_t>();
    reference.reflection_rays += costs.at("reflection_rays").get<uint64_t>();
  }
  const nlohmann::json& first = merged.parts.front().extra;
  for (const nlohmann::json& s : first.at("structures"))
    reference.structures[s.at(0).get<std::string>()] = {s.at(1).get<uint64_t>(),
                                                        s.at(2).get<double>()};
  reference.light_names = first.at("lights").get<std::vector<std::string>>();
  return reference;
}

// The reference from the parts its bands wrote.
RenderResult merged_reference(const SceneDesc& scene, const CompareOptions& options) {
  const std::string dir = (fs::path(options.out_dir) / "parts").string();
  const std::vector<std::string> paths = part_files_in(dir);
  if (paths.empty()) throw UsageError("compare --merge: no reference parts in " + dir);
  MergedFilm merged = merge_film_parts(paths, "compare");
  try {
    return reference_from(merged, scene, options, dir);
  } catch (const nlohmann::json::exception& e) {
    throw UsageError("compare --merge: a part in " + dir + " lacks what a reference part holds (" +
                     e.what() + ")");
  }
}

void render_reference_tile(const SceneDesc& scene, const SceneDesc& reference_scene,
                           const CompareOptions& options) {
  const RenderUnit& unit = *options.reference_tile;
  check_render_unit(unit, reference_scene.render.height, reference_scene.render.spp);
  RenderOptions render = options.render;
  render.progress_label = "reference " + unit_name(unit);
  render.unit = unit;
  const RenderResult result = render_scene(reference_scene, render);
  PartHeader header = render_part_header("compare", scene, compare_settings(options), result, unit);
  header.extra = reference_costs(result);
  const std::string path = reference_part_path(options, unit.tile);
  create_output_folder(fs::path(path).parent_path().string());
  write_part(header, result, path);
}

}  // namespace

CompareResult run_compare(const std::string& scene_path, const std::vector<Override>& overrides,
                          const CompareOptions& options) {
  const SceneDesc scene = load_scene(scene_path, overrides);
  const SceneDesc reference_scene = to_reference(scene, options.reference_spp, options.only);
  check_region(options.region, scene.render.width, scene.render.height);
  if (options.reference_tile) {
    check_memory_budget(reference_scene, options.render.max_memory_bytes);
    render_reference_tile(scene, reference_scene, options);
    return CompareResult{};
  }
  // The approximation's film, the reference's and their error images are held together.
  const int films = kFilmsHeldByComparisons + (options.error_sources ? 1 : 0);
  check_memory_budget(scene, options.render.max_memory_bytes, films);

  // Create the folder before the (long) renders so a bad path fails at once.
  create_output_folder(options.out_dir);
  auto out = [&](const char* name) { return (fs::path(options.out_dir) / name).string(); };

  // Merged first: a missing part must not cost the approximation's render.
  RenderResult reference;
  if (options.reference_from_parts) reference = merged_reference(scene, options);
  RenderOptions render = options.render;
  // Checked above for the films; each render's bakes and light maps are charged beside them.
  render.films_held = films;
  render.progress_label = "approx";
  render.light_queries = true;
  const RenderResult approx = render_scene(scene, render);
  render.light_queries = false;
  render.progress_label = "reference";
  if (!options.reference_from_parts) reference = render_scene(reference_scene, render);

  CompareResult result;
  result.comparison = compare_renders(approx, reference, options.region);
  if (options.error_sources) {
    render.progress_label = "reference, undisplaced shadows";
    const RenderResult unshadowed = render_scene(with_undisplaced_shadows(reference_scene), render);
    result.comparison.sources = split_sources(approx, reference, unshadowed, options.region);
  }
  result.approx_s = approx.render_s;
  result.reference_s = reference.render_s;
  result.approx_build_s = approx.build_s;
  result.reference_build_s = reference.build_s;

  write_image(approx.film, out("approx.exr"));
  write_image(reference.film, out("reference.exr"));
  write_image(display_rgb(approx.film), out("approx.png"));
  write_image(display_rgb(reference.film), out("reference.png"));
  const Image error = error_image(approx.film, reference.film);
  result.error_scale = write_heatmap(error, out("error.png"));
  // The same heatmap with the silhouette pixels marked, and both as channels of one EXR.
  const Image silhouette = silhouette_mask(approx.film, reference.film);
  write_heatmap(error, out("error_silhouette.png"), &silhouette);
  write_image(error_with_mask(error, silhouette), out("error.exr"));
  const std::vector<ErrorRegion> worst =
      write_worst_crops(approx.film, reference.film, error, result.error_scale, options.out_dir);
  // The approximation's mip levels in false colour (0 where nothing is mip-mapped).
  write_heatmap(approx.film.select({"lod"}), out("lod.png"));

  const ReportInputs inputs{scene_path,
                            overrides,
                            scene,
                            reference_scene,
                            approx,
                            reference,
                            result.comparison,
                            result.error_scale,
                            options.only,
                            worst};
  result.report_json_path = out("report.json");
  write_text_file_atomic(result.report_json_path, make_report_json(inputs).dump(2) + "\n");
  result.report_html_path = out("report.html");
  write_text_file_atomic(result.report_html_path, make_report_html(inputs));
  return result;
}

}  // namespace mapray
