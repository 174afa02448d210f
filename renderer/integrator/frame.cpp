#include "renderer/integrator/frame.h"

#include <algorithm>
#include <chrono>
#include <mutex>
#include <thread>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "renderer/core/errors.h"
#include "renderer/core/progress.h"
#include "renderer/core/warnings.h"
#include "renderer/integrator/pixel_sums.h"
#include "renderer/integrator/render_unit.h"

namespace mapray {

int resolve_threads(int requested) {
  // TBB runs at most this many threads (one per core unless the process says otherwise) and
  // warns on stderr when an arena asks for more: a larger request is capped here instead.
  const auto allowed = static_cast<int>(
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
  if (requested > 0) return std::min(requested, std::max(allowed, 1));
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

FrameOutput render_frame(const BuiltScene& scene, const RenderOptions& options, RayLog* log) {
  // An arena, not a global limit: a reference and an approximation may render side by side.
  tbb::task_arena arena(resolve_threads(options.threads));
  Integrator integrator(scene, options.time_stages, options.colour_only);
  const int width = scene.render.width, height = scene.render.height;
  const RenderUnit& unit = options.unit;
  check_render_unit(unit, height, scene.render.spp);
  if (options.colour_only && !unit.whole())
    throw RuntimeFailure("a part of the frame holds every channel, not colour alone");
  FrameOutput output;
  output.rows = band_rows(unit.tile, unit.tiles, height);
  const int y0 = output.rows.y0;
  output.film = Image(width, output.rows.y1 - y0, integrator.channel_names());
  if (unit.samples) {
    output.sum_nodes = sample_range_nodes(*unit.samples, scene.render.spp);
    output.sum_words.resize(size_t(width) * output.film.height() * output.sum_nodes.size() *
                            pixel_sums_words(output.film.channels()));
  }
  // The band's tiles, in the frame's tile order.
  const int tiles_x = (width + kRenderTileSize - 1) / kRenderTileSize;
  const int first_tile = y0 / kRenderTileSize * tiles_x;
  const int tiles = tile_count(width, output.film.height());
  std::vector<RayLog> tile_logs(log ? tiles : 0);
  std::mutex counts_mutex;
  const auto render_tile = [&](const PixelRect& t, RayCounts& counts, RayLog* tile_log) {
    if (!unit.samples) {
      integrator.render_rect(
          t, [&](int x, int y) { return output.film.pixel(x, y - y0); }, counts, tile_log);
      return;
    }
    const size_t words = pixel_sums_words(output.film.channels());
    const size_t pixel_words = output.sum_nodes.size() * words;
    integrator.render_rect_sums(
        t, *unit.samples,
        [&](int x, int y, const std::vector<PixelSums>& sums) {
          uint32_t* out = output.sum_words.data() + (size_t(y - y0) * width + x) * pixel_words;
          for (size_t n = 0; n < sums.size(); ++n) encode_pixel_sums(sums[n], out + n * words);
        },
        counts);
  };

  auto start = std::chrono::steady_clock::now();
  {
    ProgressBar progress(options.progress_label, static_cast<uint64_t>(tiles), options.progress);
    arena.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<int>(0, tiles, 1),
          [&](const tbb::blocked_range<int>& range) {
            for (int tile = range.begin(); tile != range.end(); ++tile) {
              const PixelRect t = frame_tile(first_tile + tile, width, height);
              RayCounts counts;
              const uint64_t tile_start = options.time_stages ? read_cycle_counter() : 0;
              render_tile(t, counts, log ? &tile_logs[tile] : nullptr);
              if (options.time_stages) counts.stages.total = read_cycle_counter() - tile_start;
              std::lock_guard<std::mutex> lock(counts_mutex);
              output.counts.add(counts);
              progress.advance(1);
            }
          },
          tbb::simple_partitioner());
    });
  }
  output.render_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (output.counts.nan_samples > 0) {
    report_warning(std::to_string(output.counts.nan_samples) +
                   " samples came out NaN and count as black in their pixels (a defect of "
                   "mapray: please report the scene)");
  }
  if (log) {
    size_t total = 0;
    for (const RayLog& t : tile_logs) total += t.rays.size();
    log->rays.reserve(log->rays.size() + total);
    for (const RayLog& t : tile_logs) log->append(t);
  }
  return output;
}

}  // namespace mapray
