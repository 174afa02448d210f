// Closed-form checks of the renderer and its determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include <glm/gtc/constants.hpp>

#include "renderer/integrator/frame.h"
#include "renderer/integrator/integrator.h"
#include "renderer/pipeline/build.h"
#include "renderer/pipeline/render.h"
#include "renderer/pipeline/scene_loader.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

// A 4x4 plane at y = 0 seen from straight above by an orthographic camera, 64x64 pixels,
// lit by a point light at height 2.
constexpr char kLambertScene[] = R"(
format = 1
[render]
resolution = [64, 64]
spp = 16
[camera]
type = "orthographic"
position = [0, 5, 0]
look_at = [0, 0, 0]
up = [0, 0, -1]
height = 4
[materials.grey]
type = "diffuse"
albedo = [0.5, 0.5, 0.5]
[lights.key]
type = "point"
position = [0, 2, 0]
intensity = 10
[objects.floor]
type = "plane"
material = "grey"
size = [4, 4]
)";

// L = albedo/pi * I * cos(theta) / r^2, with cos(theta) = h / r.
TEST(RenderClosedForm, LambertianPlaneUnderPointLight) {
  SceneDesc scene = load_scene_from_string(kLambertScene, "lambert.toml");
  RenderResult result = render_scene(scene, test::quiet());
  const Image& film = result.film;
  const float pixel = 4.0f / 64.0f;
  double worst = 0.0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      // Pixel centre in world space: image right = +x, image down = +z.
      float wx = -2.0f + (x + 0.5f) * pixel, wz = -2.0f + (y + 0.5f) * pixel;
      float r2 = wx * wx + wz * wz + 4.0f;
      float expected = 0.5f / glm::pi<float>() * 10.0f * (2.0f / std::sqrt(r2)) / r2;
      // Tolerance: 16 jittered samples over a pixel where the relative gradient is at most
      // ~0.75 per unit: the sample mean's relative error is below 0.5%; 1% is a safe bound.
      double error = std::abs(film.at(x, y, kR) - expected) / expected;
      worst = std::max(worst, error);
      EXPECT_EQ(film.at(x, y, kCoverage), 1.0f);    // every sample hits the floor
      EXPECT_EQ(film.at(x, y, kFirstLight), 1.0f);  // and sees the light
    }
  }
  EXPECT_LT(worst, 0.01);
  EXPECT_EQ(result.shadow_rays, 64u * 64u * 16u);
}

// A sphere of radius R centred at height c under a point light at height H casts a disk of
// radius H tan(asin(R / (H - c))) on the plane y = 0.
TEST(RenderClosedForm, SphereShadowHasAnalyticArea) {
  const float R = 0.5f, c = 1.0f, H = 2.0f, extent = 6.0f;
  const int res = 256;
  SceneDesc scene = load_scene_from_string(R"(
format = 1
[render]
resolution = [256, 256]
spp = 1
[camera]
type = "orthographic"
position = [0, 10, 0]
look_at = [0, 0, 0]
up = [0, 0, -1]
height = 6
[materials.grey]
type = "diffuse"
albedo = [0.5, 0.5, 0.5]
[lights.key]
type = "point"
position = [0, 2, 0]
intensity = 10
[objects.floor]
type = "plane"
material = "grey"
size = [6, 6]
[objects.ball]
type = "sphere"
material = "grey"
radius = 0.5
transform = { translate = [0, 1, 0] }
)",
                                           "shadow.toml");
  RenderResult result = render_scene(scene, test::quiet());
  const Image& film = result.film;
  const float pixel = extent / res;
  int in_shadow = 0;
  for (int y = 0; y < res; ++y) {
    for (int x = 0; x < res; ++x) {
      bool on_sphere = film.at(x, y, kDepth) < 9.5f;  // the floor is at depth 10
      bool shadowed_floor = !on_sphere && film.at(x, y, kFirstLight) < 0.5f;
      // The sphere's silhouette lies inside the shadow disk, which it hides from the camera.
      if (on_sphere || shadowed_floor) ++in_shadow;
    }
  }
  float shadow_radius = H * std::tan(std::asin(R / (H - c)));
  float expected = glm::pi<float>() * shadow_radius * shadow_radius;
  float measured = in_shadow * pixel * pixel;
  float rim = 2.0f * glm::pi<float>() * shadow_radius * pixel;  // one pixel around the edge
  EXPECT_NEAR(measured, expected, rim) << "expected " << expected << ", measured " << measured;
}

