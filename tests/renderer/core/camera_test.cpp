// Ray differentials against finite differences of neighbouring pixels' rays.
#include <gtest/gtest.h>

#include "renderer/core/camera.h"
#include "renderer/core/ray.h"

namespace mapray {
namespace {

Camera perspective_camera() {
  CameraFrame frame = CameraFrame::look_at({0.3f, 1.5f, 4.0f}, {0.0f, 0.0f, 0.0f}, {0, 1, 0});
  return Camera(Camera::Projection::kPerspective, frame, 50.0f, 320, 240);
}

// Central differences are exact to second order: the error is O(pixel angle^2), far below
// the tolerance relative to the derivative itself.
void expect_near_vec(const glm::vec3& a, const glm::vec3& b, float relative) {
  float scale = std::max(glm::length(a), glm::length(b));
  EXPECT_LT(glm::length(a - b), relative * scale)
      << "(" << a.x << "," << a.y << "," << a.z << ") vs (" << b.x << "," << b.y << "," << b.z
      << ")";
}

TEST(CameraDifferentials, PerspectiveDirectionsMatchFiniteDifferences) {
  Camera camera = perspective_camera();
  for (glm::vec2 px : {glm::vec2(160, 120), glm::vec2(10.5f, 20.5f), glm::vec2(300.5f, 230.5f)}) {
    RayDifferential diff = camera.differential(px.x, px.y);
    glm::vec3 fd_x = 0.5f * (camera.generate(px.x + 1, px.y).direction -
                             camera.generate(px.x - 1, px.y).direction);
    glm::vec3 fd_y = 0.5f * (camera.generate(px.x, px.y + 1).direction -
                             camera.generate(px.x, px.y - 1).direction);
    expect_near_vec(diff.ddirection_dx, fd_x, 1e-3f);
    expect_near_vec(diff.ddirection_dy, fd_y, 1e-3f);
    EXPECT_EQ(diff.dorigin_dx, glm::vec3(0.0f));
  }
}

// The transferred differential predicts where the neighbouring pixels' rays meet a plane.
TEST(CameraDifferentials, TransferToPlaneMatchesNeighbouringHits) {
  Camera camera = perspective_camera();
  const glm::vec3 n = glm::normalize(glm::vec3(0.1f, 1.0f, 0.2f));
  auto hit = [&](float x, float y) {
    Ray r = camera.generate(x, y);
    float t = -glm::dot(r.origin, n) / glm::dot(r.direction, n);
    return r.origin + t * r.direction;
  };
  for (glm::vec2 px : {glm::vec2(160, 200), glm::vec2(40.5f, 180.5f)}) {
    Ray ray = camera.generate(px.x, px.y);
    float t = -glm::dot(ray.origin, n) / glm::dot(ray.direction, n);
    ASSERT_GT(t, 0.0f);
    HitDifferential d = transfer_to_hit(ray, camera.differential(px.x, px.y), t, n);
    expect_near_vec(d.dp_dx, 0.5f * (hit(px.x + 1, px.y) - hit(px.x - 1, px.y)), 2e-3f);
    expect_near_vec(d.dp_dy, 0.5f * (hit(px.x, px.y + 1) - hit(px.x, px.y - 1)), 2e-3f);
  }
}

TEST(CameraDifferentials, OrthographicMovesOriginsOnly) {
  CameraFrame frame = CameraFrame::look_at({0, 5, 0}, {0, 0, 0}, {0, 0, -1});
  Camera camera(Camera::Projection::kOrthographic, frame, 4.0f, 100, 100);
  RayDifferential diff = camera.differential(50, 50);
  glm::vec3 fd = camera.generate(51, 50).origin - camera.generate(50, 50).origin;
  expect_near_vec(diff.dorigin_dx, fd, 1e-5f);
  EXPECT_NEAR(glm::length(diff.dorigin_dx), 0.04f, 1e-6f);
  EXPECT_EQ(diff.ddirection_dx, glm::vec3(0.0f));
}

// After a bounce off a mirror sphere, the reflected differential predicts the neighbouring
// pixels' reflected rays (origins and directions).
TEST(CameraDifferentials, MirrorSphereReflectionMatchesFiniteDifferences) {
  Camera camera = perspective_camera();
  const glm::vec3 centre(0.0f, 0.2f, 0.0f);
  const float radius = 1.0f;
  struct Bounce {
    Ray ray;
    float t;
    glm::vec3 p, n;
  };
  auto bounce = [&](float x, float y) {
    Bounce b;
    b.ray = camera.generate(x, y);
    glm::vec3 oc = b.ray.origin - centre;
    float half_b = glm::dot(oc, b.ray.direction);
    float disc = half_b * half_b - (glm::dot(oc, oc) - radius * radius);
    EXPECT_GT(disc, 0.0f);
    b.t = -half_b - std::sqrt(disc);
    b.p = b.ray.origin + b.t * b.ray.direction;
    b.n = (b.p - centre) / radius;
    return b;
  };
  const glm::vec2 px(175.5f, 110.5f);
  Bounce here = bounce(px.x, px.y);
  RayDifferential diff = camera.differential(px.x, px.y);
  HitDifferential dp = transfer_to_hit(here.ray, diff, here.t, here.n);
  RayDifferential reflected =
      reflect_differential(here.ray, diff, dp, here.n, dp.dp_dx / radius, dp.dp_dy / radius);
  auto reflected_dir = [&](float x, float y) {
    Bounce b = bounce(x, y);
    return reflect(b.ray.direction, b.n);
  };
  expect_near_vec(reflected.dorigin_dx,
                  0.5f * (bounce(px.x + 1, px.y).p - bounce(px.x - 1, px.y).p), 2e-3f);
  expect_near_vec(reflected.ddirection_dx,
                  0.5f * (reflected_dir(px.x + 1, px.y) - reflected_dir(px.x - 1, px.y)), 5e-3f);
  expect_near_vec(reflected.ddirection_dy,
                  0.5f * (reflected_dir(px.x, px.y + 1) - reflected_dir(px.x, px.y - 1)), 5e-3f);
}

// At grazing incidence the transfer stays finite (clamped), never NaN or infinite.
TEST(CameraDifferentials, GrazingTransferIsFinite) {
  Ray ray;
  ray.origin = {0, 1, 0};
  ray.direction = glm::normalize(glm::vec3(1, -1e-7f, 0));
  RayDifferential diff;
  diff.valid = true;
  diff.ddirection_dx = {0, 1e-3f, 0};
  HitDifferential d = transfer_to_hit(ray, diff, 1e6f, {0, 1, 0});
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isfinite(d.dp_dx[i]));
}

}  // namespace
}  // namespace mapray
