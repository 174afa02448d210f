// The integrator's hit footprint (dp, duv, dn) against finite differences of neighbouring
// pixels' hits, on a textured plane and a textured sphere.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/integrator/integrator.h"
#include "renderer/materials/diffuse_material.h"
#include "renderer/pipeline/build.h"
#include "renderer/pipeline/render.h"
#include "renderer/pipeline/scene_loader.h"
#include "renderer/shapes/mesh_shape.h"
#include "tests/test_util.h"
#include "textures/image_texture.h"

namespace mapray {
namespace {

constexpr char kCheckerBallScene[] = R"(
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
    scene_ = build_scene(load_scene_from_string(kCheckerBallScene, "footprint.toml"), 1);
    integrator_ = std::make_unique<Integrator>(*scene_);
  }
  Probe probe(float x, float y) const {
    Probe p;
    Ray ray = scene_->camera->generate(x, y);
    p.hit = integrator_->intersect(ray, scene_->camera->differential(x, y), RayCone{}, p.surface);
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
    for (unsigned id = 0; id < scene_->shapes.size(); ++id)
      if (scene_->shapes[id]->object() == object) return id;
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

// After a bounce off a mirror sphere, the reflected differential still predicts where the
// neighbouring pixels' reflected rays land on the wall behind the camera's view.
TEST(FootprintAfterMirror, SphereReflectionMatchesNeighbouringPixels) {
  constexpr char kMirrorScene[] = R"(
format = 1
[render]
resolution = [160, 120]
spp = 1
[camera]
position = [0, 1, 4]
look_at = [0, 1, 0]
fov = 30
[textures.checker]
type = "checkerboard"
uv_scale = [8, 8]
[materials.board]
type = "diffuse"
albedo = "checker"
[materials.mirror]
type = "mirror"
[objects.wall]
type = "plane"
material = "board"
size = [40, 40]
transform = { translate = [0, 1, 8], rotate = [-90, 0, 0] }
[objects.ball]
type = "sphere"
material = "mirror"
radius = 1
transform = { translate = [0, 1, 0] }
)";
  auto scene = build_scene(load_scene_from_string(kMirrorScene, "mirror.toml"), 1);
  Integrator integrator(*scene);
  struct Bounce {
    bool ok = false;
    SurfaceHit first, second;
  };
  // The integrator's own mirror step: reflect about the shading normal, carry the differential.
  auto bounce = [&](float x, float y) {
    Bounce b;
    Ray ray = scene->camera->generate(x, y);
    RayDifferential diff = scene->camera->differential(x, y);
    if (!integrator.intersect(ray, diff, RayCone{}, b.first)) return b;
    Ray reflected;
    reflected.direction = glm::normalize(reflect(ray.direction, b.first.shading_normal));
    reflected.origin = spawn_origin(b.first.position, b.first.geometric_normal, reflected.direction,
                                    spawn_offset(b.first.position, b.first.t));
    RayDifferential out = reflect_differential(ray, diff, b.first.dp, b.first.shading_normal,
                                               b.first.dn_dx, b.first.dn_dy);
    b.ok = integrator.intersect(reflected, out, RayCone{}, b.second);
    return b;
  };
  for (glm::vec2 px : {glm::vec2(80.5f, 60.5f), glm::vec2(70.5f, 52.5f), glm::vec2(88.5f, 66.5f)}) {
    Bounce c = bounce(px.x, px.y), l = bounce(px.x - 1, px.y), r = bounce(px.x + 1, px.y),
           u = bounce(px.x, px.y - 1), d = bounce(px.x, px.y + 1);
    for (const Bounce* b : {&c, &l, &r, &u, &d}) ASSERT_TRUE(b->ok) << px.x << "," << px.y;
    auto near = [](glm::vec3 a, glm::vec3 b, const char* what) {
      float scale = std::max(glm::length(a), glm::length(b));
      EXPECT_LE(glm::length(a - b), 3e-2f * scale) << what;
    };
    near(c.second.dp.dp_dx, 0.5f * (r.second.position - l.second.position), "dp/dx");
    near(c.second.dp.dp_dy, 0.5f * (d.second.position - u.second.position), "dp/dy");
    // The sphere spreads the footprint: the wall footprint is far larger than a direct view's.
    EXPECT_GT(glm::length(c.second.dp.dp_dx), 5.0f * glm::length(c.first.dp.dp_dx));
  }
}

// Degenerate uv mappings (all three uvs equal, or on one line) give a finite footprint and a
// finite mip level, never NaN: the level falls back towards 0 where uv does not change.
TEST(FootprintDegenerate, ZeroAreaUvTrianglesStayFinite) {
  Image checker(8, 8, {"R", "G", "B"});
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      for (int c = 0; c < 3; ++c) checker.at(x, y, c) = float((x + y) % 2);
  for (const std::vector<glm::vec2>& uvs :
       {std::vector<glm::vec2>(4, glm::vec2(0.3f, 0.7f)),                 // a point
        std::vector<glm::vec2>{{0, 0}, {1, 1}, {0.5f, 0.5f}, {2, 2}}}) {  // a line
    BuiltScene scene;
    scene.render.width = scene.render.height = 16;
    scene.render.spp = 1;
    scene.device = std::make_unique<EmbreeDevice>(1);
    scene.scene = std::make_unique<EmbreeScene>(*scene.device);
    TriangleMesh mesh;
    mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}, {1, 1, 0}};
    mesh.uvs = uvs;
    mesh.triangles = {{0, 1, 2}, {2, 1, 3}};
    auto shape = std::make_shared<const MeshShape>("quad", glm::mat4(1.0f), std::move(mesh));
    shape->add_to(*scene.scene);
    scene.scene->commit();
    scene.shapes.push_back(shape);
    scene.geometry_material.push_back(0);
    for (TextureFilter filter : {TextureFilter::kTrilinear, TextureFilter::kEwa}) {
      ImageSampling sampling;
      sampling.filter = filter;
      scene.materials = {std::make_shared<DiffuseMaterial>(
          glm::vec3(0.8f), std::make_shared<ImageTexture>(checker, sampling))};
      scene.camera = std::make_unique<Camera>(Camera::Projection::kPerspective,
                                              CameraFrame::look_at({0, 0, 3}, {0, 0, 0}, {0, 1, 0}),
                                              40.0f, 16, 16);
      Integrator integrator(scene);
      SurfaceHit hit;
      Ray ray = scene.camera->generate(8.5f, 8.5f);
      ASSERT_TRUE(
          integrator.intersect(ray, scene.camera->differential(8.5f, 8.5f), RayCone{}, hit));
      for (float v : {hit.duv_dx.x, hit.duv_dx.y, hit.duv_dy.x, hit.duv_dy.y})
        EXPECT_TRUE(std::isfinite(v));
      std::vector<float> pixel(integrator.channel_count());
      RayCounts counts;
      integrator.render_pixel(8, 8, pixel.data(), counts, nullptr);
      for (float v : pixel) EXPECT_TRUE(std::isfinite(v));
      EXPECT_GE(pixel[kLod], 0.0f);
    }
  }
}

}  // namespace
}  // namespace mapray

