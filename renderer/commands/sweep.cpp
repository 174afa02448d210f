#include "renderer/commands/sweep.h"

#include <unistd.h>

#include <algorithm>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <system_error>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "renderer/analysis/metrics.h"
#include "renderer/commands/compare.h"
#include "renderer/core/errors.h"
#include "renderer/core/process.h"
#include "renderer/core/text.h"
#include "renderer/integrator/frame.h"
#include "renderer/parts/part_file.h"
#include "renderer/parts/whole_number.h"
#include "renderer/pipeline/approximations.h"
#include "renderer/pipeline/memory_budget.h"

#ifndef MAPRAY_TOOLS_DIR
#define MAPRAY_TOOLS_DIR "tools"
#endif

namespace mapray {
namespace {

namespace fs = std::filesystem;

// A product this large is a typo (a missing comma split), not a sweep anyone will wait for.
constexpr size_t kMaxConfigurations = 10000;

std::string tail(const std::string& text, size_t max_chars = 2000) {
  const std::string t = trim(text);
  return t.size() <= max_chars ? t : "..." + t.substr(t.size() - max_chars);
}

void plot(const std::string& csv_path, const std::string& png_path, const std::string& title) {
  const fs::path script = fs::path(MAPRAY_TOOLS_DIR) / "plot_sweep.py";
  if (!fs::exists(script)) {
    throw RuntimeFailure("sweep: plot script not found: " + script.string() + " (" + csv_path +
                         " was written)");
  }
  // Debian's interpreter first: it has python3-matplotlib, which a python3 earlier on PATH
  // (a virtualenv, pyenv) often lacks.
  std::vector<std::string> interpreters;
  if (access("/usr/bin/python3", X_OK) == 0) interpreters.push_back("/usr/bin/python3");
  interpreters.push_back("python3");

  std::string failures;
  for (const std::string& python : interpreters) {
    const ProcessOutcome outcome =
        run_process({python, script.string(), csv_path, png_path, "--title", title});
    if (outcome.started && outcome.exit_code == 0) return;
    failures += "\n" + python +
                (outcome.started ? " exited with " + std::to_string(outcome.exit_code)
                                 : std::string(" could not be started")) +
                ": " + tail(outcome.output);
  }
  throw RuntimeFailure("sweep: plotting " + csv_path + " failed (the CSV was written):" + failures);
}

std::string describe(const std::vector<Vary>& varies, const std::vector<size_t>& choice) {
  std::string s;
  for (size_t i = 0; i < varies.size(); ++i) {
    if (i) s += " ";
    s += varies[i].path + "=" + varies[i].values[choice[i]];
  }
  return s;
}

// The size of the product of `varies`; UsageError for a path given twice, one with no values,
// or a product over kMaxConfigurations.
size_t count_configurations(const std::vector<Vary>& varies) {
  if (varies.empty()) throw UsageError("sweep: give at least one --vary PATH=V1,V2,...");
  std::set<std::string> paths;
  size_t count = 1;
  for (const Vary& vary : varies) {
    if (!paths.insert(vary.path).second) {
      throw UsageError("sweep: --vary " + vary.path + " is given twice");
    }
    if (vary.values.empty()) throw UsageError("sweep: --vary " + vary.path + " has no values");
    count *= vary.values.size();
    if (count > kMaxConfigurations) {
      throw UsageError("sweep: more than " + std::to_string(kMaxConfigurations) +
                       " configurations");
    }
  }
  return count;
}

struct Configurations {
  std::vector<std::vector<size_t>> choices;  // per configuration, a value index per --vary
  std::vector<SceneDesc> scenes;
};

// Loads every configuration first: a bad value in the last one must not cost the renders
// of all the others.
Configurations load_configurations(const std::string& scene_path,
                                   const std::vector<Override>& overrides,
                                   const std::vector<Vary>& varies, size_t count,
                                   const SceneDesc& reference_scene) {
  Configurations out;
  std::vector<size_t> choice(varies.size(), 0);
  for (size_t n = 0; n < count; ++n) {
    std::vector<Override> config = overrides;
    for (size_t i = 0; i < varies.size(); ++i) {
      config.push_back({varies[i].path, varies[i].values[choice[i]]});
    }
    SceneDesc scene = load_scene(scene_path, config);
    if (scene.render.width != reference_scene.render.width ||
        scene.render.height != reference_scene.render.height) {
      throw UsageError("sweep: " + describe(varies, choice) + " renders " +
                       std::to_string(scene.render.width) + "x" +
                       std::to_string(scene.render.height) + " but the reference is " +
                       std::to_string(reference_scene.render.width) + "x" +
                       std::to_string(reference_scene.render.height) +
                       "; a sweep compares the same pixels, so it cannot vary the resolution");
    }
    out.scenes.push_back(std::move(scene));
    out.choices.push_back(choice);
    // Odometer step, last --vary fastest.
    for (size_t i = varies.size(); i-- > 0;) {
      if (++choice[i] < varies[i].values.size()) break;
      choice[i] = 0;
    }
  }
  return out;
}

// What names the CSV's columns, the same for every row.
struct Columns {
  std::vector<std::string> varied;   // the --vary paths
  std::vector<std::string> lights;   // the reference's
  std::vector<std::string> figures;  // "APPROXIMATION.COLUMN" of the base scene's approximations
  bool mirrors = false;              // the error on mirror pixels (a scene with environment maps)
};

// What a configuration's render gives its row besides its error against the reference.
struct SweepRow {
  std::vector<std::string> settings;  // its value of each varied path
  double time_s = 0.0;
  uint64_t memory_bytes = 0;
  std::vector<double> figures;  // in Columns::figures' order
};

void write_csv_header(std::ostream& csv, const Columns& columns) {
  for (const std::string& path : columns.varied) csv << csv_field(path) << ",";
  csv << "time_s,memory_bytes,rmse,psnr_db,ssim";
  if (columns.mirrors) {
    csv << ",mirror_pixels,mirror_rmse,mirror_psnr_db,mirror_in_mirror_pixels,"
           "mirror_in_mirror_rmse,mirror_surroundings_rmse";
  }
  for (const std::string& light : columns.lights) {
    csv << "," << csv_field(light + ".mismatch_fraction") << ","
        << csv_field(light + ".false_shadow_fraction") << ","
        << csv_field(light + ".false_lit_fraction");
  }
  for (const std::string& figure : columns.figures) csv << "," << csv_field(figure);
  csv << "\n";
}

void write_csv_row(std::ostream& csv, const Columns& columns, const SweepRow& row,
                   const Comparison& comparison) {
  for (const std::string& setting : row.settings) csv << csv_field(setting) << ",";
  csv << format_number(row.time_s, "%.6f") << "," << row.memory_bytes << ","
      << format_number(comparison.image.rmse, "%.9g") << ","
      << format_number(comparison.image.psnr_db, "%.6f") << ","
      << format_number(comparison.image.ssim, "%.9g");
  if (columns.mirrors) {
    const MirrorError& m = comparison.mirrors;
    csv << "," << m.all.pixels << "," << format_number(m.all.rmse, "%.9g") << ","
        << format_number(m.all.psnr_db, "%.6f") << "," << m.mirror_in_mirror.pixels << ","
        << format_number(m.mirror_in_mirror.rmse, "%.9g") << ","
        << format_number(m.surroundings.rmse, "%.9g");
  }
  for (const std::string& light : columns.lights) {
    const VisibilityMetrics& v = comparison.lights.at(light);
    csv << "," << format_number(v.mismatch_fraction, "%.9g") << ","
        << format_number(v.false_shadow_fraction, "%.9g") << ","
        << format_number(v.false_lit_fraction, "%.9g");
  }
  for (const double value : row.figures) csv << "," << format_number(value, "%.9g");
  csv << "\n";
}

// Build + render time, best of `repeats` renders (`first` is one). Build time counts: for
// map-based techniques it is much of the cost being traded. Renders are deterministic, so
// repeats only tighten the time (best of N: noise only adds).
double best_time(const SceneDesc& scene, const RenderOptions& render, int repeats,
                 const RenderResult& first) {
  double time_s = first.build_s + first.render_s;
  for (int repeat = 1; repeat < repeats; ++repeat) {
    const RenderResult again = render_scene(scene, render);
    time_s = std::min(time_s, again.build_s + again.render_s);
  }
  return time_s;
}

// Everything a sweep's units share, loaded and checked before anything renders.
struct SweepPlan {
  std::string scene_path;
  SceneDesc base, reference_scene;
  std::vector<Approximation> measured;  // the base scene's
  Configurations configurations;
  std::vector<Vary> varies;
  SweepOptions options;
  RenderOptions render;  // memory checked already
};

SweepPlan plan_sweep(const std::string& scene_path, const std::vector<Override>& overrides,
                     const std::vector<Vary>& varies, const SweepOptions& options) {
  const size_t count = count_configurations(varies);
  SweepPlan plan{scene_path,    load_scene(scene_path, overrides), {}, {}, {}, varies, options,
                 options.render};
  plan.reference_scene = to_reference(plan.base, options.reference_spp, options.only);
  check_region(options.region, plan.reference_scene.render.width,
               plan.reference_scene.render.height);
  // Each approximation's figures (figures.h), as columns named after it: the base scene's
  // approximations, so that every configuration writes the same columns.
  plan.measured = approximations(plan.base);
  plan.configurations =
      load_configurations(scene_path, overrides, varies, count, plan.reference_scene);
  // Before any render: each configuration is held beside the reference and their errors.
  check_memory_budget(plan.reference_scene, options.render.max_memory_bytes,
                      kFilmsHeldByComparisons);
  for (const SceneDesc& scene : plan.configurations.scenes)
    check_memory_budget(scene, options.render.max_memory_bytes, kFilmsHeldByComparisons);
  // Checked above for the films; each render's bakes and light maps are charged beside them.
  plan.render.films_held = kFilmsHeldByComparisons;
  return plan;
}

// The settings a sweep's parts share beyond the base scene: a part of another sweep of the
// same scene must not merge.
std::string sweep_settings(const SweepPlan& plan) {
  std::ostringstream out;
  for (const Vary& vary : plan.varies) {
    out << vary.path << "=";
    for (const std::string& value : vary.values) out << value << "\x1f";
    out << "\n";
  }
  const SweepOptions& o = plan.options;
  out << "reference_spp=" << (o.reference_spp ? std::to_string(*o.reference_spp) : "scene")
      << "\nonly=" << o.only.value_or("") << "\nrepeats=" << o.repeats
      << "\nreference_row=" << o.reference_row << "\nregion=";
  if (o.region)
    out << o.region->x0 << "," << o.region->y0 << "," << o.region->x1 << "," << o.region->y1;
  out << "\n";
  return out.str();
}

Columns sweep_columns(const SweepPlan& plan, const RenderResult& reference) {
  Columns columns;
  for (const Vary& vary : plan.varies) columns.varied.push_back(vary.path);
  columns.lights = reference.light_names;
  for (const Approximation& a : plan.measured) {
    for (const auto& [column, value] : figure_columns(Figures{}, a.figure_groups()))
      columns.figures.push_back(a.name + "." + column);
  }
  columns.mirrors = !plan.base.envmaps.empty();
  return columns;
}

SweepRow make_row(const SweepPlan& plan, std::vector<std::string> settings, double time_s,
                  const RenderResult& result) {
  SweepRow row{std::move(settings), time_s, result.total_memory_bytes(), {}};
  for (const Approximation& a : plan.measured) {
    const auto found = result.figures.find(a.name);
    const Figures figures = found == result.figures.end() ? Figures{} : found->second;
    for (const auto& [column, value] : figure_columns(figures, a.figure_groups()))
      row.figures.push_back(value);
  }
  return row;
}

RenderResult render_reference(const SweepPlan& plan) {
  RenderOptions render = plan.render;
  render.progress_label = "reference";
  return render_scene(plan.reference_scene, render);
}

// The ground truth's own cost, beside what approximates it (its error is zero by definition).
SweepRow reference_row(const SweepPlan& plan, const RenderResult& reference) {
  RenderOptions render = plan.render;
  render.progress_label = "reference";
  const double time_s = best_time(plan.reference_scene, render, plan.options.repeats, reference);
  return make_row(plan, std::vector<std::string>(plan.varies.size(), "reference"), time_s,
                  reference);
}

// Configuration n (from 0): its film and its row.
std::pair<RenderResult, SweepRow> render_configuration(const SweepPlan& plan, size_t n) {
  const SceneDesc& scene = plan.configurations.scenes[n];
  RenderOptions render = plan.render;
  render.light_queries = true;
  render.progress_label =
      "config " + std::to_string(n + 1) + "/" + std::to_string(plan.configurations.scenes.size());
  RenderResult approx = render_scene(scene, render);
  const double time_s = best_time(scene, render, plan.options.repeats, approx);
  std::vector<std::string> settings;
  for (size_t i = 0; i < plan.varies.size(); ++i)
    settings.push_back(plan.varies[i].values[plan.configurations.choices[n][i]]);
  SweepRow row = make_row(plan, std::move(settings), time_s, approx);
  return {std::move(approx), std::move(row)};
}

void log_configuration(std::ostream* log, size_t n, size_t count, const std::string& what,
                       const SweepRow& row, const Comparison& comparison) {
  if (!log) return;
  *log << "sweep: [" << n + 1 << "/" << count << "] " << what << ": "
       << format_number(row.time_s, "%.3f") << " s, rmse "
       << format_number(comparison.image.rmse, "%.4g") << ", ssim "
       << format_number(comparison.image.ssim, "%.4f") << "\n";
}

SweepResult finish_sweep(const std::string& out_dir, const std::string& csv,
                         const std::string& title, size_t count) {
  SweepResult result;
  result.configurations = int(count);
  result.csv_path = (fs::path(out_dir) / "sweep.csv").string();
  result.plot_path = (fs::path(out_dir) / "sweep.png").string();
  write_text_file_atomic(result.csv_path, csv);
  plot(result.csv_path, result.plot_path, title);
  return result;
}

nlohmann::json row_json(const SweepRow& row) {
  return {{"settings", row.settings},
          {"time_s", row.time_s},
          {"memory_bytes", row.memory_bytes},
          {"figures", row.figures}};
}

SweepRow row_from_json(const nlohmann::json& j) {
  return {j.at("settings").get<std::vector<std::string>>(), j.at("time_s").get<double>(),
          j.at("memory_bytes").get<uint64_t>(), j.at("figures").get<std::vector<double>>()};
}

std::string unit_part_path(const std::string& out_dir, int unit) {
  char name[32];
  std::snprintf(name, sizeof(name), "unit-%05d.exr", unit);
  return (fs::path(out_dir) / "parts" / name).string();
}

// Unit 0 is the reference, unit n the n-th configuration: renders it and writes its part.
void run_sweep_unit(const SweepPlan& plan, int unit) {
  const int count = static_cast<int>(plan.configurations.scenes.size());
  RenderResult result;
  nlohmann::json extra;
  std::string name;
  if (unit == 0) {
    result = render_reference(plan);
    const Columns columns = sweep_columns(plan, result);
    extra = {{"varied", columns.varied},
             {"lights", columns.lights},
             {"figures", columns.figures},
             {"mirrors", columns.mirrors},
             {"configurations", count}};
    if (const auto& r = plan.options.region) extra["region"] = {r->x0, r->y0, r->x1, r->y1};
    if (plan.options.reference_row) extra["reference_row"] = row_json(reference_row(plan, result));
    name = "reference";
  } else {
    auto [approx, row] = render_configuration(plan, size_t(unit - 1));
    result = std::move(approx);
    extra = {{"row", row_json(row)}};
    name = "config " + std::to_string(unit) + "/" + std::to_string(count);
  }
  PartHeader header = render_part_header("sweep", plan.base, sweep_settings(plan), result, {});
  header.scene = plan.scene_path;
  header.unit = name;
  header.extra = extra;
  header.extra["unit"] = unit;
  const std::string path = unit_part_path(plan.options.out_dir, unit);
  create_output_folder(fs::path(path).parent_path().string());
  write_part(header, result, path);
}

}  // namespace

Vary parse_vary(const std::string& argument) {
  const auto fail = [&](const std::string& why) -> UsageError {
    return UsageError("--vary " + argument + ": " + why + " (expected PATH=V1,V2,...)");
  };
  const size_t equals = argument.find('=');
  if (equals == std::string::npos) throw fail("no '='");
  Vary vary;
  vary.path = trim(argument.substr(0, equals));
  if (vary.path.empty()) throw fail("empty path");

  const std::string text = argument.substr(equals + 1);
  std::vector<char> open;  // closing brackets still expected, innermost last
  char quote = 0;          // the quote character of the string being read, or 0
  std::string current;
  const auto finish_value = [&]() {
    std::string value = trim(current);
    if (value.empty()) throw fail("empty value");
    vary.values.push_back(std::move(value));
    current.clear();
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quote) {
      current += c;
      // TOML basic strings ("...") have backslash escapes; literal strings ('...') do not.
      if (quote == '"' && c == '\\' && i + 1 < text.size()) {
        current += text[++i];
      } else if (c == quote) {
        quote = 0;
      }
      continue;
    }
    switch (c) {
      case '"':
      case '\'':
        quote = c;
        break;
      case '[':
        open.push_back(']');
        break;
      case '{':
        open.push_back('}');
        break;
      case ']':
      case '}':
        if (open.empty() || open.back() != c) {
          throw fail(std::string("unbalanced '") + c + "'");
        }
        open.pop_back();
        break;
      case ',':
        if (open.empty()) {
          finish_value();
          continue;
        }
        break;
      default:
        break;
    }
    current += c;
  }
  if (quote) throw fail(std::string("unterminated ") + quote + " string");
  if (!open.empty()) throw fail(std::string("missing '") + open.back() + "'");
  finish_value();
  return vary;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

SweepResult run_sweep(const std::string& scene_path, const std::vector<Override>& overrides,
                      const std::vector<Vary>& varies, const SweepOptions& options) {
  const SweepPlan plan = plan_sweep(scene_path, overrides, varies, options);
  const int count = static_cast<int>(plan.configurations.scenes.size());
  if (const auto& u = options.units;
      u && (u->first < 0 || u->end > count + 1 || u->first >= u->end))
    throw UsageError("--unit " + std::to_string(u->first) + ":" + std::to_string(u->end) +
                     ": this sweep has units 0 (the reference) to " + std::to_string(count));
  create_output_folder(options.out_dir);
  if (options.units) {
    for (int unit = options.units->first; unit < options.units->end; ++unit)
      run_sweep_unit(plan, unit);
    return SweepResult{};
  }
  const RenderResult reference = render_reference(plan);
  if (options.log) {
    *options.log << "sweep: reference " << format_number(reference.build_s, "%.3f") << " s build + "
                 << format_number(reference.render_s, "%.3f") << " s render\n";
  }
  const Columns columns = sweep_columns(plan, reference);
  std::ostringstream csv;
  write_csv_header(csv, columns);
  for (size_t n = 0; n < size_t(count); ++n) {
    const auto [approx, row] = render_configuration(plan, n);
    const Comparison comparison = compare_renders(approx, reference, options.region);
    write_csv_row(csv, columns, row, comparison);
    log_configuration(options.log, n, size_t(count),
                      describe(varies, plan.configurations.choices[n]), row, comparison);
  }
  if (options.reference_row) {
    write_csv_row(csv, columns, reference_row(plan, reference),
                  compare_renders(reference, reference, options.region));
  }
  return finish_sweep(options.out_dir, csv.str(), scene_path, size_t(count));
}

int check_sweep(const std::string& scene_path, const std::vector<Override>& overrides,
                const std::vector<Vary>& varies, const SweepOptions& options) {
  return static_cast<int>(
             plan_sweep(scene_path, overrides, varies, options).configurations.scenes.size()) +
         1;
}

namespace {

SweepResult merge_sweep_parts(const std::string& out_dir, int threads, std::ostream* log);

}  // namespace

SweepResult merge_sweep(const std::string& out_dir, int threads, std::ostream* log) {
  try {
    return merge_sweep_parts(out_dir, threads, log);
  } catch (const nlohmann::json::exception& e) {
    throw UsageError("sweep --merge " + out_dir + ": a part's description lacks what a sweep " +
                     "part holds (" + e.what() + ")");
  } catch (const WholeNumberError& e) {
    throw UsageError("sweep --merge " + out_dir + ": a part's description is damaged (" +
                     e.what() + ")");
  }
}

namespace {

SweepResult merge_sweep_parts(const std::string& out_dir, int threads, std::ostream* log) {
  const std::vector<std::string> paths = part_files_in((fs::path(out_dir) / "parts").string());
  if (paths.empty())
    throw UsageError("sweep --merge " + out_dir + ": no parts in " + out_dir + "/parts");
  const std::vector<PartHeader> headers = read_job_parts(paths, "sweep");
  std::map<int, size_t> units;  // unit -> part
  for (size_t p = 0; p < headers.size(); ++p) {
    const int unit = whole_number(headers[p].extra.at("unit"), "its unit");
    if (!units.emplace(unit, p).second)
      throw UsageError(paths[units[unit]] + " and " + paths[p] + " are both " + headers[p].unit);
  }
  const auto reference_part = units.find(0);
  if (reference_part == units.end())
    throw UsageError("cannot merge " + out_dir +
                     ": the reference (unit 0) is missing; nothing was written");
  const PartHeader& ref = headers[reference_part->second];
  const int count = whole_number(ref.extra.at("configurations"), "its configuration count");
  if (count < 0 || size_t(count) > kMaxConfigurations)
    throw UsageError(paths[reference_part->second] + ": a damaged part: it claims " +
                     std::to_string(count) + " configurations");
  std::string missing;
  for (int unit = 1; unit <= count; ++unit)
    if (!units.count(unit)) missing += (missing.empty() ? "" : ", ") + std::to_string(unit);
  if (!missing.empty())
    throw UsageError("cannot merge " + out_dir + ": configuration units " + missing + " of " +
                     std::to_string(count) + " are missing; nothing was written");
  Columns columns;
  columns.varied = ref.extra.at("varied").get<std::vector<std::string>>();
  columns.lights = ref.extra.at("lights").get<std::vector<std::string>>();
  columns.figures = ref.extra.at("figures").get<std::vector<std::string>>();
  columns.mirrors = ref.extra.at("mirrors").get<bool>();
  std::optional<PixelRegion> region;
  if (ref.extra.contains("region")) {
    const auto r = whole_numbers(ref.extra["region"], "its region");
    region = PixelRegion{r.at(0), r.at(1), r.at(2), r.at(3)};
  }
  RenderResult reference;
  reference.film = read_part_film(ref, paths[reference_part->second]);
  reference.light_names = columns.lights;
  std::ostringstream csv;
  write_csv_header(csv, columns);
  // Each configuration's part read and compared on its own thread (reading a film is most of
  // the merge), the rows then written in order.
  std::vector<Comparison> comparisons(static_cast<size_t>(count));
  tbb::task_arena(resolve_threads(threads)).execute([&] {
    tbb::parallel_for(1, count + 1, [&](int unit) {
      RenderResult approx;
      approx.film = read_part_film(headers[units.at(unit)], paths[units.at(unit)]);
      comparisons[size_t(unit - 1)] = compare_renders(approx, reference, region);
    });
  });
  for (int unit = 1; unit <= count; ++unit) {
    const SweepRow row = row_from_json(headers[units[unit]].extra.at("row"));
    write_csv_row(csv, columns, row, comparisons[size_t(unit - 1)]);
    log_configuration(log, size_t(unit - 1), size_t(count), headers[units[unit]].unit, row,
                      comparisons[size_t(unit - 1)]);
  }
  if (ref.extra.contains("reference_row")) {
    write_csv_row(csv, columns, row_from_json(ref.extra["reference_row"]),
                  compare_renders(reference, reference, region));
  }
  return finish_sweep(out_dir, csv.str(), ref.scene, size_t(count));
}

}  // namespace

}  // namespace mapray
