// Closed-form checks of every light type, and of the shadow-ray offset at its limits.
//
// Radiometry is pbrt-v4's: a Lambertian surface of albedo rho returns rho/pi * E, where the
// irradiance E is I cos(theta) / r^2 under a point light (I in W/sr), the same times
// smoothstep(cos outer, cos inner, cos angle) under a spot light, E_perp cos(theta) under a
// directional light, and the integral of L cos(theta) cos(theta_light) / r^2 over a rect light.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>

#include "renderer/integrator/integrator.h"
#include "renderer/pipeline/render.h"
#include "renderer/pipeline/scene_loader.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

constexpr double kPi = std::numbers::pi;

RenderResult render_text(const std::string& toml, const std::string& name,
                         const std::vector<Override>& overrides = {}) {
  return render_scene(load_scene_from_string(toml, name, overrides), test::quiet());
}

// An orthographic camera looking straight down -y with up = -z maps image x to world +x and
// image y to world +z; pixel (x, y) covers [x0 + x p, x0 + (x + 1) p] in x (same in z), with
// x0 = -width p / 2.
struct DownGrid {
  int resolution;
  double extent;  // the camera's `height` (and width: the image is square)
  double pixel() const { return extent / resolution; }
  double lower(int i) const { return -0.5 * extent + i * pixel(); }
};

// pbrt-v4's SmoothStep(x, a, b).
double smoothstep(double a, double b, double x) {
  double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// ---------------------------------------------------------------------------------------
// Spot light

// A spot light at height h above the plane y = 0, pointing straight down. A floor point at
// distance rho from the axis sees it at angle atan(rho / h); the inner cone (20 deg) reaches
// rho = 0.73, the outer one (30 deg) rho = 1.15, and the view covers rho up to 2.8.
constexpr double kSpotHeight = 2.0, kSpotIntensity = 10.0, kSpotAlbedo = 0.5;
constexpr double kInnerDeg = 20.0, kOuterDeg = 30.0;
constexpr char kSpotScene[] = R"(
format = 1
[render]
resolution = [128, 128]
spp = 64
[camera]
type = "orthographic"
position = [0, 5, 0]
look_at = [0, 0, 0]
up = [0, 0, -1]
height = 4
[materials.grey]
type = "diffuse"
albedo = [0.5, 0.5, 0.5]
[lights.cone]
type = "spot"
position = [0, 2, 0]
look_at = [0, 0, 0]
intensity = 10
inner_angle = 20
outer_angle = 30
[objects.floor]
type = "plane"
material = "grey"
size = [4, 4]
)";

// Floor radiance at (x, z): rho/pi * I * falloff * cos(theta) / r^2 with cos(theta) = h / r.
double spot_radiance(double x, double z, bool with_falloff) {
  double r2 = x * x + z * z + kSpotHeight * kSpotHeight;
  double r = std::sqrt(r2);
  double cos_angle = kSpotHeight / r;  // angle to the spot's axis, and to the floor normal
  double falloff = with_falloff ? smoothstep(std::cos(kOuterDeg * kPi / 180.0),
                                             std::cos(kInnerDeg * kPi / 180.0), cos_angle)
                                : 1.0;
  return kSpotAlbedo / kPi * kSpotIntensity * falloff * cos_angle / r2;
}

// The mean of f over pixel (px, py) by the midpoint rule on a 16x16 grid. The pixel's 64
// stratified samples estimate exactly this mean; the quadrature's own error (~p^2/24/256 of
// the second derivative) is far below the tolerances used.
template <class F>
double pixel_mean(const DownGrid& grid, int px, int py, F f) {
  constexpr int kSub = 16;
  double sum = 0.0;
  for (int j = 0; j < kSub; ++j)
    for (int i = 0; i < kSub; ++i)
      sum += f(grid.lower(px) + (i + 0.5) / kSub * grid.pixel(),
               grid.lower(py) + (j + 0.5) / kSub * grid.pixel());
  return sum / (kSub * kSub);
}

