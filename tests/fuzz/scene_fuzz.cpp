// Fuzz driver for the scene parser, loader, builder and renderer: mutated scene files are
// loaded, checked against a memory budget, and rendered small; every fourth input is instead a
// seed scene whose asset file (a .vdb grid, an EXR or PNG image, a glTF mesh) is a mutated
// copy (asset_mutator.h), and every eighth a mutated frames file or merge (command_inputs.h).
// A finding is anything but a clean SceneError or a finite image: another exception, a hang,
// memory past a limit, a NaN, infinite or negative pixel, and (under the sanitizers) any
// report. Runs deterministically: input i of seed s is always the same text, so
// `--start i --count 1` replays a finding.
//
//   mapray_fuzz --corpus DIR [--seconds S] [--count N] [--seed S] [--start I]
//               [--findings DIR] [--timeout S] [--max-rss-mb M] [--print I]
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <typeinfo>
#include <vector>

#include "renderer/core/errors.h"
#include "renderer/core/warnings.h"
#include "renderer/lights/rect_light.h"
#include "renderer/pipeline/approximations.h"
#include "renderer/pipeline/memory_budget.h"
#include "renderer/pipeline/render.h"
#include "renderer/pipeline/scene_loader.h"
#include "renderer/textures/procedural_solid.h"
#include "tests/fuzz/asset_mutator.h"
#include "tests/fuzz/bad_pixel.h"
#include "tests/fuzz/command_inputs.h"
#include "tests/fuzz/hostile_files.h"
#include "tests/fuzz/scene_mutator.h"

namespace mapray::fuzz {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Options {
  std::string corpus;
  double seconds = 0.0;  // 0: no time limit
  uint64_t count = 0;    // 0: no count limit
  uint64_t seed = 1;
  uint64_t start = 0;
  std::string findings;
  double timeout_s = 30.0;
  uint64_t max_rss_mb = 4096;
  int64_t print = -1;
};

// What a mutant may hold: far below a machine's memory, so that the budget is exercised.
constexpr uint64_t kBudgetBytes = uint64_t(256) << 20;

[[noreturn]] void usage(const std::string& problem) {
  std::fprintf(stderr,
               "mapray_fuzz: %s\nusage: mapray_fuzz --corpus DIR [--seconds S] [--count N] "
               "[--seed S] [--start I] [--findings DIR] [--timeout S] [--max-rss-mb M] "
               "[--print I]\n",
               problem.c_str());
  std::exit(2);
}

Options parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) usage("missing value after " + flag);
    const std::string value = argv[++i];
    try {
      if (flag == "--corpus")
        o.corpus = value;
      else if (flag == "--seconds")
        o.seconds = std::stod(value);
      else if (flag == "--count")
        o.count = std::stoull(value);
      else if (flag == "--seed")
        o.seed = std::stoull(value);
      else if (flag == "--start")
        o.start = std::stoull(value);
      else if (flag == "--findings")
        o.findings = value;
      else if (flag == "--timeout")
        o.timeout_s = std::stod(value);
      else if (flag == "--max-rss-mb")
        o.max_rss_mb = std::stoull(value);
      else if (flag == "--print")
        o.print = std::stoll(value);
      else
        usage("unknown option " + flag);
    } catch (const std::logic_error&) {
      usage("bad value for " + flag + ": " + value);
    }
  }
  if (o.corpus.empty()) usage("--corpus is required");
  if (o.seconds <= 0.0 && o.count == 0) usage("give --seconds or --count");
  if (o.findings.empty()) o.findings = (fs::temp_directory_path() / "mapray-fuzz").string();
  return o;
}

std::vector<SeedScene> read_corpus(const std::string& folder) {
  std::vector<SeedScene> seeds;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (entry.path().extension() != ".toml") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    seeds.push_back({entry.path().string(), text.str()});
  }
  std::sort(seeds.begin(), seeds.end(),
            [](const SeedScene& a, const SeedScene& b) { return a.path < b.path; });
  if (seeds.empty()) usage("no .toml files under " + folder);
  return seeds;
}