// The showcase holds every feature whose evaluation could depend on the thread: a rect light
// (stratified shadow rays), image textures (ray differentials), a mirror (reflection rays)
// and a glTF mesh. A sample's stream is a function of (pixel, sample, seed) only, so one and
// two threads must write the same bits.
TEST(RenderDeterminism, OneAndTwoThreadsAreBitIdentical) {
  SceneDesc scene = load_scene((test::source_dir() / "scenes" / "showcase.toml").string(),
                               {{"render.resolution", "[64, 40]"}, {"render.spp", "2"}});
  ASSERT_EQ(scene.render.width, 64);
  ASSERT_EQ(scene.render.height, 40);
  RenderResult one = render_scene(scene, test::quiet(1));
  RenderResult two = render_scene(scene, test::quiet(2));
  // The features are really exercised: mirror bounces and a rect light's many shadow rays.
  EXPECT_GT(one.reflection_rays, 0u);
  EXPECT_GT(one.shadow_rays, one.camera_rays);
  EXPECT_EQ(one.camera_rays, two.camera_rays);
  EXPECT_EQ(one.shadow_rays, two.shadow_rays);
  EXPECT_EQ(one.reflection_rays, two.reflection_rays);
  ASSERT_EQ(one.film.data().size(), two.film.data().size());
  EXPECT_EQ(0, std::memcmp(one.film.data().data(), two.film.data().data(),
                           one.film.data().size() * sizeof(float)));
}

// A frame that times its stages (bench --stages) writes the same bits as one that does not,
// and its stages lie within the tiles' total: every stage the showcase runs took time.
TEST(RenderStages, TimingChangesNoPixelAndStagesSumWithinTheTotal) {
  SceneDesc desc = load_scene((test::source_dir() / "scenes" / "showcase.toml").string(),
                              {{"render.resolution", "[48, 32]"}, {"render.spp", "2"}});
  const auto scene = build_scene(desc, 2);
  const FrameOutput plain = render_frame(*scene, test::quiet(2));
  RenderOptions timed_options = test::quiet(2);
  timed_options.time_stages = true;
  const FrameOutput timed = render_frame(*scene, timed_options);
  ASSERT_EQ(plain.film.data().size(), timed.film.data().size());
  EXPECT_EQ(0, std::memcmp(plain.film.data().data(), timed.film.data().data(),
                           plain.film.data().size() * sizeof(float)));
  for (uint64_t cycles : plain.counts.stages.stage) EXPECT_EQ(cycles, 0u);
  EXPECT_EQ(plain.counts.stages.total, 0u);
  const StageCycles& stages = timed.counts.stages;
  uint64_t staged = 0;
  for (int s = 0; s < kStageCount; ++s) {
    // The showcase has a visible rect light, a background, mirrors and lights: every stage runs.
    EXPECT_GT(stages.stage[s], 0u) << kStageNames[s];
    staged += stages.stage[s];
  }
  EXPECT_LE(staged, stages.total);
}

// A colour-only film (what a PNG render asks for) holds R, G and B, the full film's bits: the
// channels it does not compute change nothing of the colour. The showcase has mirrors, textures,
// a rect light and an environment map.
TEST(RenderColourOnly, HoldsTheFullFilmsColourBitForBit) {
  SceneDesc desc = load_scene((test::source_dir() / "scenes" / "showcase.toml").string(),
                              {{"render.resolution", "[48, 32]"}, {"render.spp", "3"}});
  const auto scene = build_scene(desc, 2);
  const FrameOutput full = render_frame(*scene, test::quiet(2));
  RenderOptions colour_options = test::quiet(2);
  colour_options.colour_only = true;
  const FrameOutput colour = render_frame(*scene, colour_options);
  ASSERT_EQ(colour.film.channel_names(), (std::vector<std::string>{"R", "G", "B"}));
  ASSERT_GT(full.film.channels(), 3);
  for (int y = 0; y < full.film.height(); ++y) {
    for (int x = 0; x < full.film.width(); ++x) {
      ASSERT_EQ(0, std::memcmp(full.film.pixel(x, y), colour.film.pixel(x, y), 3 * sizeof(float)))
          << x << ", " << y;
    }
  }
  RenderOptions part = colour_options;
  part.unit.tiles = 2;
  EXPECT_THROW(render_frame(*scene, part), RuntimeFailure);
}

