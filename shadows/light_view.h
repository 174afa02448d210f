// A view rendered from a light: one Embree ray per texel of an n x n image, rows in parallel,
// each texel's value a pure function of its own ray (deterministic whatever the threads).
// Shadow maps store depths through it, projective shadows coverage; environment-map capture
// and light-map baking are meant to use it too.
//
// Texel (i, j) is centred at ndc ((2i + 1) / n - 1, (2j + 1) / n - 1): row 0 at ndc y = -1.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <glm/glm.hpp>

namespace mapray {

// Calls texel(i, j, ndc) once for every texel; the calls run in parallel.
template <typename Texel>
void render_light_view(int n, Texel&& texel) {
  tbb::parallel_for(tbb::blocked_range<int>(0, n), [&](const tbb::blocked_range<int>& rows) {
    for (int j = rows.begin(); j < rows.end(); ++j) {
      const float ndc_y = 2.0f * (j + 0.5f) / n - 1.0f;
      for (int i = 0; i < n; ++i) texel(i, j, glm::vec2(2.0f * (i + 0.5f) / n - 1.0f, ndc_y));
    }
  });
}

}  // namespace mapray