TEST(SpotLight, FullInsideInnerConeZeroOutsideOuterSmoothstepBetween) {
  RenderResult result = render_text(kSpotScene, "spot.toml");
  const Image& film = result.film;
  const DownGrid grid{128, 4.0};
  const double tan_inner = std::tan(kInnerDeg * kPi / 180.0);
  const double tan_outer = std::tan(kOuterDeg * kPi / 180.0);
  int inner = 0, outer = 0, between = 0;
  for (int py = 0; py < grid.resolution; ++py) {
    for (int px = 0; px < grid.resolution; ++px) {
      // Nearest and farthest floor point of the pixel from the axis: the angle to the axis
      // grows with rho, so these bound every sample's angle.
      double x0 = grid.lower(px), x1 = x0 + grid.pixel();
      double z0 = grid.lower(py), z1 = z0 + grid.pixel();
      double near_x = std::clamp(0.0, x0, x1), near_z = std::clamp(0.0, z0, z1);
      double far_x = std::max(std::abs(x0), std::abs(x1));
      double far_z = std::max(std::abs(z0), std::abs(z1));
      double rho_min = std::hypot(near_x, near_z), rho_max = std::hypot(far_x, far_z);
      const float radiance = film.at(px, py, kR);
      const float visibility = film.at(px, py, kFirstLight);
      auto point = [](double x, double z) { return spot_radiance(x, z, false); };
      auto spot = [](double x, double z) { return spot_radiance(x, z, true); };
      if (rho_max < kSpotHeight * tan_inner) {
        // Wholly inside the inner cone: the point-light formula. Noise of 8x8 stratified
        // samples: |grad f| p / (sqrt(12) * 64) with |grad f| / f <= 3 rho / (rho^2 + h^2)
        // <= 0.5 per unit and p = 1/32: 7e-5 relative. 1e-3 is > 10 sigma and covers float
        // accumulation.
        ++inner;
        double expected = pixel_mean(grid, px, py, point);
        EXPECT_NEAR(radiance, expected, 1e-3 * expected) << "inner pixel " << px << "," << py;
        EXPECT_EQ(visibility, 1.0f) << "inner pixel " << px << "," << py;
      } else if (rho_min > kSpotHeight * tan_outer) {
        // Wholly outside the outer cone: nothing at all, and no light to be visible.
        ++outer;
        EXPECT_EQ(radiance, 0.0f) << "outer pixel " << px << "," << py;
        EXPECT_EQ(visibility, 0.0f) << "outer pixel " << px << "," << py;
      } else if (rho_min > kSpotHeight * tan_inner && rho_max < kSpotHeight * tan_outer) {
        // Wholly in the falloff band: strictly between 0 and the point-light value, and the
        // smoothstep-weighted mean. There |grad f| <= (1.5 dt/drho + 0.6) f_point with
        // dt/drho <= 2.5 (t runs 0..1 while cos goes 0.866..0.940 over 0.43 units), so the
        // noise is <= 4.3 f_point p / (sqrt(12) * 64) = 6e-4 f_point; 5e-3 f_point is 8 sigma.
        ++between;
        double unattenuated = pixel_mean(grid, px, py, point);
        double expected = pixel_mean(grid, px, py, spot);
        EXPECT_GT(radiance, 0.0f) << "falloff pixel " << px << "," << py;
        EXPECT_LT(radiance, unattenuated) << "falloff pixel " << px << "," << py;
        EXPECT_NEAR(radiance, expected, 5e-3 * unattenuated) << "falloff pixel " << px << "," << py;
        EXPECT_EQ(visibility, 1.0f) << "falloff pixel " << px << "," << py;
      }
    }
  }
  // Each region holds many pixels (the falloff band alone covers ~2.5 m^2 = ~2500 pixels).
  EXPECT_GT(inner, 1000);
  EXPECT_GT(between, 1000);
  EXPECT_GT(outer, 5000);
}

// ---------------------------------------------------------------------------------------
// Directional light