// The ray log holds every ray the frame traced, each in the batch it was traced in: camera and
// mirror rays as intersect batches (at most a wave's 256), shadow rays as occlusion batches,
// their counts the frame's own; replayed through Embree the intersect batches hit what the
// render's packets hit.
TEST(RenderRayLog, HoldsTheFramesRaysInTheirBatches) {
  SceneDesc desc = load_scene((test::source_dir() / "scenes" / "showcase.toml").string(),
                              {{"render.resolution", "[48, 32]"}, {"render.spp", "2"}});
  const auto scene = build_scene(desc, 2);
  RayLog log;
  const FrameOutput frame = render_frame(*scene, test::quiet(2), &log);
  uint64_t traced = 0, occlusion = 0;
  for (const RayLog::Batch& b : log.batches) {
    EXPECT_GT(b.count, 0u);
    if (!b.occlusion) {
      EXPECT_LE(b.count, 256u);
    }
    traced += b.count;
    if (b.occlusion) occlusion += b.count;
  }
  EXPECT_EQ(traced, log.rays.size());
  EXPECT_EQ(traced, frame.counts.camera + frame.counts.shadow + frame.counts.reflection);
  EXPECT_EQ(occlusion, frame.counts.shadow);
  EXPECT_GT(frame.counts.reflection, 0u);
  // A batch traced again as packets and one ray at a time finds the same surfaces.
  size_t compared = 0, same = 0;
  for (const RayLog::Batch& b : log.batches) {
    if (b.occlusion) continue;
    std::vector<HitRecord> hits(b.count);
    scene->scene->intersect_batch(log.batch_rays(b), hits);
    for (size_t i = 0; i < b.count; ++i) {
      HitRecord single;
      const bool found = scene->scene->intersect(log.batch_rays(b)[i], single);
      ++compared;
      same += found == (hits[i].geom_id != RTC_INVALID_GEOMETRY_ID) &&
              (!found || (single.geom_id == hits[i].geom_id &&
                          std::abs(single.t - hits[i].t) <= 1e-5f * std::max(1.0f, single.t)));
    }
  }
  EXPECT_EQ(same, compared);
}

// A mirror tilted 45 degrees turns the camera's rays down onto a floor lit at 45 degrees by a
// directional light parallel to the mirror (so the mirror casts no shadow on it).
TEST(RenderMirror, ReflectionSeesTheLitFloor) {
  SceneDesc scene = load_scene_from_string(R"(
format = 1
[render]
resolution = [32, 32]
spp = 4
max_depth = 2
[camera]
type = "orthographic"
position = [0, 0.5, 5]
look_at = [0, 0.5, 0]
height = 0.5
[materials.grey]
type = "diffuse"
albedo = [0.5, 0.5, 0.5]
[materials.glass]
type = "mirror"
reflectance = [0.5, 0.5, 0.5]
[lights.sun]
type = "directional"
direction = [0, -1, -1]
irradiance = 4.44288294
[objects.floor]
type = "plane"
material = "grey"
size = [20, 20]
[objects.mirror]
type = "plane"
material = "glass"
size = [4, 4]
transform = { translate = [0, 0.5, 0], rotate = [-45, 0, 0] }
)",
                                           "mirror.toml");
  RenderResult result = render_scene(scene, test::quiet());
  // Floor radiance = albedo/pi * E * cos(45) = 0.5; seen through a mirror of reflectance 0.5: 0.25.
  EXPECT_NEAR(result.film.at(16, 16, kR), 0.25f, 1e-4f);
  EXPECT_EQ(result.film.at(16, 16, kCoverage), 0.0f);  // mirror pixels shade no direct light
  EXPECT_GT(result.reflection_rays, 0u);
}

}  // namespace
}  // namespace mapray
