// Environment maps captured from the scene and read from files: a capture at a mirror's
// centre reproduces its traced reflection there, parallax grows with the mirror's size, and
// bad maps are scene errors at the key that names them.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "renderer/analysis/mirror_pixels.h"
#include "renderer/core/errors.h"
#include "renderer/integrator/integrator.h"
#include "renderer/materials/material_desc.h"
#include "renderer/pipeline/approximations.h"
#include "renderer/pipeline/environment_capture.h"
#include "renderer/pipeline/render.h"
#include "renderer/pipeline/scene_loader.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

const std::string kRoom = (test::source_dir() / "scenes/envmap/mirror-room.toml").string();

// The mirror-room ball at `radius`, seen from three radii away, at 120x90: the env-mapped
// frame's error on its mirror pixels against the traced reflection at 16 samples a pixel.
double mirror_rmse(float radius) {
  const std::string r = std::to_string(radius), d = std::to_string(3.0f * radius);
  const SceneDesc scene = load_scene(kRoom, {{"render.resolution", "[120, 90]"},
                                             {"objects.ball.radius", r},
                                             {"camera.position", "[0.0, 1.1, " + d + "]"},
                                             {"camera.look_at", "[0.0, 1.1, 0.0]"}});
  RenderOptions options;
  const RenderResult approx = render_scene(scene, options);
  const RenderResult traced = render_scene(to_reference(scene, 16, "envmaps.room"), options);
  const MaskedError error = mirror_error(approx.film, traced.film).all;
  EXPECT_GT(error.pixels, 120 * 90 / 4);  // the ball fills much of the frame
  return error.rmse;
}

// At the capture point the map is the reflection: a ball of radius 0.05 in a room 8 wide
// errs only by filtering and sampling (0.011 at 400x300); at radius 0.5 its reflections
// leave the capture point by half a metre and parallax more than doubles the error.
TEST(EnvironmentCapture, ReproducesTheTracedReflectionAtItsPoint) {
  const double small = mirror_rmse(0.05f), large = mirror_rmse(0.5f);
  EXPECT_LT(small, 0.02);
  EXPECT_GT(large, 2.0 * small);
}

// mirror_in_mirror marks the samples whose traced reflection meets a mirror: never on one
// convex ball, on the three balls where they reflect each other, and
// nowhere where mirrors look their reflections up; a scene without maps has no such channel.
TEST(EnvironmentCapture, MarksTracedReflectionsThatShowAMirror) {
  auto film = [](const std::string& scene, bool traced) {
    const SceneDesc desc =
        load_scene((test::source_dir() / scene).string(), {{"render.resolution", "[80, 60]"}});
    return render_scene(traced ? to_reference(desc, std::nullopt, "envmaps.room") : desc,
                        RenderOptions{})
        .film;
  };
  auto marked = [](const Image& image) {
    const int c = image.channel_index(kMirrorInMirrorChannel);
    EXPECT_GE(c, 0);
    int count = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) count += c >= 0 && image.at(x, y, c) > 0.0f;
    return count;
  };
  EXPECT_EQ(marked(film("scenes/envmap/mirror-room.toml", true)), 0);
  const Image balls = film("scenes/envmap/mirror-balls.toml", true);
  const MirrorError split = mirror_error(balls, balls);
  EXPECT_GT(split.mirror_in_mirror.pixels, 80 * 60 / 50);
  EXPECT_GT(split.surroundings.pixels, split.mirror_in_mirror.pixels);
  // Nearly every marked pixel is a mirror pixel (the rest are mixed ones on an outline).
  EXPECT_LE(marked(balls), 1.2 * double(split.mirror_in_mirror.pixels));
  EXPECT_EQ(marked(film("scenes/envmap/mirror-balls.toml", false)), 0);
  const Image plain =
      render_scene(load_scene((test::source_dir() / "scenes/mip/mirror-sphere.toml").string(),
                              {{"render.resolution", "[8, 6]"}}),
                   RenderOptions{})
          .film;
  EXPECT_LT(plain.channel_index(kMirrorInMirrorChannel), 0);
}