// Renders stay small: the mutant's values were all validated and budgeted as written.
void make_small(SceneDesc& scene) {
  scene.render.width = std::min(scene.render.width, 24);
  scene.render.height = std::min(scene.render.height, 16);
  scene.render.spp = std::min(scene.render.spp, 2);
  for (auto& [name, light] : scene.lights) {
    std::shared_ptr<LightDesc> small = light->clone();
    small->shadow.resolution = std::min(small->shadow.resolution, 64);
    if (auto* rect = dynamic_cast<RectLightDesc*>(small.get()))
      rect->samples = std::min(rect->samples, 4);
    light = small;
  }
  // A bake as fine as its scene asks can take a minute on a large plane: coarsened, it still
  // runs every step.
  for (auto& [name, texture] : scene.textures) {
    const auto* solid = dynamic_cast<const ProceduralSolidTextureDesc*>(texture.get());
    if (!solid || !solid->grid_bake || !(solid->grid_bake->voxel_size > 0.0f)) continue;
    auto coarse = std::make_shared<ProceduralSolidTextureDesc>(*solid);
    coarse->grid_bake->voxel_size = std::max(coarse->grid_bake->voxel_size, 0.1f);
    texture = coarse;
  }
  for (auto& [name, map] : scene.envmaps) {
    map.resolution = std::min(map.resolution, 16);
    map.samples = std::min(map.samples, 2);
  }
  for (auto& [name, object] : scene.objects) {
    LightMapDesc& map = object.lightmap;
    if (map.luxel_size > 0.0f) map.luxel_size = std::max(map.luxel_size, 0.1f);
    map.resolution = std::min(map.resolution, 64);
    map.samples = std::min(map.samples, 2);
  }
}

uint64_t peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return uint64_t(usage.ru_maxrss) / 1024;
}

enum class Outcome { kRejected, kRendered, kFinding };

// One input through the whole pipeline; `finding` receives what went wrong.
Outcome run_one(const Mutant& mutant, const std::string& seed_path, uint64_t index,
                std::string& finding) {
  try {
    SceneDesc scene = load_scene_from_string(mutant.text, seed_path);
    check_memory_budget(scene, kBudgetBytes);
    make_small(scene);
    RenderOptions options;
    options.threads = 1;
    options.max_memory_bytes = kBudgetBytes;  // its bakes and light maps too
    finding = bad_pixel(render_scene(scene, options).film);
    if (finding.empty() && index % 8 == 0) {
      // Every eighth input's reference too: its techniques swapped for exact ones.
      finding = bad_pixel(render_scene(to_reference(scene), options).film);
    }
  } catch (const SceneError&) {
    return Outcome::kRejected;
  } catch (const std::exception& e) {
    finding = std::string("uncaught ") + typeid(e).name() + ": " + e.what();
  }
  for (const std::string& warning : take_warnings()) {
    if (warning.find("came out NaN") != std::string::npos) finding = "warning: " + warning;
  }
  return finding.empty() ? Outcome::kRendered : Outcome::kFinding;
}

void save(const fs::path& path, const std::string& header, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << "# " << header << "\n" << text;
}

// Ends the process when an input runs past its time: a hang is a finding too.
class Watchdog {
 public:
  Watchdog(double timeout_s, fs::path report) : timeout_s_(timeout_s), report_(std::move(report)) {
    thread_ = std::thread([this] { watch(); });
  }
  ~Watchdog() {
    stop_ = true;
    thread_.join();
  }
  void arm(uint64_t index) {
    index_ = index;
    started_ = Clock::now().time_since_epoch().count();
  }

 private:
  void watch() {
    while (!stop_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      const auto started = Clock::time_point(Clock::duration(started_.load()));
      if (std::chrono::duration<double>(Clock::now() - started).count() < timeout_s_) continue;
      std::fprintf(stderr, "mapray_fuzz: FINDING: input %llu hangs (over %.0f s); it is %s\n",
                   static_cast<unsigned long long>(index_.load()), timeout_s_, report_.c_str());
      std::_Exit(3);
    }
  }

  double timeout_s_;
  fs::path report_;
  std::atomic<bool> stop_{false};
  std::atomic<uint64_t> index_{0};
  std::atomic<Clock::rep> started_{Clock::now().time_since_epoch().count()};
  std::thread thread_;
};

