// Mip level selection end to end: a plane at a known distance and angle under a known camera
// selects the analytically expected level, read from the film's lod channel.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "renderer/integrator/integrator.h"
#include "renderer/pipeline/render.h"
#include "renderer/pipeline/scene_loader.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

// An orthographic camera looks straight down at a plane whose 512x512 texture repeats every 8
// units (64 texels per unit, whatever the plane's size). The plane is tilted by `tilt` degrees
// about x.
SceneDesc tilted_plane(float tilt_deg, float view_height, const std::string& lod,
                       float plane_size = 8.0f) {
  const std::string texture = (test::source_dir() / "scenes/assets/checker_fine_512.png").string();
  std::string text = R"(
format = 1
[render]
resolution = [64, 64]
spp = 1
[camera]
type = "orthographic"
position = [0, 50, 0]
look_at = [0, 0, 0]
up = [0, 0, -1]
height = 1
[textures.checker]
type = "image"
file = "FILE"
filter = "trilinear"
[materials.board]
type = "diffuse"
albedo = "checker"
[lights.sun]
type = "directional"
direction = [0, -1, 0]
irradiance = 1
[objects.board]
type = "plane"
material = "board"
size = [8, 8]
)";
  text.replace(text.find("FILE"), 4, texture);
  // Values written with a stream: GCC 12 warns (-Wrestrict, falsely) on chains of string +.
  auto toml = [](auto... values) {
    std::ostringstream out;
    const char* separator = "";
    out << "[";
    ((out << separator << values, separator = ", "), ...);
    out << "]";
    return out.str();
  };
  std::ostringstream lod_name;
  lod_name << '"' << lod << '"';
  return load_scene_from_string(
      text, "lod.toml",
      {{"camera.height", std::to_string(view_height)},
       {"objects.board.transform.rotate", toml(tilt_deg, 0, 0)},
       {"render.lod", lod_name.str()},
       {"objects.board.size", toml(plane_size, plane_size)},
       {"textures.checker.uv_scale", toml(plane_size / 8.0f, plane_size / 8.0f)}});
}

float centre_level(const SceneDesc& scene) {
  RenderOptions options;
  options.progress = false;
  RenderResult result = render_scene(scene, options);
  EXPECT_GT(result.film.at(32, 32, kCoverage), 0.0f);
  for (int c : {kR, kG, kB}) EXPECT_TRUE(std::isfinite(result.film.at(32, 32, c)));
  return result.film.at(32, 32, kLod);
}

// One pixel spans height/64 world units across and height/64/cos(tilt) along the tilt, so the
// footprint's longest side covers 64 * height / 64 / cos(tilt) = height / cos(tilt) texels.
float expected_level(float tilt_deg, float view_height) {
  return std::log2(view_height / std::cos(glm::radians(tilt_deg)));
}

TEST(LodSelection, KnownDistanceAndAngleGiveTheAnalyticLevel) {
  for (const char* lod : {"differentials", "cones"}) {
    for (float tilt : {0.0f, 45.0f, 60.0f}) {
      for (float height : {2.0f, 8.0f}) {
        float expected = expected_level(tilt, height);
        EXPECT_NEAR(centre_level(tilted_plane(tilt, height, lod)), expected, 0.1f)
            << lod << ", tilt " << tilt << ", height " << height;
      }
    }
  }
}

// Each sample's footprint is its stratum: 16 spp (4x4 strata) is two levels finer than 1 spp.
TEST(LodSelection, FootprintsShrinkToTheSampleStratum) {
  for (const char* lod : {"differentials", "cones"}) {
    SceneDesc scene = tilted_plane(0.0f, 8.0f, lod);
    scene.render.spp = 16;
    EXPECT_NEAR(centre_level(scene), expected_level(0.0f, 8.0f) - 2.0f, 0.1f) << lod;
  }
}

// A perspective camera 10 units above the plane, 30° vertical field of view over 64 pixels:
// one pixel at the image centre spans 10 * 2 tan(15°) / 64 world units, 64 texels each.
TEST(LodSelection, PerspectiveCentrePixelGivesTheAnalyticLevel) {
  const float pixel = 10.0f * 2.0f * std::tan(glm::radians(15.0f)) / 64.0f;
  const float expected = std::log2(pixel * 64.0f);
  for (const char* lod : {"differentials", "cones"}) {
    SceneDesc scene = tilted_plane(0.0f, 1.0f, lod, 64.0f);
    scene.camera.type = CameraType::kPerspective;
    scene.camera.position = {0.0f, 10.0f, 0.0f};
    scene.camera.fov_deg = 30.0f;
    EXPECT_NEAR(centre_level(scene), expected, 0.1f) << lod;
  }
}

TEST(LodSelection, MagnificationIsLevelZeroAndFarAwayIsTheLastLevel) {
  // Half a texel per pixel: magnified.
  EXPECT_EQ(centre_level(tilted_plane(0.0f, 0.5f, "differentials")), 0.0f);
  // 4096 texels per pixel: past the 1x1 level (log2(512) = 9).
  EXPECT_NEAR(centre_level(tilted_plane(0.0f, 4096.0f, "differentials", 1e6f)), 9.0f, 1e-4f);
}

TEST(LodSelection, GrazingAnglesStayFinite) {
  for (float tilt : {85.0f, 89.0f, 89.9f}) {
    float level = centre_level(tilted_plane(tilt, 2.0f, "differentials", 1e5f));
    EXPECT_TRUE(std::isfinite(level)) << tilt;
    EXPECT_GE(level, 0.0f);
    EXPECT_LE(level, 9.0f);
  }
}

}  // namespace
}  // namespace mapray
