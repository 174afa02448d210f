#include "renderer/compare.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <nlohmann/json.hpp>

#include "renderer/compare_report.h"
#include "renderer/core/errors.h"
#include "renderer/core/text.h"
#include "renderer/heatmap.h"
#include "renderer/memory_budget.h"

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

}  // namespace

Comparison compare_renders(const RenderResult& approx, const RenderResult& reference,
                           const std::optional<PixelRegion>& region) {
  Comparison comparison;
  const Image& full = reference.film;
  if (region && (region->x1 > full.width() || region->y1 > full.height()))
    throw UsageError("--region lies outside the " + std::to_string(full.width()) + "x" +
                     std::to_string(full.height()) + " image");
  auto measured = [&](const Image& film) {
    return region ? film.crop(region->x0, region->y0, region->x1, region->y1) : film;
  };
  try {
    const Image a = measured(approx.film), r = measured(reference.film);
    comparison.image = compare_images(a, r);
    comparison.silhouette = split_error(a, r, silhouette_mask(a, r));
    comparison.mirrors = mirror_error(a, r);
    for (const std::string& light : reference.light_names) {
      comparison.lights[light] = compare_visibility(a, r, light);
    }
  } catch (const std::invalid_argument& e) {
    // Both films come from one scene, so a mismatch is a renderer bug, not user input.
    throw RuntimeFailure(std::string("cannot compare the films: ") + e.what());
  }
  return comparison;
}

CompareResult run_compare(const std::string& scene_path, const std::vector<Override>& overrides,
                          const CompareOptions& options) {
  const SceneDesc scene = load_scene(scene_path, overrides);
  const SceneDesc reference_scene = to_reference(scene, options.reference_spp, options.only);
  // The approximation's film, the reference's and their error images are held together.
  check_memory_budget(scene, options.render.max_memory_bytes,
                      kFilmsHeldByComparisons + (options.error_sources ? 1 : 0));

  // Create the folder before the (long) renders so a bad path fails at once.
  create_output_folder(options.out_dir);
  auto out = [&](const char* name) { return (fs::path(options.out_dir) / name).string(); };

  RenderOptions render = options.render;
  render.max_memory_bytes = 0;  // checked above, for everything the comparison holds
  render.progress_label = "approx";
  render.light_queries = true;
  const RenderResult approx = render_scene(scene, render);
  render.light_queries = false;
  render.progress_label = "reference";
  const RenderResult reference = render_scene(reference_scene, render);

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