int run(const Options& o) {
  const fs::path findings(o.findings);
  fs::create_directories(findings);
  const std::vector<SeedScene> seeds = read_corpus(o.corpus);
  const std::string png = (fs::path(o.corpus) / "assets/bricks_512.png").string();
  const SceneMutator mutator(seeds, make_hostile_files((findings / "assets").string(), png));
  const AssetMutator asset_mutator(o.corpus, seeds, (findings / "asset-inputs").string());
  const std::string command_folder = (findings / "command-inputs").string();
  const CommandInputs command_inputs(o.corpus, command_folder);
  // Input i: a mutated scene, or (every fourth) a seed scene naming a mutated asset.
  const auto input = [&](uint64_t index) {
    AssetMutant mutant;
    if (index % 4 == 3) {
      if (auto asset = asset_mutator.mutate(o.seed, index)) return *asset;
    }
    mutant.scene = mutator.mutate(o.seed, index);
    return mutant;
  };
  if (o.print >= 0) {
    std::fputs(input(uint64_t(o.print)).scene.text.c_str(), stdout);
    return 0;
  }
  // The input being run is always on disk, so a crash leaves it behind.
  const fs::path current = findings / "current.toml";
  Watchdog watchdog(o.timeout_s, current);
  const auto start = Clock::now();
  uint64_t rejected = 0, rendered = 0, found = 0, asset_inputs = 0, command_inputs_run = 0;
  uint64_t index = o.start;
  for (;; ++index) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (o.count > 0 && index - o.start >= o.count) break;
    if (o.seconds > 0.0 && elapsed >= o.seconds) break;
    if (index % 8 == 1) {  // a frames file or parts for a merge, mutated
      watchdog.arm(index);
      std::string label, finding;
      const CommandOutcome outcome = command_inputs.run(o.seed, index, label, finding);
      ++command_inputs_run;
      if (outcome == CommandOutcome::kRejected) ++rejected;
      if (outcome == CommandOutcome::kAccepted) ++rendered;
      if (outcome == CommandOutcome::kFinding) {
        ++found;
        std::fprintf(stderr, "mapray_fuzz: FINDING: input %llu (%s): %s (its files: %s)\n",
                     static_cast<unsigned long long>(index), label.c_str(), finding.c_str(),
                     command_folder.c_str());
      }
      continue;
    }
    const AssetMutant asset_mutant = input(index);
    const Mutant& mutant = asset_mutant.scene;
    const std::string& seed_path = seeds[mutant.seed_index].path;
    const std::string header =
        "input " + std::to_string(index) + " of seed " + std::to_string(o.seed) + ", from " +
        seed_path + (asset_mutant.asset_path.empty() ? "" : ", " + asset_mutant.asset_label);
    save(current, header, mutant.text);
    watchdog.arm(index);
    std::string finding;
    const uint64_t rss_before = peak_rss_mb();
    Outcome outcome = run_one(mutant, seed_path, index, finding);
    if (peak_rss_mb() > o.max_rss_mb && rss_before <= o.max_rss_mb) {
      finding = "peak memory " + std::to_string(peak_rss_mb()) + " MiB";
      outcome = Outcome::kFinding;
    }
    // A finding keeps its asset beside it; the others' are removed.
    if (!asset_mutant.asset_path.empty() && outcome != Outcome::kFinding)
      fs::remove(asset_mutant.asset_path);
    if (!asset_mutant.asset_path.empty()) ++asset_inputs;
    switch (outcome) {
      case Outcome::kRejected:
        ++rejected;
        break;
      case Outcome::kRendered:
        ++rendered;
        break;
      case Outcome::kFinding: {
        ++found;
        const fs::path file = findings / ("finding-" + std::to_string(index) + ".toml");
        save(file, header + ": " + finding, mutant.text);
        std::fprintf(stderr, "mapray_fuzz: FINDING: input %llu: %s (%s)\n",
                     static_cast<unsigned long long>(index), finding.c_str(), file.c_str());
        break;
      }
    }
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf(
      "mapray_fuzz: seed %llu, inputs %llu..%llu: %llu executions in %.1f s (%llu with a mutated "
      "asset of %zu, %llu frames files or merges), %llu rejected with a scene or usage error, "
      "%llu rendered or read, %llu findings, peak memory %llu MiB\n",
      static_cast<unsigned long long>(o.seed), static_cast<unsigned long long>(o.start),
      static_cast<unsigned long long>(index), static_cast<unsigned long long>(index - o.start),
      elapsed, static_cast<unsigned long long>(asset_inputs), asset_mutator.asset_count(),
      static_cast<unsigned long long>(command_inputs_run),
      static_cast<unsigned long long>(rejected), static_cast<unsigned long long>(rendered),
      static_cast<unsigned long long>(found), static_cast<unsigned long long>(peak_rss_mb()));
  fs::remove(current);
  return found == 0 ? 0 : 1;
}

}  // namespace
}  // namespace mapray::fuzz

int main(int argc, char** argv) {
  return mapray::fuzz::run(mapray::fuzz::parse_options(argc, argv));
}
