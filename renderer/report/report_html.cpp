#include <set>
#include <sstream>

#include "renderer/core/text.h"
#include "renderer/pipeline/approximations.h"
#include "renderer/report/compare_report.h"

namespace mapray {

namespace {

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

std::string percent(double fraction) {
  return format_number(100.0 * fraction, "%.3f") + " %";
}

// An image that shows the reference while hovered and toggles for good on a click.
std::string ab_image(const std::string& approx, const std::string& reference,
                     const std::string& css_class) {
  return "<img class=\"ab " + css_class + "\" src=\"" + approx + "\" data-a=\"" + approx +
         "\" data-b=\"" + reference + "\" alt=\"approximation; hover or click for the reference\">";
}

void write_head(std::ostringstream& h, const ReportInputs& in) {
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<title>mapray compare: " << html_escape(in.scene_path) << "</title>\n<style>\n"
    << "body{font-family:sans-serif;margin:1.5em;color:#222}\n"
    << ".images{display:flex;flex-wrap:wrap;gap:1em;align-items:flex-start}\n"
    << "figure{margin:0}figure img{max-width:100%;border:1px solid #ccc}\n"
    << "figcaption{text-align:center;font-weight:bold}figcaption.n{font-weight:normal}\n"
    << "img.ab{cursor:pointer}img.zoom{width:240px;image-rendering:pixelated}\n"
    << "table{border-collapse:collapse;margin:0.5em 0 1.5em}\n"
    << "th,td{border:1px solid #ccc;padding:0.25em 0.7em;text-align:right}\n"
    << "th{background:#f3f3f3}td.l,th.l{text-align:left}\n"
    << "</style>\n<script>\n"
    << "// Hover shows the reference, a click keeps it (or goes back); captions follow.\n"
    << "document.addEventListener('DOMContentLoaded', () => {\n"
    << "  for (const img of document.querySelectorAll('img.ab')) {\n"
    << "    let kept = false;\n"
    << "    const label = img.parentElement.querySelector('.which');\n"
    << "    const show = (ref) => {\n"
    << "      img.src = ref ? img.dataset.b : img.dataset.a;\n"
    << "      if (label) label.textContent = ref ? 'reference' : 'approximation';\n"
    << "    };\n"
    << "    img.addEventListener('mouseenter', () => show(!kept));\n"
    << "    img.addEventListener('mouseleave', () => show(kept));\n"
    << "    img.addEventListener('click', () => { kept = !kept; show(!kept); });\n"
    << "  }\n"
    << "});\n</script>\n</head>\n<body>\n<h1>" << html_escape(in.scene_path) << "</h1>\n";
  if (!in.overrides.empty()) {
    h << "<p>Overrides:";
    for (const Override& o : in.overrides)
      h << " <code>" << html_escape(o.path + "=" + o.value) << "</code>";
    h << "</p>\n";
  }
  h << "<p>Reference: "
    << (in.only
            ? "only <code>" + html_escape(*in.only) + "</code> swapped, everything else as written"
            : std::string("every approximation swapped"))
    << "; " << in.approx_scene.render.spp << " spp against " << in.reference_scene.render.spp
    << ".</p>\n";
}

void write_images(std::ostringstream& h, const ReportInputs& in) {
  const ImageMetrics& m = in.comparison.image;
  h << "<div class=\"images\">\n<figure>" << ab_image("approx.png", "reference.png", "")
    << "<figcaption><span class=\"which\">approximation</span></figcaption>"
    << "<figcaption class=\"n\">hover: reference; click: keep it</figcaption></figure>\n"
    << "<figure><img src=\"error.png\" alt=\"error heatmap\"><figcaption>mean |RGB error|, "
    << "scale 0 to " << html_escape(format_number(in.error_scale, "%.3g"))
    << "</figcaption></figure>\n</div>\n";
  h << "<h2>Image error</h2>\n<table>\n<tr><th class=\"l\">metric</th><th>value</th></tr>\n"
    << "<tr><th class=\"l\">RMSE (linear radiance)</th><td>" << format_number(m.rmse)
    << "</td></tr>\n<tr><th class=\"l\">PSNR (dB, peak 1)</th><td>"
    << format_number(m.psnr_db, "%.3f") << "</td></tr>\n<tr><th class=\"l\">SSIM (tone-mapped "
    << "luma)</th><td>" << format_number(m.ssim, "%.5f") << "</td></tr>\n</table>\n";
  const SilhouetteSplit& s = in.comparison.silhouette;
  h << "<h2>Silhouette and interior</h2>\n<p>Silhouette pixels: the two renders' primary hits "
    << "lie on different surfaces there (blue to cyan in the heatmap, same scale).</p>\n"
    << "<figure><img src=\"error_silhouette.png\" alt=\"error heatmap, silhouette marked\">"
    << "</figure>\n<table>\n<tr><th class=\"l\"></th><th>pixels</th><th>RMSE</th>"
    << "<th>share of squared error</th></tr>\n<tr><th class=\"l\">silhouette</th><td>"
    << s.silhouette_pixels << "</td><td>" << format_number(s.silhouette_rmse) << "</td><td>"
    << format_number(s.silhouette_share, "%.3f") << "</td></tr>\n<tr><th class=\"l\">"
    << "interior</th><td>" << (s.pixels - s.silhouette_pixels) << "</td><td>"
    << format_number(s.interior_rmse) << "</td><td>"
    << format_number(
           s.silhouette_share > 0.0 || s.interior_rmse > 0.0 ? 1.0 - s.silhouette_share : 0.0,
           "%.3f")
    << "</td></tr>\n</table>\n";
  if (const std::optional<ErrorSources>& e = in.comparison.sources) {
    h << "<p>Shares of the squared error (measured apart, so they need not add up to 1): "
      << "silhouettes " << format_number(e->silhouette, "%.3f") << ", the displaced surface's "
      << "shadows on itself " << format_number(e->self_shadowing, "%.3f")
      << ", self-occlusion and shading " << format_number(e->self_occlusion_and_shading, "%.3f")
      << ".</p>\n";
  }
}

// The worst squares of the error image, zoomed, each beside its heatmap (same scale).
void write_worst_regions(std::ostringstream& h, const ReportInputs& in) {
  h << "<h2>Worst regions</h2>\n";
  if (in.worst.empty()) {
    h << "<p>No pixel differs.</p>\n";
    return;
  }
  for (size_t k = 0; k < in.worst.size(); ++k) {
    const ErrorRegion& r = in.worst[k];
    const std::string name = "crop_" + std::to_string(k + 1);
    h << "<div class=\"images\">\n<figure>"
      << ab_image(name + "_approx.png", name + "_reference.png", "zoom")
      << "<figcaption><span class=\"which\">approximation</span></figcaption></figure>\n"
      << "<figure><img class=\"zoom\" src=\"" << name << "_error.png\" alt=\"error\">"
      << "<figcaption class=\"n\">pixels " << r.pixels.x0 << ".." << r.pixels.x1 - 1 << " x "
      << r.pixels.y0 << ".." << r.pixels.y1 - 1 << ", mean error "
      << format_number(r.mean_error, "%.3g") << "</figcaption></figure>\n</div>\n";
  }
}

void write_figure_rows(std::ostringstream& h, const Figures& f) {
  auto row = [&h](const std::string& label, const std::string& value) {
    h << "<tr><th class=\"l\">" << html_escape(label) << "</th><td>" << html_escape(value)
      << "</td></tr>\n";
  };
  row("build (s)", format_number(f.build_s, "%.3f"));
  row("memory", format_bytes(f.memory_bytes, 2));
  if (f.extra_primitives) row("extra primitives", std::to_string(f.extra_primitives));
  if (f.light_view_rays) row("rays from the light at build", std::to_string(f.light_view_rays));
  for (const std::string& w : f.warnings) row("warning", w);
  if (f.refinement) {
    const RefinementFigures& r = *f.refinement;
    row("triangles", std::to_string(r.triangles));
    row("refine / displace (s)",
        format_number(r.refine_s, "%.3f") + " / " + format_number(r.displace_s, "%.3f"));
    row("vertex arrays / share of the BVH",
        format_bytes(r.vertex_bytes, 2) + " / " + format_bytes(r.bvh_bytes, 2));
  }
  if (f.grid) {
    const GridFigures& g = *f.grid;
    row("grid: active voxels / leaves",
        std::to_string(g.active_voxels) + " / " + std::to_string(g.leaf_nodes));
    row("grid: bytes / a dense grid's",
        format_bytes(f.memory_bytes, 2) + " / " + format_bytes(g.dense_bytes, 2));
    row("lookups per second: grid / exact",
        format_number(g.lookups_per_s, "%.3g") + " / " + format_number(g.exact_per_s, "%.3g"));
    row("lookups outside the grid", percent(g.outside_fraction));
  }
  if (!f.lookups) return;
  const LightQueryStats& q = *f.lookups;
  row("lookups (primary hits)", std::to_string(q.queries));
  row("ns per lookup: technique / exact rays", format_number(q.technique_ns_per_query(), "%.1f") +
                                                   " / " +
                                                   format_number(q.ray_ns_per_query(), "%.1f"));
  row("lookups: mismatch (false shadow + false lit)", percent(q.mismatch_fraction) + " (" +
                                                          percent(q.false_shadow_fraction) + " + " +
                                                          percent(q.false_lit_fraction) + ")");
  row("lookups: visibility RMSE", format_number(q.visibility_rmse));
  if (q.traced_fraction > 0) row("light samples traced exactly", percent(q.traced_fraction));
}

// A section per approximation: its setting against the reference's and its figures; a light's
// shadow adds the image's visibility metrics for that light.
void write_approximations(std::ostringstream& h, const ReportInputs& in) {
  h << "<h2>Approximations</h2>\n";
  const std::vector<Approximation> all = approximations(in.approx_scene);
  if (all.empty()) h << "<p>None: the scene is its own reference.</p>\n";
  for (const Approximation& a : all) {
    const std::string state = !a.in_use              ? " (not in use: no object reads it)"
                              : !swapped(a, in.only) ? " (kept as written: not --only)"
                              : a.is_reference       ? " (already the reference)"
                                                     : "";
    h << "<h3>" << html_escape(a.name) << "</h3>\n<p><code>" << html_escape(a.setting)
      << "</code> against <code>" << html_escape(a.reference) << "</code>" << html_escape(state)
      << "</p>\n<table>\n";
    const auto found = in.approx.figures.find(a.name);
    write_figure_rows(h, found == in.approx.figures.end() ? Figures{} : found->second);
    for (const auto& [light, v] : in.comparison.lights) {
      if (light_shadow_name(light) != a.name) continue;
      h << "<tr><th class=\"l\">image: mismatch (false shadow + false lit)</th><td>"
        << percent(v.mismatch_fraction) << " (" << percent(v.false_shadow_fraction) << " + "
        << percent(v.false_lit_fraction) << ")</td></tr>\n<tr><th class=\"l\">image: visibility "
        << "RMSE over " << v.shading_pixels << " pixels</th><td>"
        << format_number(v.visibility_rmse) << "</td></tr>\n";
    }
    h << "</table>\n";
  }
}

void write_costs(std::ostringstream& h, const ReportInputs& in) {
  auto row = [&h](const std::string& label, const std::string& a, const std::string& b) {
    h << "<tr><th class=\"l\">" << html_escape(label) << "</th><td>" << html_escape(a)
      << "</td><td>" << html_escape(b) << "</td></tr>\n";
  };
  h << "<h2>Cost</h2>\n<table>\n<tr><th class=\"l\"></th><th>approximation</th>"
    << "<th>reference</th></tr>\n";
  row("render time (s)", format_number(in.approx.render_s, "%.3f"),
      format_number(in.reference.render_s, "%.3f"));
  row("build time (s)", format_number(in.approx.build_s, "%.3f"),
      format_number(in.reference.build_s, "%.3f"));
  row("rays", std::to_string(in.approx.total_rays()), std::to_string(in.reference.total_rays()));
  row("memory (all structures)", format_bytes(in.approx.total_memory_bytes(), 2),
      format_bytes(in.reference.total_memory_bytes(), 2));
  std::set<std::string> structures;
  for (const auto& [name, s] : in.approx.structures) structures.insert(name);
  for (const auto& [name, s] : in.reference.structures) structures.insert(name);
  auto bytes_of = [](const RenderResult& r, const std::string& name) -> std::string {
    auto it = r.structures.find(name);
    return it == r.structures.end() ? "-" : format_bytes(it->second.memory_bytes, 2);
  };
  for (const std::string& name : structures)
    row("memory: " + name, bytes_of(in.approx, name), bytes_of(in.reference, name));
  h << "</table>\n";
}

}  // namespace

std::string make_report_html(const ReportInputs& in) {
  std::ostringstream h;
  write_head(h, in);
  write_images(h, in);
  write_worst_regions(h, in);
  write_approximations(h, in);
  write_costs(h, in);
  h << "<p>Raw numbers: <a href=\"report.json\">report.json</a>; films with every channel: "
    << "<a href=\"approx.exr\">approx.exr</a>, <a href=\"reference.exr\">reference.exr</a>."
    << "</p>\n</body>\n</html>\n";
  return h.str();
}

}  // namespace mapray
