#include "renderer/commands/bench.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include <embree3/rtcore.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <nlohmann/json.hpp>

#include "renderer/analysis/equal_error_rays.h"
#include "renderer/core/errors.h"
#include "renderer/core/text.h"
#include "renderer/integrator/frame.h"
#include "renderer/integrator/light_queries.h"
#include "renderer/integrator/stage_cycles.h"
#include "renderer/pipeline/build.h"
#include "renderer/pipeline/memory_budget.h"
#include "renderer/scene/approximation.h"

namespace mapray {

namespace {

// The median of timings (these machines are noisy; the median is robust to one slow run).
double median(std::vector<double> seconds) {
  std::sort(seconds.begin(), seconds.end());
  const size_t n = seconds.size();
  return n % 2 ? seconds[n / 2] : 0.5 * (seconds[n / 2 - 1] + seconds[n / 2]);
}

// Which of the recorded batches a replay traces.
enum class Batches { kAll, kClosestHit, kOcclusion };

// Traces the recorded rays through Embree with no shading: the limits the renderer can reach.
// `packets`: each batch as the render traced it (coherent 16-wide packets); otherwise every
// ray alone (rtcIntersect1 / rtcOccluded1).
double replay_seconds(const EmbreeScene& scene, const RayLog& log, bool packets, int threads,
                      Batches which = Batches::kAll) {
  tbb::task_arena arena(threads);
  std::atomic<uint64_t> hits{0};
  auto start = std::chrono::steady_clock::now();
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<size_t>(0, log.batches.size(), 64),
        [&](const tbb::blocked_range<size_t>& range) {
          uint64_t local = 0;
          HitRecord hit;
          std::vector<HitRecord> batch_hits;
          std::vector<uint8_t> occluded;
          for (size_t b = range.begin(); b != range.end(); ++b) {
            const RayLog::Batch& batch = log.batches[b];
            if (which != Batches::kAll && batch.occlusion != (which == Batches::kOcclusion))
              continue;
            const std::span<const Ray> rays = log.batch_rays(batch);
            if (!packets) {
              for (const Ray& ray : rays)
                local += batch.occlusion ? scene.occluded(ray) : scene.intersect(ray, hit);
            } else if (batch.occlusion) {
              occluded.resize(rays.size());
              scene.occluded_batch(rays, occluded);
              for (uint8_t o : occluded) local += o;
            } else {
              batch_hits.resize(rays.size());
              scene.intersect_batch(rays, batch_hits);
              for (const HitRecord& h : batch_hits) local += h.geom_id != RTC_INVALID_GEOMETRY_ID;
            }
          }
          hits += local;  // keeps the queries observable
        });
  });
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (hits.load() > log.rays.size()) throw RuntimeFailure("bench: impossible hit count");
  return seconds;
}

// A bare rtcCommitScene on the scene's own triangles (every mesh shape's arrays, shared as
// mapray shares them, Embree's default flags and quality): what the BVH build is measured
// against. Analytic shapes are left out.
double bare_commit_seconds(const BuiltScene& built) {
  RTCScene scene = rtcNewScene(built.device->handle());
  for (const auto& shape : built.shapes) {
    if (shape->tessellated()) continue;
    const std::shared_ptr<const TriangleMesh> mesh = shape->triangles();
    if (mesh->positions.empty() || mesh->triangles.empty()) continue;
    RTCGeometry geometry = shared_triangle_geometry(built.device->handle(), *mesh);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene, geometry);
    rtcReleaseGeometry(geometry);
  }
  auto start = std::chrono::steady_clock::now();
  rtcCommitScene(scene);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  rtcReleaseScene(scene);
  built.device->check("the bare BVH build");
  return seconds;
}

// mapray's own BVH build again (its flags, its shapes), once the process is warm.
double rebuild_bvh_seconds(const BuiltScene& built) {
  EmbreeScene scene(*built.device);
  for (const auto& shape : built.shapes) shape->add_to(scene);
  scene.commit();
  return scene.build_s();
}

