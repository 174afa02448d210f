#include "renderer/sweep.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>
#include <system_error>

#include "renderer/compare.h"
#include "renderer/core/errors.h"
#include "renderer/core/text.h"
#include "renderer/memory_budget.h"
#include "renderer/metrics.h"

#ifndef MAPRAY_TOOLS_DIR
#define MAPRAY_TOOLS_DIR "tools"
#endif

extern char** environ;

namespace mapray {
namespace {

namespace fs = std::filesystem;

// A product this large is a typo (a missing comma split), not a sweep anyone will wait for.
constexpr size_t kMaxConfigurations = 10000;

struct ProcessOutcome {
  bool started = false;
  int exit_code = -1;
  std::string output;  // stdout and stderr, interleaved
};

// Runs argv[0] (searched on PATH when it has no '/') without a shell, so paths need no
// quoting, and captures its output so the library itself prints nothing.
ProcessOutcome run_process(const std::vector<std::string>& args) {
  ProcessOutcome outcome;
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    outcome.output = std::string("pipe: ") + std::strerror(errno);
    return outcome;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);

  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawn_error = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (spawn_error != 0) {
    close(fds[0]);
    outcome.output = args[0] + ": " + std::strerror(spawn_error);
    return outcome;
  }
  outcome.started = true;
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(fds[0], buffer, sizeof buffer);
    if (n > 0) {
      outcome.output.append(buffer, size_t(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return outcome;
}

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
  const std::vector<Vary>& varies;
  const std::vector<std::string>& lights;      // the reference's
  const std::vector<Approximation>& measured;  // the base scene's
  bool mirrors;  // the error on mirror pixels (a scene with environment maps)
};

void write_csv_header(std::ostream& csv, const Columns& columns) {
  for (const Vary& vary : columns.varies) csv << csv_field(vary.path) << ",";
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
  // A shadow technique's lookups are its queries alone, against exact rays at the same points
  // (light_queries.h): free of the pixel-sampling noise in the image-based figures above.
  for (const Approximation& a : columns.measured) {
    for (const auto& [column, value] : figure_columns(Figures{}, a.figure_groups()))
      csv << "," << csv_field(a.name + "." + column);
  }
  csv << "\n";
}

// One configuration's row; `settings`: its value of each varied path.
void write_csv_row(std::ostream& csv, const Columns& columns,
                   const std::vector<std::string>& settings, double time_s,
                   const RenderResult& approx, const Comparison& comparison) {
  for (const std::string& setting : settings) csv << csv_field(setting) << ",";
  csv << format_number(time_s, "%.6f") << "," << approx.total_memory_bytes() << ","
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
  for (const Approximation& a : columns.measured) {
    const auto found = approx.figures.find(a.name);
    const Figures figures = found == approx.figures.end() ? Figures{} : found->second;
    for (const auto& [column, value] : figure_columns(figures, a.figure_groups()))
      csv << "," << format_number(value, "%.9g");
  }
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
  const size_t count = count_configurations(varies);
  const SceneDesc base = load_scene(scene_path, overrides);
  const SceneDesc reference_scene = to_reference(base, options.reference_spp, options.only);
  // Each approximation's figures (figures.h), as columns named after it: the base scene's
  // approximations, so that every configuration writes the same columns.
  const std::vector<Approximation> measured = approximations(base);
  const Configurations configurations =
      load_configurations(scene_path, overrides, varies, count, reference_scene);
  // Before any render: each configuration is held beside the reference and their errors.
  check_memory_budget(reference_scene, options.render.max_memory_bytes, kFilmsHeldByComparisons);
  for (const SceneDesc& scene : configurations.scenes) {
    check_memory_budget(scene, options.render.max_memory_bytes, kFilmsHeldByComparisons);
  }

  create_output_folder(options.out_dir);

  RenderOptions render = options.render;
  render.max_memory_bytes = 0;  // checked above
  render.progress_label = "reference";
  const RenderResult reference = render_scene(reference_scene, render);
  if (options.log) {
    *options.log << "sweep: reference " << format_number(reference.build_s, "%.3f") << " s build + "
                 << format_number(reference.render_s, "%.3f") << " s render\n";
  }

  const Columns columns{varies, reference.light_names, measured, !base.envmaps.empty()};
  std::ostringstream csv;
  write_csv_header(csv, columns);
  render.light_queries = true;

  for (size_t n = 0; n < configurations.scenes.size(); ++n) {
    const SceneDesc& scene = configurations.scenes[n];
    render.progress_label = "config " + std::to_string(n + 1) + "/" + std::to_string(count);
    const RenderResult approx = render_scene(scene, render);
    const Comparison comparison = compare_renders(approx, reference, options.region);
    const double time_s = best_time(scene, render, options.repeats, approx);
    std::vector<std::string> settings;
    for (size_t i = 0; i < varies.size(); ++i)
      settings.push_back(varies[i].values[configurations.choices[n][i]]);
    write_csv_row(csv, columns, settings, time_s, approx, comparison);
    if (options.log) {
      *options.log << "sweep: [" << n + 1 << "/" << count << "] "
                   << describe(varies, configurations.choices[n]) << ": "
                   << format_number(time_s, "%.3f") << " s, rmse "
                   << format_number(comparison.image.rmse, "%.4g") << ", ssim "
                   << format_number(comparison.image.ssim, "%.4f") << "\n";
    }
  }

  if (options.reference_row) {
    // The ground truth's own cost, beside what approximates it (its error is zero by definition).
    render.light_queries = false;
    render.progress_label = "reference";
    const double time_s = best_time(reference_scene, render, options.repeats, reference);
    write_csv_row(csv, columns, std::vector<std::string>(varies.size(), "reference"), time_s,
                  reference, compare_renders(reference, reference, options.region));
  }

  SweepResult result;
  result.configurations = int(count);
  result.csv_path = (fs::path(options.out_dir) / "sweep.csv").string();
  result.plot_path = (fs::path(options.out_dir) / "sweep.png").string();
  write_text_file_atomic(result.csv_path, csv.str());
  plot(result.csv_path, result.plot_path, scene_path);
  return result;
}

}  // namespace mapray
