#include "renderer/bench.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <nlohmann/json.hpp>

#include "renderer/core/errors.h"
#include "renderer/core/text.h"
#include "renderer/frame.h"
#include "renderer/light_queries.h"
#include "renderer/memory_budget.h"
#include "renderer/scene/approximation.h"
#include "renderer/scene/build.h"

namespace mapray {

namespace {

// Traces the recorded rays through Embree with no shading: the limit the renderer can reach.
double replay_seconds(const EmbreeScene& scene, const std::vector<RecordedRay>& rays, int threads) {
  tbb::task_arena arena(threads);
  std::atomic<uint64_t> hits{0};
  auto start = std::chrono::steady_clock::now();
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), 4096),
                      [&](const tbb::blocked_range<size_t>& range) {
                        uint64_t local = 0;
                        HitRecord hit;
                        for (size_t i = range.begin(); i != range.end(); ++i) {
                          const RecordedRay& r = rays[i];
                          local +=
                              r.occlusion ? scene.occluded(r.ray) : scene.intersect(r.ray, hit);
                        }
                        hits += local;  // keeps the queries observable
                      });
  });
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (hits.load() > rays.size()) throw RuntimeFailure("bench: impossible hit count");
  return seconds;
}

}  // namespace

std::string run_bench(const std::string& scene_path, const std::vector<Override>& overrides,
                      const BenchOptions& options) {
  SceneDesc desc = load_scene(scene_path, overrides);
  check_memory_budget(desc, options.render.max_memory_bytes);
  // The folder first: a bench that cannot write its result should fail before it runs.
  create_output_folder(options.out_dir);
  const int threads = resolve_threads(options.render.threads);
  std::unique_ptr<BuiltScene> scene = build_scene(desc, threads);
  RenderOptions render_options = options.render;
  render_options.threads = threads;
  const int repeats = std::max(1, options.repeats);

  // The renderer, best of N.
  double render_s = 1e300;
  RayCounts counts;
  for (int i = 0; i < repeats; ++i) {
    render_options.progress_label = "bench render " + std::to_string(i + 1);
    FrameOutput frame = render_frame(*scene, render_options);
    render_s = std::min(render_s, frame.render_s);
    counts = frame.counts;
  }
  // The same rays (the render is deterministic), replayed through Embree alone, best of N.
  std::vector<RecordedRay> rays;
  render_options.progress = false;
  render_frame(*scene, render_options, &rays);
  double embree_s = 1e300;
  for (int i = 0; i < repeats; ++i)
    embree_s = std::min(embree_s, replay_seconds(*scene->scene, rays, threads));

  const double ray_count = static_cast<double>(rays.size());
  nlohmann::json json;
  json["scene"] = scene_path;
  json["threads"] = threads;
  json["repeats"] = repeats;
  json["resolution"] = {desc.render.width, desc.render.height};
  json["spp"] = desc.render.spp;
  json["rays"] = {{"camera", counts.camera},
                  {"shadow", counts.shadow},
                  {"reflection", counts.reflection},
                  {"total", rays.size()}};
  json["time_s"] = {{"render", render_s}, {"embree", embree_s}, {"build", scene->build_s}};
  json["render_rays_per_s"] = ray_count / render_s;
  json["embree_rays_per_s"] = ray_count / embree_s;
  json["render_to_embree_ratio"] = embree_s / render_s;
  for (const auto& [name, stats] : scene->structures)
    json["structures"][name] = {{"memory_bytes", stats.memory_bytes}, {"build_s", stats.build_s}};

  // Per approximation, its figures (figures.h); a shadow technique's lookups are its visibility
  // queries alone against exact shadow rays over the same shading points, best of the repeats.
  std::map<std::string, Figures> figures = scene->figures;
  for (const LightQueryStats& q : light_query_stats(*scene, threads, repeats))
    figures[light_shadow_name(q.light)].lookups = q;
  json["approximations"] = nlohmann::json::object();
  for (const auto& [name, f] : figures) json["approximations"][name] = figures_json(f);

  if (options.thread_scaling) {
    for (int t = 1; t <= threads; ++t) {
      RenderOptions scaled = render_options;
      scaled.threads = t;
      double best = 1e300;
      for (int i = 0; i < repeats; ++i)
        best = std::min(best, render_frame(*scene, scaled).render_s);
      json["thread_scaling"].push_back(
          {{"threads", t}, {"render_s", best}, {"render_rays_per_s", ray_count / best}});
    }
  }

  write_text_file_atomic((std::filesystem::path(options.out_dir) / "bench.json").string(),
                         json.dump(2) + "\n");

  char summary[256];
  std::snprintf(summary, sizeof(summary),
                "bench: %.0f rays, render %.2f Mrays/s, embree %.2f Mrays/s, ratio %.3f, "
                "%d threads -> %s/bench.json",
                ray_count, ray_count / render_s * 1e-6, ray_count / embree_s * 1e-6,
                embree_s / render_s, threads, options.out_dir.c_str());
  return summary;
}

}  // namespace mapray