// Where the render's cycles go: `repeats` renders with their stages timed (apart from the
// timed renders, whose ratio stays clean), medians per stage, per pixel of the frame; the
// replays of the same rays in the same unit beside them, for the budget they leave.
nlohmann::json stage_json(const BuiltScene& scene, RenderOptions options, const RayLog& log,
                          int repeats, double packet_s, double single_s) {
  options.time_stages = true;
  std::vector<std::vector<double>> stages(kStageCount);
  std::vector<double> totals, hz, closest_s, occlusion_s;
  for (int i = 0; i < repeats; ++i) {
    closest_s.push_back(replay_seconds(*scene.scene, log, true, options.threads,
                                       Batches::kClosestHit));
    occlusion_s.push_back(replay_seconds(*scene.scene, log, true, options.threads,
                                         Batches::kOcclusion));
    const uint64_t start = read_cycle_counter();
    const FrameOutput frame = render_frame(scene, options);
    hz.push_back(static_cast<double>(read_cycle_counter() - start) / frame.render_s);
    for (int s = 0; s < kStageCount; ++s)
      stages[s].push_back(static_cast<double>(frame.counts.stages.stage[s]));
    totals.push_back(static_cast<double>(frame.counts.stages.total));
  }
  const double pixels = double(scene.render.width) * scene.render.height;
  const double counter_hz = median(hz);
  nlohmann::json cycles = nlohmann::json::object();
  double staged = 0.0;
  for (int s = 0; s < kStageCount; ++s) {
    const double per_pixel = median(stages[s]) / pixels;
    cycles[kStageNames[s]] = per_pixel;
    staged += per_pixel;
  }
  const double total = median(totals) / pixels;
  cycles["other"] = total - staged;
  cycles["total"] = total;
  // A replay's wall time on `threads` threads, in thread cycles per pixel.
  const auto per_pixel = [&](double seconds) {
    return seconds * options.threads * counter_hz / pixels;
  };
#if defined(__x86_64__) || defined(__i386__)
  const char* counter = "tsc";
#else
  const char* counter = "ns";
#endif
  return {{"counter", counter},
          {"counter_hz", counter_hz},
          {"cycles_per_pixel", cycles},
          {"embree_packet_cycles_per_pixel", per_pixel(packet_s)},
          {"embree_packet_closest_hit_cycles_per_pixel", per_pixel(median(closest_s))},
          {"embree_packet_occlusion_cycles_per_pixel", per_pixel(median(occlusion_s))},
          {"embree_single_cycles_per_pixel", per_pixel(single_s)}};
}

}  // namespace

