// Image texture lookups per second for each filter on a 1024x1024 texture: random uvs (so most
// lookups miss the caches, a worst case) and random footprints whose minor radius is 1 to 16
// texels (log-uniform) at a fixed anisotropy, in random orientations. The `coherent` variants
// take the same queries sorted into 64 bands of v and by u within a band (neighbouring lookups
// about a texel apart, closer to a render's access pattern), which separates the filters' own
// cost from memory latency. Run by hand: build/mapray_microbench --benchmark_filter=Texture
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "renderer/core/image.h"
#include "textures/image_texture.h"

namespace mapray {
namespace {

constexpr int kSize = 1024;
constexpr int kQueries = 1 << 16;

const Image& bench_image() {
  static const Image image = [] {
    Image result(kSize, kSize, {"R", "G", "B"});
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (float& v : result.data()) v = unit(rng);
    return result;
  }();
  return image;
}

std::vector<TextureQuery> bench_queries(float anisotropy, bool coherent) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<TextureQuery> queries(kQueries);
  for (TextureQuery& q : queries) {
    q.uv = {unit(rng), unit(rng)};
    const float minor = std::exp2(4.0f * unit(rng)) / float(kSize);  // 1..16 texels in uv
    const float angle = 2.0f * std::numbers::pi_v<float> * unit(rng);
    const glm::vec2 along(std::cos(angle), std::sin(angle));
    q.duv_dx = anisotropy * minor * along;
    q.duv_dy = minor * glm::vec2(-along.y, along.x);
  }
  if (coherent) {
    std::sort(queries.begin(), queries.end(), [](const TextureQuery& a, const TextureQuery& b) {
      const int band_a = int(a.uv.y * 64.0f);
      const int band_b = int(b.uv.y * 64.0f);
      return band_a != band_b ? band_a < band_b : a.uv.x < b.uv.x;
    });
  }
  return queries;
}

void BM_TextureLookup(benchmark::State& state, TextureFilter filter, float anisotropy,
                      bool coherent) {
  ImageSampling sampling;
  sampling.filter = filter;
  const ImageTexture texture(bench_image(), sampling);
  const std::vector<TextureQuery> queries = bench_queries(anisotropy, coherent);
  size_t i = 0;
  glm::vec3 sum(0.0f);
  for (auto _ : state) {
    sum += texture.eval(queries[i]);
    i = (i + 1) & (kQueries - 1);
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
  state.counters["texture_MB"] = double(texture.memory_bytes()) / 1e6;
}

BENCHMARK_CAPTURE(BM_TextureLookup, nearest, TextureFilter::kNearest, 1.0f, false);
BENCHMARK_CAPTURE(BM_TextureLookup, bilinear, TextureFilter::kBilinear, 1.0f, false);
BENCHMARK_CAPTURE(BM_TextureLookup, trilinear, TextureFilter::kTrilinear, 1.0f, false);
BENCHMARK_CAPTURE(BM_TextureLookup, trilinear_aniso8, TextureFilter::kTrilinear, 8.0f, false);
BENCHMARK_CAPTURE(BM_TextureLookup, ewa_aniso1, TextureFilter::kEwa, 1.0f, false);
BENCHMARK_CAPTURE(BM_TextureLookup, ewa_aniso4, TextureFilter::kEwa, 4.0f, false);
BENCHMARK_CAPTURE(BM_TextureLookup, ewa_aniso8, TextureFilter::kEwa, 8.0f, false);
BENCHMARK_CAPTURE(BM_TextureLookup, nearest_coherent, TextureFilter::kNearest, 1.0f, true);
BENCHMARK_CAPTURE(BM_TextureLookup, bilinear_coherent, TextureFilter::kBilinear, 1.0f, true);
BENCHMARK_CAPTURE(BM_TextureLookup, trilinear_coherent, TextureFilter::kTrilinear, 1.0f, true);
BENCHMARK_CAPTURE(BM_TextureLookup, ewa_aniso1_coherent, TextureFilter::kEwa, 1.0f, true);
BENCHMARK_CAPTURE(BM_TextureLookup, ewa_aniso4_coherent, TextureFilter::kEwa, 4.0f, true);
BENCHMARK_CAPTURE(BM_TextureLookup, ewa_aniso8_coherent, TextureFilter::kEwa, 8.0f, true);

}  // namespace
}  // namespace mapray

BENCHMARK_MAIN();