namespace mapray {
namespace {

// A wave's storage is reused from path to path: what a shading leaves must not leak into the
// next. A textured floor and an untextured one, side by side, seen from above at the seam: the
// untextured floor's pixels have no textured lookup (lod 0).
TEST(WaveStorage, NothingLeaksFromOnePathToTheNext) {
  const std::string checker =
      (test::source_dir() / "scenes/assets/checker_fine_512.png").string();
  const SceneDesc desc = load_scene_from_string(R"(
format = 1
[render]
resolution = [64, 32]
spp = 4
[camera]
position = [0, 3, 0.01]
look_at = [0, 0, 0]
fov = 60
[textures.t]
type = "image"
file = ")" + checker + R"("
[materials.textured]
type = "diffuse"
albedo = "t"
[materials.plain]
type = "diffuse"
[lights.l]
type = "point"
position = [0, 2, 0]
[objects.left]
type = "plane"
material = "textured"
size = [4, 4]
transform = { translate = [-2, 0, 0] }
[objects.right]
type = "plane"
material = "plain"
size = [4, 4]
transform = { translate = [2, 0, 0] }
)",
                                                "wave.toml");
  RenderOptions options;
  options.threads = 1;
  options.progress = false;
  const Image film = render_scene(desc, options).film;
  int textured = 0;
  for (int y = 0; y < film.height(); ++y) {
    for (int x = 0; x < film.width(); ++x) {
      const float lod = film.at(x, y, kLod);
      if (x >= film.width() / 2 + 2) {
        EXPECT_EQ(lod, 0.0f) << x << "," << y;
      } else if (x < film.width() / 2 - 2 && lod > 0.0f) {
        ++textured;
      }
    }
  }
  EXPECT_GT(textured, 0);
}

}  // namespace
}  // namespace mapray