// The capture leaves out the objects whose mirrors read the map, and only those.
TEST(EnvironmentCapture, HidesTheMirrorsThatReadIt) {
  SceneDesc scene = load_scene(kRoom);
  EXPECT_EQ(envmap_users(scene, "room"), std::vector<std::string>{"ball"});
  scene.materials.at("chrome") = scene.materials.at("chrome")->with_traced_reflections();
  EXPECT_TRUE(envmap_users(scene, "room").empty());
  // Seen from in front of the ball, the back face (+z looks back at the camera; the ball
  // lies towards -z) shows the ball only when it is not hidden.
  scene = load_scene(kRoom);
  const glm::vec3 eye(0.0f, 1.1f, 2.0f);
  const std::vector<Image> hidden = capture_cube(scene, {"ball"}, eye, 8, 1, 1);
  const std::vector<Image> shown = capture_cube(scene, {}, eye, 8, 1, 1);
  const int front = 2;  // -z, towards the ball
  double difference = 0.0;
  for (int k = 0; k < 3; ++k)
    difference += std::abs(hidden[front].at(4, 4, k) - shown[front].at(4, 4, k));
  EXPECT_GT(difference, 0.01);
  EXPECT_EQ(hidden[4].data(), shown[4].data());  // +z, away from it: the same
}

// A horizontal cross read from a file: each face where environment_layout.h puts it, so each
// axis direction reads its face's colour.
TEST(EnvironmentCapture, ReadsAHorizontalCross) {
  const int n = 4;
  // Cells of the cross in cube_faces() order (+y, -x, -z, +x, +z, -y), one colour each.
  const int cells[6][2] = {{1, 0}, {0, 1}, {1, 1}, {2, 1}, {3, 1}, {1, 2}};
  const unsigned char colours[6][3] = {{255, 0, 0},   {0, 255, 0},   {0, 0, 255},
                                       {255, 255, 0}, {0, 255, 255}, {255, 0, 255}};
  std::vector<unsigned char> rgb(size_t(4 * n) * size_t(3 * n) * 3, 0);
  for (int f = 0; f < 6; ++f)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        for (int k = 0; k < 3; ++k)
          rgb[(size_t(cells[f][1] * n + y) * size_t(4 * n) + size_t(cells[f][0] * n + x)) * 3 +
              size_t(k)] = colours[f][k];
  const std::string path = (test::temp_dir("envmap-cross") / "cross.png").string();
  write_png_rgb8(path, 4 * n, 3 * n, rgb);
  EnvmapDesc desc;
  desc.layout = EnvironmentLayout::kCube;
  desc.file = path;
  const auto map = make_environment_map(SceneDesc{}, desc, glm::vec3(0.0f), 1);
  EXPECT_EQ(map->resolution(), n);
  for (int f = 0; f < 6; ++f) {
    const glm::vec3 c = map->lookup(cube_faces()[size_t(f)].forward, 0.0f);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], colours[f][k] / 255.0f, 1e-6f) << f << " " << k;
  }
}

// [environment]: rays that leave the scene read the sky. Straight up it is the zenith's
// (0.2, 0.35, 0.7) of tools/make_assets.py, within the 8-bit file's rounding. A ball that
// reflects the same map, with nothing around it to cause parallax, is its traced reflection
// bit for bit when both read level 0 on the same samples: the traced ray leaves the scene
// along the same direction and reads the same texels.
TEST(EnvironmentCapture, TheBackgroundIsTheMapAndAMirrorOfItHasNoParallax) {
  const std::string sky = (test::source_dir() / "scenes/envmap/sky-ball.toml").string();
  const RenderResult up = render_scene(load_scene(sky, {{"render.resolution", "[9, 9]"},
                                                        {"camera.look_at", "[0.0, 10.0, 3.0]"},
                                                        {"camera.up", "[0, 0, -1]"},
                                                        {"camera.fov", "5"}}),
                                       RenderOptions{});
  EXPECT_NEAR(up.film.at(4, 4, 0), 0.2f, 0.01f);
  EXPECT_NEAR(up.film.at(4, 4, 1), 0.35f, 0.01f);
  EXPECT_NEAR(up.film.at(4, 4, 2), 0.7f, 0.01f);
  const SceneDesc scene =
      load_scene(sky, {{"render.resolution", "[120, 90]"}, {"envmaps.sky.filter", "\"bilinear\""}});
  const RenderResult approx = render_scene(scene, RenderOptions{});
  const RenderResult traced =
      render_scene(to_reference(scene, std::nullopt, "envmaps.sky"), RenderOptions{});
  const MaskedError error = mirror_error(approx.film, traced.film).all;
  EXPECT_GT(error.pixels, 1000);
  EXPECT_EQ(error.rmse, 0.0);
  EXPECT_EQ(approx.film.data(), traced.film.data());
}

