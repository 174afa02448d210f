// `mapray sweep`: render every combination of varied scene settings, compare each to one
// reference, and chart error against time (tools/plot_sweep.py).
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "renderer/analysis/metrics.h"
#include "renderer/pipeline/render.h"
#include "renderer/pipeline/scene_loader.h"

namespace mapray {

// One `--vary path=v1,v2,...`. Each value is TOML text, handed on as an Override.
struct Vary {
  std::string path;
  std::vector<std::string> values;
};

// Splits on the commas that are outside [] / {} and outside quoted strings, so
// `camera.position=[0,1,2],[0,1,3]` gives two values; values are trimmed of spaces.
// Throws UsageError for no '=', an empty path, an empty value, an unbalanced bracket or an
// unterminated quote.
Vary parse_vary(const std::string& argument);

struct SweepOptions {
  std::string out_dir;
  std::optional<int> reference_spp;   // overrides render.reference_spp of the scene
  std::optional<PixelRegion> region;  // metrics over these pixels only
  int repeats = 1;                    // time_s is the best of this many renders
  std::optional<std::string> only;    // as CompareOptions::only
  // Also a last row for the reference itself (every varied path "reference"): its time and
  // memory beside the configurations'.
  bool reference_row = false;
  RenderOptions render;
  std::ostream* log = nullptr;  // one line per configuration, when set
  // Only units [first, end) (0: the reference, n: the n-th configuration), one after another,
  // each written as out_dir/parts/unit-NNNNN.exr for merge_sweep (part_file.h); no CSV.
  struct Units {
    int first = 0, end = 0;
  };
  std::optional<Units> units;
};

struct SweepResult {
  int configurations = 0;
  std::string csv_path, plot_path;
};

// Renders to_reference(base scene) once, then every configuration of the cartesian product
// of `varies` (first --vary outermost), each = `overrides` + one Override per varied path,
// and writes out_dir/sweep.csv (one row per configuration; time_s is build + render time,
// memory_bytes the sum over built structures), then out_dir/sweep.png via plot_sweep.py.
// Every configuration is loaded and validated before anything is rendered.
// Throws UsageError (bad --vary, duplicate path, a configuration that changes the image
// size), SceneError, IoError, RuntimeFailure (also when plotting fails; the CSV is kept).
SweepResult run_sweep(const std::string& scene_path, const std::vector<Override>& overrides,
                      const std::vector<Vary>& varies, const SweepOptions& options);

// Loads and checks every configuration as run_sweep does, renders nothing, and returns the
// sweep's unit count: the reference and one per configuration. Throws as run_sweep.
int check_sweep(const std::string& scene_path, const std::vector<Override>& overrides,
                const std::vector<Vary>& varies, const SweepOptions& options);

// sweep.csv and sweep.png in out_dir from the parts its units wrote (out_dir/parts), the same
// as run_sweep's but for the time columns (each unit timed where it ran), read and compared on
// `threads` threads (0: all cores). Throws UsageError for parts of different sweeps and for
// missing units (naming them; nothing is written).
SweepResult merge_sweep(const std::string& out_dir, int threads, std::ostream* log);

// A CSV field, quoted when it holds a comma, quote or newline (RFC 4180).
std::string csv_field(const std::string& text);

}  // namespace mapray