// A plane rotated 30 degrees about x (normal (0, cos 30, sin 30), right-handed rotation) under
// a directional light travelling along (1, -3, -2), seen head-on by an orthographic camera.
TEST(DirectionalLight, TiltedPlaneGetsAlbedoOverPiTimesIrradianceTimesCosine) {
  const glm::dvec3 normal(0.0, std::cos(kPi / 6.0), std::sin(kPi / 6.0));
  const glm::dvec3 travel = glm::normalize(glm::dvec3(1.0, -3.0, -2.0));
  const double cos_theta = glm::dot(normal, -travel);  // 0.9616
  ASSERT_GT(cos_theta, 0.5);
  std::ostringstream toml;
  toml.precision(17);
  toml << R"(
format = 1
[render]
resolution = [32, 32]
spp = 4
[camera]
type = "orthographic"
position = [)"
       << 5.0 * normal.x << ", " << 5.0 * normal.y << ", " << 5.0 * normal.z << R"(]
look_at = [0, 0, 0]
up = [0, 1, 0]
height = 2
[materials.paint]
type = "diffuse"
albedo = [0.2, 0.5, 0.8]
[lights.sun]
type = "directional"
direction = [1, -3, -2]
irradiance = 2
[objects.slope]
type = "plane"
material = "paint"
size = [4, 4]
transform = { rotate = [30, 0, 0] }
)";
  RenderResult result = render_text(toml.str(), "directional.toml");
  const Image& film = result.film;
  const double albedo[3] = {0.2, 0.5, 0.8};
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      ASSERT_EQ(film.at(x, y, kCoverage), 1.0f) << x << "," << y;
      EXPECT_EQ(film.at(x, y, kFirstLight), 1.0f) << x << "," << y;
      for (int c = 0; c < 3; ++c) {
        // Constant over the plane, so no sampling error: only float rounding of the normal,
        // the light direction and the dot product (~1e-7 each). 1e-5 relative is ~100 ulps.
        double expected = albedo[c] / kPi * 2.0 * cos_theta;
        EXPECT_NEAR(film.at(x, y, kR + c), expected, 1e-5 * expected)
            << "pixel " << x << "," << y << " channel " << c;
      }
    }
  }
}

// ---------------------------------------------------------------------------------------
// Rect light

// Irradiance at a point a height h below the centre of a parallel rectangle of sides A x B
// and radiance L, facing it.
//
// The view factor from a differential area to a parallel rectangle of sides X x Y whose
// corner lies on the element's normal, at distance h (Howell's catalogue, case B-3), is
//   F = 1/(2 pi) [ X/sqrt(X^2+h^2) atan(Y/sqrt(X^2+h^2)) + Y/sqrt(Y^2+h^2) atan(X/sqrt(Y^2+h^2)) ].
// A point below the centre sees four such quadrants with X = A/2, Y = B/2, and a Lambertian
// emitter of radiance L gives E = pi L F_total, so
//   E = 2 L [ x/sqrt(x^2+h^2) atan(y/sqrt(x^2+h^2)) + y/sqrt(y^2+h^2) atan(x/sqrt(y^2+h^2)) ]
// with x = A/2, y = B/2. Checks: an infinite square (x = y -> inf) gives 2 L (pi/4 + pi/4)
// = pi L; a tiny one gives L A B / h^2 (a point source of intensity L A B). For A = B = h = 1
// it is 0.752275 L, which a 600x600 midpoint quadrature of L h^2 / r^4 reproduces to 1e-6.
double irradiance_below_rect_centre(double radiance, double width, double height, double h) {
  const double x = 0.5 * width, y = 0.5 * height;
  const double hx = std::sqrt(x * x + h * h), hy = std::sqrt(y * y + h * h);
  return 2.0 * radiance * (x / hx * std::atan(y / hx) + y / hy * std::atan(x / hy));
}

TEST(RectLight, IrradianceFormulaLimits) {
  // The formula itself: far away it is a point source, close up an infinite plane (pi L).
  EXPECT_NEAR(irradiance_below_rect_centre(1.0, 0.01, 0.02, 10.0), 0.01 * 0.02 / 100.0, 1e-9);
  EXPECT_NEAR(irradiance_below_rect_centre(1.0, 1e6, 1e6, 1.0), kPi, 1e-5);
  EXPECT_NEAR(irradiance_below_rect_centre(1.0, 1.0, 1.0, 1.0), 0.752275, 1e-6);
}

// A rect light at height h facing straight down onto a small patch of the plane y = 0; an
// orthographic camera between them sees a 1 cm square of the patch around the point below
// the light's centre (E varies by ~1e-5 relative over it: negligible).
std::string rect_scene(double width, double height, double h) {
  std::ostringstream toml;
  toml.precision(17);
  toml << R"(
format = 1
[render]
resolution = [5, 5]
spp = 4
[camera]
type = "orthographic"
position = [0, )"
       << 0.5 * h << R"(, 0]
look_at = [0, 0, 0]
up = [0, 0, -1]
height = 0.01
[materials.grey]
type = "diffuse"
albedo = [0.5, 0.5, 0.5]
[lights.panel]
type = "rect"
position = [0, )"
       << h << R"(, 0]
look_at = [0, 0, 0]
size = [)"
       << width << ", " << height << R"(]
radiance = 2
samples = 256
[objects.patch]
type = "plane"
material = "grey"
size = [0.1, 0.1]
)";
  return toml.str();
}

