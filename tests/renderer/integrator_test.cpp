// The integrator's hit footprint (dp, duv, dn) against finite differences of neighbouring
// pixels' hits, on a textured plane and a textured sphere.
#include <gtest/gtest.h>

#include "renderer/integrator.h"
#include "renderer/scene/build.h"
#include "renderer/scene/scene_loader.h"

namespace mapray {
namespace {

constexpr char kScene[] = R"(
format = 1
[render]
resolution = [200, 150]
spp = 1
[camera]
position = [0.5, 2.0, 4.0]
look_at = [0, 0.3, 0]
fov = 40
[textures.checker]
type = "checkerboard"
uv_scale = [4, 4]
[materials.board]
type = "diffuse"
albedo = "checker"
[objects.floor]
type = "plane"
material = "board"
size = [6, 6]
transform = { rotate = [0, 25, 0] }
[objects.ball]
type = "sphere"
material = "board"
radius = 0.6
transform = { translate = [0, 0.6, 0] }
)";

struct Probe {
  bool hit;
  SurfaceHit surface;
};

class Footprint : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = build_scene(load_scene_from_string(kScene, "footprint.toml"), 1);
    integrator_ = std::make_unique<Integrator>(*scene_);
  }
  Probe probe(float x, float y) const {
    Probe p;
    Ray ray = scene_->camera->generate(x, y);
    p.hit = integrator_->intersect(ray, scene_->camera->differential(x, y), p.surface);
    return p;
  }
  // Central differences agree with the analytic footprint to second order in the pixel size.
  void expect_matches_neighbours(float x, float y, unsigned geometry_id) {
    Probe c = probe(x, y), l = probe(x - 1, y), r = probe(x + 1, y), u = probe(x, y - 1),
          d = probe(x, y + 1);
    for (const Probe* p : {&c, &l, &r, &u, &d}) {
      ASSERT_TRUE(p->hit);
      ASSERT_EQ(p->surface.geometry_id, geometry_id) << "neighbour on another surface";
    }
    auto near = [](auto a, auto b, float tolerance, const char* what) {
      float scale = std::max(glm::length(a), glm::length(b));
      EXPECT_LE(glm::length(a - b), tolerance * scale + 1e-7f) << what;
    };
    near(c.surface.dp.dp_dx, 0.5f * (r.surface.position - l.surface.position), 2e-2f, "dp/dx");
    near(c.surface.dp.dp_dy, 0.5f * (d.surface.position - u.surface.position), 2e-2f, "dp/dy");
    near(c.surface.duv_dx, 0.5f * (r.surface.uv - l.surface.uv), 2e-2f, "duv/dx");
    near(c.surface.duv_dy, 0.5f * (d.surface.uv - u.surface.uv), 2e-2f, "duv/dy");
    near(c.surface.dn_dx, 0.5f * (r.surface.shading_normal - l.surface.shading_normal), 2e-2f,
         "dn/dx");
  }

  unsigned geometry_of(const std::string& object) const {
    for (unsigned id = 0; id < scene_->geometry.size(); ++id)
      if (scene_->geometry[id].object == object) return id;
    ADD_FAILURE() << "no geometry for " << object;
    return 0;
  }

  std::unique_ptr<BuiltScene> scene_;
  std::unique_ptr<Integrator> integrator_;
};

TEST_F(Footprint, PlaneMatchesNeighbouringPixels) {
  // Lower part of the frame: the floor, away from the ball.
  expect_matches_neighbours(30.5f, 130.5f, geometry_of("floor"));
  expect_matches_neighbours(170.5f, 120.5f, geometry_of("floor"));
  EXPECT_EQ(probe(30.5f, 130.5f).surface.dn_dx, glm::vec3(0.0f));  // flat
}

TEST_F(Footprint, SphereMatchesNeighbouringPixels) {
  // The ball is in the middle of the frame; avoid its seam (u = 0) and its poles.
  expect_matches_neighbours(100.5f, 75.5f, geometry_of("ball"));
  expect_matches_neighbours(92.5f, 70.5f, geometry_of("ball"));
}

}  // namespace
}  // namespace mapray
