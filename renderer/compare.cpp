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

#include "renderer/core/errors.h"
#include "renderer/core/text.h"
#include "renderer/heatmap.h"

namespace mapray {
namespace {

namespace fs = std::filesystem;

std::string html_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string format_bytes(uint64_t bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  double value = double(bytes);
  int unit = 0;
  while (value >= 1024.0 && unit < 4) {
    value /= 1024.0;
    ++unit;
  }
  char buffer[64];
  if (unit == 0) {
    std::snprintf(buffer, sizeof buffer, "%llu B", static_cast<unsigned long long>(bytes));
  } else {
    std::snprintf(buffer, sizeof buffer, "%.2f %s", value, units[unit]);
  }
  return buffer;
}

// JSON has no infinity or NaN; they become null and the caller explains why in "notes".
nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json memory_json(const RenderResult& result) {
  nlohmann::json memory = nlohmann::json::object();
  for (const auto& [name, stats] : result.structures) memory[name] = stats.memory_bytes;
  return memory;
}

std::string shadow_method(const SceneDesc& scene, const std::string& light) {
  auto it = scene.lights.find(light);
  return it == scene.lights.end()
             ? std::string()
             : std::string(name_of(shadow_method_names(), it->second.shadow.method));
}

// Whether `name` was swapped for its reference in this comparison.
bool swapped(const Approximation& a, const std::optional<std::string>& only) {
  return !only || *only == a.name;
}

struct ReportInputs {
  const std::string& scene_path;
  const std::vector<Override>& overrides;
  const SceneDesc& approx_scene;
  const SceneDesc& reference_scene;
  const RenderResult& approx;
  const RenderResult& reference;
  const Comparison& comparison;
  float error_scale;
  const std::optional<std::string>& only;
};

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
  report["notes"] = notes;
  return report;
}

std::string make_report_html(const ReportInputs& in) {
  const ImageMetrics& m = in.comparison.image;
  std::ostringstream h;
  auto row = [&h](const std::string& label, const std::string& a, const std::string& b) {
    h << "<tr><th class=\"l\">" << html_escape(label) << "</th><td>" << html_escape(a)
      << "</td><td>" << html_escape(b) << "</td></tr>\n";
  };

  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<title>mapray compare: " << html_escape(in.scene_path) << "</title>\n"
    << "<style>\n"
    << "body{font-family:sans-serif;margin:1.5em;color:#222}\n"
    << ".images{display:flex;flex-wrap:wrap;gap:1em}\n"
    << "figure{margin:0}figure img{max-width:100%;border:1px solid #ccc}\n"
    << "figcaption{text-align:center;font-weight:bold}\n"
    << "table{border-collapse:collapse;margin:0.5em 0 1.5em}\n"
    << "th,td{border:1px solid #ccc;padding:0.25em 0.7em;text-align:right}\n"
    << "th{background:#f3f3f3}td.l,th.l{text-align:left}\n"
    << "</style>\n</head>\n<body>\n"
    << "<h1>" << html_escape(in.scene_path) << "</h1>\n";
  if (!in.overrides.empty()) {
    h << "<p>Overrides:";
    for (const Override& o : in.overrides) {
      h << " <code>" << html_escape(o.path + "=" + o.value) << "</code>";
    }
    h << "</p>\n";
  }
  h << "<div class=\"images\">\n"
    << "<figure><img src=\"approx.png\" alt=\"approximation\"><figcaption>approximation"
    << "</figcaption></figure>\n"
    << "<figure><img src=\"reference.png\" alt=\"reference\"><figcaption>reference"
    << "</figcaption></figure>\n"
    << "<figure><img src=\"error.png\" alt=\"error heatmap\"><figcaption>mean |RGB error|, "
    << "scale 0 to " << html_escape(format_number(in.error_scale, "%.3g"))
    << "</figcaption></figure>\n</div>\n";

  h << "<h2>Image error</h2>\n<table>\n"
    << "<tr><th class=\"l\">metric</th><th>value</th></tr>\n"
    << "<tr><th class=\"l\">RMSE (linear radiance)</th><td>" << format_number(m.rmse)
    << "</td></tr>\n"
    << "<tr><th class=\"l\">PSNR (dB, peak 1)</th><td>" << format_number(m.psnr_db, "%.3f")
    << "</td></tr>\n"
    << "<tr><th class=\"l\">SSIM (tone-mapped luma)</th><td>" << format_number(m.ssim, "%.5f")
    << "</td></tr>\n</table>\n";

  h << "<h2>Approximations</h2>\n";
  const std::vector<Approximation> approximations = mapray::approximations(in.approx_scene);
  if (approximations.empty()) {
    h << "<p>None: the scene is its own reference.</p>\n";
  } else {
    h << "<table>\n<tr><th class=\"l\">approximation</th><th class=\"l\">setting</th>"
      << "<th class=\"l\">reference</th><th>build (s)</th><th>memory</th>"
      << "<th>lookup ns (technique / ray)</th><th>lookup mismatch</th></tr>\n";
    for (const Approximation& a : approximations) {
      const auto found = in.approx.figures.find(a.name);
      const Figures f = found == in.approx.figures.end() ? Figures{} : found->second;
      std::string state = !a.in_use ? " (unused)" : !swapped(a, in.only) ? " (kept)" : "";
      h << "<tr><th class=\"l\">" << html_escape(a.name) << "</th><td class=\"l\">"
        << html_escape(a.setting) << "</td><td class=\"l\">" << html_escape(a.reference + state)
        << "</td><td>" << format_number(f.build_s, "%.3f") << "</td><td>"
        << format_bytes(f.memory_bytes) << "</td><td>";
      if (f.lookups) {
        h << format_number(f.lookups->technique_ns_per_query(), "%.1f") << " / "
          << format_number(f.lookups->ray_ns_per_query(), "%.1f") << "</td><td>"
          << format_number(100.0 * f.lookups->mismatch_fraction, "%.3f") << " %";
      } else {
        h << "-</td><td>-";
      }
      h << "</td></tr>\n";
    }
    h << "</table>\n";
  }

  h << "<h2>Visibility per light</h2>\n";
  if (in.comparison.lights.empty()) {
    h << "<p>No lights.</p>\n";
  } else {
    h << "<table>\n<tr><th class=\"l\">light</th><th>method (approx / reference)</th>"
      << "<th>mismatch</th><th>false shadow</th><th>false lit</th><th>visibility RMSE</th>"
      << "<th>shading pixels</th></tr>\n";
    for (const auto& [name, v] : in.comparison.lights) {
      h << "<tr><th class=\"l\">" << html_escape(name) << "</th><td>"
        << html_escape(shadow_method(in.approx_scene, name) + " / " +
                       shadow_method(in.reference_scene, name))
        << "</td><td>" << format_number(100.0 * v.mismatch_fraction, "%.3f") << " %</td><td>"
        << format_number(100.0 * v.false_shadow_fraction, "%.3f") << " %</td><td>"
        << format_number(100.0 * v.false_lit_fraction, "%.3f") << " %</td><td>"
        << format_number(v.visibility_rmse) << "</td><td>" << v.shading_pixels << "</td></tr>\n";
    }
    h << "</table>\n";
  }

  h << "<h2>Cost</h2>\n<table>\n<tr><th class=\"l\"></th><th>approximation</th>"
    << "<th>reference</th></tr>\n";
  row("render time (s)", format_number(in.approx.render_s, "%.3f"),
      format_number(in.reference.render_s, "%.3f"));
  row("build time (s)", format_number(in.approx.build_s, "%.3f"),
      format_number(in.reference.build_s, "%.3f"));
  row("samples per pixel", std::to_string(in.approx_scene.render.spp),
      std::to_string(in.reference_scene.render.spp));
  row("rays", std::to_string(in.approx.total_rays()), std::to_string(in.reference.total_rays()));
  row("memory (all structures)", format_bytes(in.approx.total_memory_bytes()),
      format_bytes(in.reference.total_memory_bytes()));
  h << "</table>\n";

  std::set<std::string> structures;
  for (const auto& [name, s] : in.approx.structures) structures.insert(name);
  for (const auto& [name, s] : in.reference.structures) structures.insert(name);
  if (!structures.empty()) {
    h << "<h2>Memory per structure</h2>\n<table>\n<tr><th class=\"l\">structure</th>"
      << "<th>approximation</th><th>reference</th></tr>\n";
    auto bytes_of = [](const RenderResult& r, const std::string& name) -> std::string {
      auto it = r.structures.find(name);
      return it == r.structures.end() ? "-" : format_bytes(it->second.memory_bytes);
    };
    for (const std::string& name : structures) {
      row(name, bytes_of(in.approx, name), bytes_of(in.reference, name));
    }
    h << "</table>\n";
  }
  h << "<p>Raw numbers: <a href=\"report.json\">report.json</a>; films with every channel: "
    << "<a href=\"approx.exr\">approx.exr</a>, <a href=\"reference.exr\">reference.exr</a>."
    << "</p>\n</body>\n</html>\n";
  return h.str();
}

Image display_rgb(const Image& film) {
  // The PNGs show radiance only; the EXRs keep the AOVs.
  return film.select({"R", "G", "B"});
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

  // Create the folder before the (long) renders so a bad path fails at once.
  create_output_folder(options.out_dir);
  auto out = [&](const char* name) { return (fs::path(options.out_dir) / name).string(); };

  RenderOptions render = options.render;
  render.progress_label = "approx";
  render.light_queries = true;
  const RenderResult approx = render_scene(scene, render);
  render.light_queries = false;
  render.progress_label = "reference";
  const RenderResult reference = render_scene(reference_scene, render);

  CompareResult result;
  result.comparison = compare_renders(approx, reference, options.region);
  result.approx_s = approx.render_s;
  result.reference_s = reference.render_s;
  result.approx_build_s = approx.build_s;
  result.reference_build_s = reference.build_s;

  write_image(approx.film, out("approx.exr"));
  write_image(reference.film, out("reference.exr"));
  write_image(display_rgb(approx.film), out("approx.png"));
  write_image(display_rgb(reference.film), out("reference.png"));
  result.error_scale = write_heatmap(error_image(approx.film, reference.film), out("error.png"));
  // The approximation's mip levels in false colour (0 where nothing is mip-mapped).
  write_heatmap(approx.film.select({"lod"}), out("lod.png"));

  const ReportInputs inputs{
      scene_path,        overrides,          scene,       reference_scene, approx, reference,
      result.comparison, result.error_scale, options.only};
  result.report_json_path = out("report.json");
  write_text_file_atomic(result.report_json_path, make_report_json(inputs).dump(2) + "\n");
  result.report_html_path = out("report.html");
  write_text_file_atomic(result.report_html_path, make_report_html(inputs));
  return result;
}

}  // namespace mapray