struct RectCase {
  double width, height, h;
};

class RectLightBelowCentre : public ::testing::TestWithParam<RectCase> {};

TEST_P(RectLightBelowCentre, RadianceIsAlbedoOverPiTimesClosedFormIrradiance) {
  const RectCase c = GetParam();
  RenderResult result = render_text(rect_scene(c.width, c.height, c.h), "rect.toml");
  const double expected = 0.5 / kPi * irradiance_below_rect_centre(2.0, c.width, c.height, c.h);
  // Statistical tolerance: each shading point averages 256 stratified (16x16) area samples,
  // each pixel 4 such points. A simulation of exactly this estimator (1000 trials) gives a
  // relative standard deviation per pixel of 7e-4 (1 x 1 at h = 1), 1.3e-3 (1.5 x 0.5 at
  // h = 0.8) and 1.9e-3 (1 x 1 at h = 0.5), with bias < 1e-4. Per pixel we allow 1% (>= 5
  // sigma), and for the mean of the 25 pixels (independent streams) 0.3% (>= 8 sigma).
  double sum = 0.0;
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 5; ++x) {
      ASSERT_EQ(result.film.at(x, y, kCoverage), 1.0f);
      EXPECT_EQ(result.film.at(x, y, kFirstLight), 1.0f) << x << "," << y;
      EXPECT_NEAR(result.film.at(x, y, kR), expected, 1e-2 * expected) << x << "," << y;
      sum += result.film.at(x, y, kR);
    }
  }
  EXPECT_NEAR(sum / 25.0, expected, 3e-3 * expected);
  // Centre pixel, as the brief states it.
  EXPECT_NEAR(result.film.at(2, 2, kR), expected, 1e-2 * expected);
}

INSTANTIATE_TEST_SUITE_P(Shapes, RectLightBelowCentre,
                         ::testing::Values(RectCase{1.0, 1.0, 1.0}, RectCase{1.5, 0.5, 0.8},
                                           RectCase{1.0, 1.0, 0.5}));

// A ceiling 0.5 above a rect light that faces down: every point of it lies behind the
// emitter's plane and gets nothing, though its (camera-facing) normal points at the light.
// The same light turned to face up lights the whole view, and its centre matches the closed
// form, so the zero is the emitter's one-sidedness and nothing else.
constexpr char kCeilingScene[] = R"(
format = 1
[render]
resolution = [16, 16]
spp = 4
[camera]
type = "orthographic"
position = [0, 1.25, 0]
look_at = [0, 2, 0]
up = [0, 0, -1]
height = 3
[materials.grey]
type = "diffuse"
albedo = [0.5, 0.5, 0.5]
[lights.panel]
type = "rect"
position = [0, 1, 0]
look_at = [0, 0, 0]
size = [1, 1]
radiance = 2
samples = 16
[objects.ceiling]
type = "plane"
material = "grey"
size = [4, 4]
transform = { translate = [0, 1.5, 0] }
)";

TEST(RectLight, PointsBehindTheEmitterGetNothing) {
  RenderResult behind = render_text(kCeilingScene, "ceiling.toml");
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      ASSERT_EQ(behind.film.at(x, y, kCoverage), 1.0f);
      EXPECT_EQ(behind.film.at(x, y, kR), 0.0f) << x << "," << y;
      EXPECT_EQ(behind.film.at(x, y, kFirstLight), 0.0f) << x << "," << y;
    }
  }

  RenderResult facing = render_text(kCeilingScene, "ceiling.toml",
                                    {{"lights.panel.look_at", "[0, 2, 0]"},
                                     {"lights.panel.samples", "256"},
                                     {"camera.height", "0.01"}});
  const double expected = 0.5 / kPi * irradiance_below_rect_centre(2.0, 1.0, 1.0, 0.5);
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      EXPECT_EQ(facing.film.at(x, y, kFirstLight), 1.0f) << x << "," << y;
      // Same estimator as RectLightBelowCentre (1 x 1 at h = 0.5): 1.9e-3 per pixel; 1%.
      EXPECT_NEAR(facing.film.at(x, y, kR), expected, 1e-2 * expected) << x << "," << y;
    }
  }
}