std::string run_bench(const std::string& scene_path, const std::vector<Override>& overrides,
                      const BenchOptions& options) {
  auto parse_start = std::chrono::steady_clock::now();
  SceneDesc desc = load_scene(scene_path, overrides);
  const double parse_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - parse_start).count();
  MemoryLedger ledger = budget_ledger(desc, options.render.max_memory_bytes);
  // The folder first: a bench that cannot write its result should fail before it runs.
  create_output_folder(options.out_dir);
  const int threads = resolve_threads(options.render.threads);
  std::unique_ptr<BuiltScene> scene = build_scene(desc, threads, nullptr, &ledger);
  RenderOptions render_options = options.render;
  render_options.threads = threads;
  const int repeats = std::max(1, options.repeats);

  // The same rays (the render is deterministic), replayed through Embree alone one by one and
  // in the render's packets; the repeats alternate the four (the render, the colour-only
  // render a PNG asks for, the two replays) so that a slow spell of the machine touches them
  // alike. Medians of N.
  RayLog log;
  render_options.progress = false;
  render_frame(*scene, render_options, &log);
  RenderOptions colour_options = render_options;
  colour_options.colour_only = true;
  std::vector<double> render_times, colour_times, single_times, packet_times;
  RayCounts counts;
  for (int i = 0; i < repeats; ++i) {
    FrameOutput frame = render_frame(*scene, render_options);
    render_times.push_back(frame.render_s);
    counts = frame.counts;
    colour_times.push_back(render_frame(*scene, colour_options).render_s);
    single_times.push_back(replay_seconds(*scene->scene, log, false, threads));
    packet_times.push_back(replay_seconds(*scene->scene, log, true, threads));
  }
  const double render_s = median(render_times), colour_s = median(colour_times);
  const double single_s = median(single_times), packet_s = median(packet_times);
  const double embree_s = std::min(single_s, packet_s);

  const double ray_count = static_cast<double>(log.rays.size());
  nlohmann::json json;
  json["scene"] = scene_path;
  json["threads"] = threads;
  json["repeats"] = repeats;
  json["resolution"] = {desc.render.width, desc.render.height};
  json["spp"] = desc.render.spp;
  json["rays"] = {{"camera", counts.camera},
                  {"shadow", counts.shadow},
                  {"reflection", counts.reflection},
                  {"total", log.rays.size()},
                  {"batches", log.batches.size()}};
  json["time_s"] = {{"render", render_s},
                    {"render_colour", colour_s},
                    {"embree_single", single_s},
                    {"embree_packet", packet_s},
                    {"build", scene->build_s}};
  json["render_rays_per_s"] = ray_count / render_s;
  json["embree_rays_per_s"] = ray_count / single_s;
  json["embree_packet_rays_per_s"] = ray_count / packet_s;
  // Against the faster of the two limits.
  json["render_to_embree_ratio"] = embree_s / render_s;
  json["render_to_single_ray_ratio"] = single_s / render_s;
  json["render_to_packet_ratio"] = packet_s / render_s;
  json["render_colour_to_packet_ratio"] = packet_s / colour_s;
  // The build's parts, and Embree's share against a bare build of the same triangles.
  const BuiltScene::Times& times = scene->build_times;
  // The first build of a process also starts Embree's threads and faults in fresh memory, so
  // both are compared warm: mapray's own BVH built again from its shapes, and the bare build,
  // alternating, medians of the repeats.
  std::vector<double> rebuild_times, bare_times;
  for (int i = 0; i < repeats; ++i) {
    rebuild_times.push_back(rebuild_bvh_seconds(*scene));
    bare_times.push_back(bare_commit_seconds(*scene));
  }
  const double rebuild_s = median(rebuild_times), bare_s = median(bare_times);
  json["build_s"] = {{"parse", parse_s},
                     {"device", times.device_s},
                     {"shapes", times.shapes_s},
                     {"embree_bvh", times.bvh_s},
                     {"shadows", times.shadows_s},
                     {"embree_bvh_warm", rebuild_s},
                     {"bare_rtc_commit_warm", bare_s},
                     {"embree_to_bare_ratio", bare_s > 0.0 ? rebuild_s / bare_s : 0.0}};
  for (const auto& [name, stats] : scene->structures)
    json["structures"][name] = {{"memory_bytes", stats.memory_bytes}, {"build_s", stats.build_s}};

  // Per approximation, its figures (figures.h); a shadow technique's lookups are its visibility
  // queries alone against exact shadow rays over the same shading points, best of the repeats.
  std::map<std::string, Figures> figures = scene->figures;
  for (const LightQueryStats& q : light_query_stats(*scene, threads, repeats))
    figures[light_shadow_name(q.light)].lookups = q;
  json["approximations"] = nlohmann::json::object();
  for (const auto& [name, f] : figures) json["approximations"][name] = figures_json(f);
  // Area lights: the technique against stratified rays at equal visibility error.
  for (const EqualErrorRays& e : equal_error_rays(desc, *scene, threads, repeats)) {
    nlohmann::json rays = nlohmann::json::array();
    for (const RayBudgetPoint& p : e.rays)
      rays.push_back({{"samples", p.samples}, {"visibility_rmse", p.rmse}, {"seconds", p.seconds}});
    json["equal_error"][e.light] = {{"truth_samples", e.truth_samples},
                                    {"technique_visibility_rmse", e.technique_rmse},
                                    {"technique_seconds", e.technique_s},
                                    {"rays", rays},
                                    {"rays_needed", e.rays_needed},
                                    {"speedup_at_equal_rmse", e.speedup}};
  }

  if (options.stages)
    json["stages"] = stage_json(*scene, render_options, log, repeats, packet_s, single_s);

  if (options.thread_scaling) {
    for (int t = 1; t <= threads; ++t) {
      RenderOptions scaled = render_options;
      scaled.threads = t;
      std::vector<double> times;
      for (int i = 0; i < repeats; ++i) times.push_back(render_frame(*scene, scaled).render_s);
      const double seconds = median(times);
      json["thread_scaling"].push_back(
          {{"threads", t}, {"render_s", seconds}, {"render_rays_per_s", ray_count / seconds}});
    }
  }

  write_text_file_atomic((std::filesystem::path(options.out_dir) / "bench.json").string(),
                         json.dump(2) + "\n");

  char summary[256];
  std::snprintf(summary, sizeof(summary),
                "bench: %.0f rays, render %.2f Mrays/s, embree %.2f Mrays/s single, %.2f "
                "Mrays/s packets, ratio %.3f (colour only %.3f), %d threads -> %s/bench.json",
                ray_count, ray_count / render_s * 1e-6, ray_count / single_s * 1e-6,
                ray_count / packet_s * 1e-6, embree_s / render_s, embree_s / colour_s, threads,
                options.out_dir.c_str());
  return summary;
}

}  // namespace mapray
