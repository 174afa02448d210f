// The distance texture: its lines are `interval` apart and `line_width` wide; the box filter's
// closed form is the band's mean over the footprint (against a brute-force average); far away
// the lines fade to their mean tint instead of aliasing.
#include <gtest/gtest.h>

#include <cmath>

#include "textures/linear/distance_texture.h"

namespace mapray {
namespace {

DistanceTexture::Params from_origin(float interval, float width) {
  DistanceTexture::Params p;
  p.point = glm::vec3(0.0f);
  p.range = glm::vec2(0.0f, 10.0f);
  p.ramp = {glm::vec3(1.0f), glm::vec3(1.0f)};  // white: the lines are what is dark
  p.interval = interval;
  p.line_width = width;
  return p;
}

// The lines' centres along a ray from the reference point, read at point samples.
TEST(DistanceTexture, LinesAreIntervalApartAndLineWidthWide) {
  const DistanceTexture texture(from_origin(0.7f, 0.07f), DistanceTexture::Filter::kPoint);
  const float step = 1e-4f;
  float start = -1.0f, previous_centre = -1.0f;
  int lines = 0;
  bool on = true;  // d = 0 lies on a line
  for (float x = 0.0f; x < 5.0f; x += step) {
    TextureQuery q;
    q.p = glm::vec3(x, 0.0f, 0.0f);
    const bool line = texture.eval(q).x < 0.5f;
    if (line && !on) start = x;
    if (!line && on && start >= 0.0f) {
      const float centre = 0.5f * (start + x);
      EXPECT_NEAR(x - start, 0.07f, 2.0f * step);
      if (previous_centre >= 0.0f) {
        EXPECT_NEAR(centre - previous_centre, 0.7f, 2.0f * step);
      }
      EXPECT_NEAR(std::remainder(centre, 0.7f), 0.0f, 2.0f * step);
      previous_centre = centre;
      ++lines;
    }
    on = line;
  }
  EXPECT_EQ(lines, 7);  // 0.7 .. 4.9
}

// The mean of the band over a footprint of widths wx, wy (the trapezoid they spread d over)
// by brute force: a fine grid of points of the parallelogram.
double brute_force(const DistanceTexture& t, double d, double wx, double wy) {
  const int n = 1200;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = d + wx * ((i + 0.5) / n - 0.5) + wy * ((j + 0.5) / n - 0.5);
      sum += t.line_coverage(x, 0.0, 0.0);
    }
  }
  return sum / (double(n) * n);
}

TEST(DistanceTexture, BoxFilterIsTheBandsMeanOverTheFootprint) {
  const DistanceTexture t(from_origin(1.0f, 0.1f), DistanceTexture::Filter::kBox);
  const double cases[][3] = {{0.02, 0.05, 0.0}, {0.03, 0.2, 0.07},  {5.47, 0.3, 0.3},
                             {-2.9, 1.7, 0.4},  {12.0, 0.08, 0.01}, {0.5, 0.25, 0.0}};
  for (const auto& c : cases) {
    EXPECT_NEAR(t.line_coverage(c[0], c[1], c[2]), brute_force(t, c[0], c[1], c[2]), 2e-3)
        << c[0] << " " << c[1] << " " << c[2];
  }
}

// A footprint many intervals wide reads the lines' mean tint, line_width / interval, at any d.
TEST(DistanceTexture, FarLinesFadeToTheirMeanTint) {
  const DistanceTexture t(from_origin(1.0f, 0.1f), DistanceTexture::Filter::kBox);
  for (double d : {0.0, 0.37, 3.5, 100.05})
    EXPECT_NEAR(t.line_coverage(d, 40.0, 25.0), 0.1, 1e-3) << d;
  // No footprint: exactly on a line or not.
  EXPECT_EQ(t.line_coverage(2.02, 0.0, 0.0), 1.0);
  EXPECT_EQ(t.line_coverage(2.2, 0.0, 0.0), 0.0);
  // A NaN footprint counts as none rather than NaN; an unbounded one reads the mean tint.
  EXPECT_EQ(t.line_coverage(2.02, std::nan(""), 0.0), 1.0);
  EXPECT_EQ(t.line_coverage(2.02, 0.0, std::nan("")), 1.0);
  EXPECT_NEAR(t.line_coverage(2.2, INFINITY, 0.0), 0.1, 1e-7);
  // Through eval: a broken footprint gives a finite colour, the mean tint over the ramp.
  TextureQuery q;
  q.p = glm::vec3(2.2f, 0.0f, 0.0f);
  q.dp_dx = glm::vec3(INFINITY, 0.0f, 0.0f);
  q.to_footprint_centre = glm::vec2(0.1f, 0.0f);
  const glm::vec3 c = t.eval(q);
  EXPECT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z));
  EXPECT_NEAR(c.x, 0.9f, 1e-5f);  // white ramp, 10% black lines
}

TEST(DistanceTexture, RampSpreadsItsColoursOverTheRange) {
  DistanceTexture::Params p = from_origin(0.0f, 0.0f);
  p.ramp = {glm::vec3(0.0f), glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(1.0f)};
  p.range = glm::vec2(2.0f, 6.0f);
  const DistanceTexture t(p, DistanceTexture::Filter::kPoint);
  EXPECT_EQ(t.ramp(0.0f), glm::vec3(0.0f));  // clamped below
  EXPECT_EQ(t.ramp(4.0f), glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_NEAR(t.ramp(5.0f).g, 0.5f, 1e-6f);
  EXPECT_EQ(t.ramp(60.0f), glm::vec3(1.0f));  // clamped above
  // A plane's signed distance.
  p.from = DistanceTexture::From::kPlane;
  p.plane = glm::vec4(0.0f, 1.0f, 0.0f, -1.0f);
  EXPECT_FLOAT_EQ(DistanceTexture(p, DistanceTexture::Filter::kPoint).distance({3, 0.25f, 8}),
                  -0.75f);
}

}  // namespace
}  // namespace mapray