// Camera rays see a rect light's front face at its radiance, and see through it from behind
// (a one-sided emitter that blocks nothing): a 2 x 2 panel filling the middle of a 16-pixel
// orthographic view 4 units wide covers pixels 4..11 exactly.
constexpr const char* kPanelInView = R"(
format = 1
[render]
resolution = [16, 16]
spp = 1
background = [0.25, 0.25, 0.25]
[camera]
type = "orthographic"
position = [0, 0, 5]
look_at = [0, 0, 0]
height = 4
[lights.panel]
type = "rect"
position = [0, 0, 0]
look_at = [0, 0, 1]
size = [2, 2]
radiance = 3
[materials.grey]
type = "diffuse"
albedo = [0.5, 0.5, 0.5]
[objects.far]
type = "sphere"
radius = 0.1
material = "grey"
[objects.far.transform]
translate = [0, 0, -100]
)";

TEST(RectLight, CameraSeesTheFrontFaceAtItsRadianceAndNothingFromBehind) {
  const RenderResult front = render_text(kPanelInView, "panel.toml");
  const RenderResult behind =
      render_text(kPanelInView, "panel.toml", {{"lights.panel.look_at", "[0, 0, -1]"}});
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      const bool on_panel = x >= 4 && x < 12 && y >= 4 && y < 12;
      EXPECT_EQ(front.film.at(x, y, kR), on_panel ? 3.0f : 0.25f) << x << "," << y;
      EXPECT_EQ(behind.film.at(x, y, kR), 0.25f) << x << "," << y;
    }
  }
}

// ---------------------------------------------------------------------------------------
// Shadow-ray offset at its limits

// A point light 5e-5 above the plane y = 0, less than the shadow ray's 1e-4 offset. An
// orthographic camera sees a 1e-4 square around the point below it, so every shading point is
// within 8.7e-5 of the light. Nothing lies between the floor and the light: every pixel must
// be lit (vis == 1), however the offset is chosen.
TEST(ShadowRayOffset, LightCloserThanTheOffsetDoesNotShadowThePointBelowIt) {
  RenderResult result = render_text(R"(
format = 1
[render]
resolution = [4, 4]
spp = 4
[camera]
type = "orthographic"
position = [0, 1, 0]
look_at = [0, 0, 0]
up = [0, 0, -1]
height = 1e-4
[materials.grey]
type = "diffuse"
albedo = [0.5, 0.5, 0.5]
[lights.bulb]
type = "point"
position = [0, 5e-5, 0]
intensity = 1
[objects.floor]
type = "plane"
material = "grey"
size = [1, 1]
)",
                                    "near_light.toml");
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      ASSERT_EQ(result.film.at(x, y, kCoverage), 1.0f);
      EXPECT_EQ(result.film.at(x, y, kFirstLight), 1.0f) << "pixel " << x << "," << y;
      EXPECT_GT(result.film.at(x, y, kR), 0.0f) << "pixel " << x << "," << y;
      EXPECT_TRUE(std::isfinite(result.film.at(x, y, kR))) << "pixel " << x << "," << y;
    }
  }
}

// An unoccluded 20 x 20 plane lit by a point light, seen from 5000 units away at 53 degrees
// from its normal through a 0.05 degree lens (the view spans ~+-3.6 units on the plane, so the
// plane fills the frame). At that distance the hit point carries a float error of a few 1e-4
// (ulp(4000) = 2.4e-4), more than a fixed 1e-4 offset: any pixel below 1 is self-shadowing.
TEST(ShadowRayOffset, FarCameraSeesNoAcne) {
  RenderResult result = render_text(R"(
format = 1
[render]
resolution = [64, 48]
spp = 2
[camera]
type = "perspective"
position = [0, 3000, 4000]
look_at = [0, 0, 0]
up = [0, 1, 0]
fov = 0.05
[materials.grey]
type = "diffuse"
albedo = [0.5, 0.5, 0.5]
[lights.key]
type = "point"
position = [0, 4, 0]
intensity = 20
[objects.floor]
type = "plane"
material = "grey"
size = [20, 20]
)",
                                    "far_camera.toml");
  int covered = 0, acne = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      if (result.film.at(x, y, kCoverage) == 0.0f) continue;
      ++covered;
      if (result.film.at(x, y, kFirstLight) != 1.0f) ++acne;
    }
  }
  EXPECT_EQ(covered, 64 * 48);  // the plane fills the frame
  EXPECT_EQ(acne, 0) << acne << " of " << covered << " pixels self-shadowed";
}

}  // namespace
}  // namespace mapray