// Where the scene errs, and that its message says `expected`.
FileLoc error_at(const std::string& text, const std::string& expected) {
  const SceneError e =
      test::scene_error(text, (test::source_dir() / "scenes/envmap/t.toml").string());
  EXPECT_NE(e.message().find(expected), std::string::npos) << e.message();
  return e.loc();
}

TEST(EnvironmentCapture, RefusesBadMaps) {
  const std::string dir = test::temp_dir("envmap-files").string();
  write_png_rgb8(dir + "/square.png", 8, 8, std::vector<unsigned char>(8 * 8 * 3, 128));
  auto scene = [&](const std::string& map, const std::string& reflection) {
    return "format = 1\n[render]\nresolution = [8, 8]\n[envmaps.sky]\n" + map +
           "\n[materials.chrome]\ntype = \"mirror\"\nreflection = " + reflection +
           "\n[objects.ball]\ntype = \"sphere\"\nmaterial = \"chrome\"\n";
  };
  const std::string envmap = "{ method = \"envmap\", map = \"sky\" }";
  // A lat-long map must be 2:1 (line 6: file = ...).
  EXPECT_EQ(error_at(scene("layout = \"latlong\"\nfile = \"" + dir + "/square.png\"", envmap),
                     "must be twice as wide as it is high")
                .line,
            6);
  EXPECT_EQ(error_at(scene("layout = \"cube\"\nfile = \"" + dir + "/square.png\"", envmap),
                     "a horizontal cross")
                .line,
            6);
  EXPECT_EQ(error_at(scene("layout = \"cube\"\nresolution = 0", envmap), "'resolution'").line, 6);
  EXPECT_EQ(error_at(scene("layout = \"dome\"", envmap), "one of").line, 5);
  EXPECT_EQ(error_at(scene("layout = \"cube\"", "{ method = \"envmap\", map = \"skye\" }"),
                     "did you mean 'sky'")
                .line,
            8);
  EXPECT_EQ(error_at(scene("layout = \"cube\"", "{ method = \"envmap\" }"), "'map'").line, 8);
  EXPECT_EQ(
      error_at(scene("layout = \"cube\"\nfile = \"missing.exr\"", envmap), "missing.exr").line, 6);
  // A capture's keys are still checked beside a file (line 7: resolution = 0).
  EXPECT_EQ(error_at(scene("layout = \"sphere\"\nfile = \"" + dir + "/square.png\"\nresolution = 0",
                           envmap),
                     "'resolution'")
                .line,
            7);
  // The background must be a file's map (line 5: [environment] map = ...).
  const std::string sky = "format = 1\n[envmaps.sky]\nlayout = \"cube\"\n[environment]\nmap = ";
  EXPECT_EQ(error_at(sky + "\"sky\"\n", "is captured from the scene").line, 5);
  EXPECT_EQ(error_at(sky + "\"skie\"\n", "did you mean 'sky'").line, 5);
  // A constant or a map, not both, not neither; a colour is a radiance (line 4: [environment]).
  const std::string constant = "format = 1\n[envmaps.sky]\nlayout = \"cube\"\n[environment]\n";
  EXPECT_EQ(error_at(constant + "map = \"sky\"\ncolor = [1, 1, 1]\n", "not both").line, 6);
  EXPECT_EQ(error_at(constant + "samples = 3\n", "needs 'map'").line, 4);
  EXPECT_EQ(error_at(constant + "color = [1, -1, 1]\n", "'color[1]'").line, 5);
}

// `[environment] color` is what rays that leave the scene see, in place of render.background:
// on camera rays that miss and, through a traced mirror, on its reflection.
TEST(EnvironmentCapture, AConstantEnvironmentIsTheBackground) {
  const std::string text =
      "format = 1\n[render]\nresolution = [16, 16]\nbackground = [0.9, 0.9, 0.9]\n"
      "[camera]\nposition = [0, 0, 3]\nfov = 30\n[environment]\ncolor = [0.25, 0.5, 0.75]\n"
      "[materials.chrome]\ntype = \"mirror\"\nreflectance = [0.5, 0.5, 0.5]\n"
      "[objects.ball]\ntype = \"sphere\"\nmaterial = \"chrome\"\nradius = 0.3\n";
  const Image film = render_scene(load_scene_from_string(text, "c.toml"), RenderOptions{}).film;
  EXPECT_FLOAT_EQ(film.at(0, 0, 1), 0.5f);          // a corner: the camera ray misses
  EXPECT_FLOAT_EQ(film.at(8, 8, 2), 0.5f * 0.75f);  // the ball's centre reflects it
}

}  // namespace
}  // namespace mapray
