// Procedural solid textures: object-space lookups follow their object (the same marble on a
// sphere turned with its camera and light renders the same image; world-space marble does
// not), the footprint fades stripes and octaves to their mean, and the ramp colours values.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "renderer/analysis/metrics.h"
#include "renderer/core/errors.h"
#include "renderer/pipeline/build.h"
#include "renderer/pipeline/render.h"
#include "renderer/pipeline/scene_loader.h"
#include "tests/test_util.h"
#include "textures/solid/procedural_solid.h"

namespace mapray {
namespace {

using Solid = ProceduralSolidTexture;

// A marble sphere, its camera and its light all turned by `degrees` about y.
std::string turned_marble(float degrees, const std::string& space) {
  const float a = glm::radians(degrees);
  auto turned = [&](float x, float y, float z) {
    return "[" + std::to_string(x * std::cos(a) + z * std::sin(a)) + ", " + std::to_string(y) +
           ", " + std::to_string(-x * std::sin(a) + z * std::cos(a)) + "]";
  };
  return R"(format = 1
[render]
resolution = [64, 64]
spp = 4
[camera]
position = )" +
         turned(0.0f, 0.5f, 3.0f) +
         R"(
look_at = [0, 0, 0]
fov = 40
[textures.marble]
type = "marble"
space = ")" +
         space +
         R"("
bands = 3
transform = { scale = 0.5 }
colors = [[0.9, 0.9, 0.85], [0.3, 0.3, 0.35]]
[materials.stone]
type = "diffuse"
albedo = "marble"
[lights.key]
type = "point"
position = )" +
         turned(2.0f, 3.0f, 2.0f) +
         R"(
intensity = 20
[objects.ball]
type = "sphere"
material = "stone"
transform = { rotate = [0, )" +
         std::to_string(degrees) + R"(, 0] }
)";
}

double turned_rmse(const std::string& space) {
  const RenderResult before =
      render_scene(load_scene_from_string(turned_marble(0.0f, space), "a.toml"), test::quiet());
  const RenderResult after =
      render_scene(load_scene_from_string(turned_marble(70.0f, space), "b.toml"), test::quiet());
  return compare_images(after.film, before.film).rmse;
}

// Measured: RMSE 3e-7 in object space (float rounding of the turned rays and points), 0.059
// in world space (the stripes stay where the world has them while the sphere turns).
TEST(ProceduralSolid, ObjectSpaceTextureTurnsWithItsObject) {
  const double object = turned_rmse("object"), world = turned_rmse("world");
  EXPECT_LT(object, 1e-4);
  EXPECT_GT(world, 10.0 * object + 1e-2);
}

// Baked around the sphere, the marble reads its grid everywhere the frame looks (no lookup
// outside the band), and close to the exact function on the same samples.
TEST(ProceduralSolid, BakedTextureCoversTheSurfacesThatUseIt) {
  std::string baked = turned_marble(30.0f, "object");
  baked.replace(baked.find("colors ="), 0, "bake = { voxel_size = 0.02 }\n");
  const RenderResult grid = render_scene(load_scene_from_string(baked, "b.toml"), test::quiet());
  const RenderResult exact =
      render_scene(load_scene_from_string(turned_marble(30.0f, "object"), "e.toml"), test::quiet());
  const Figures& figures = grid.figures.at("textures.marble");
  ASSERT_TRUE(figures.grid);
  EXPECT_EQ(figures.grid->outside_fraction, 0.0);
  EXPECT_GT(figures.grid->active_voxels, 1000u);
  EXPECT_GT(figures.memory_bytes, 0u);
  EXPECT_GT(figures.grid->lookups_per_s, 0.0);
  EXPECT_GT(compare_images(grid.film, exact.film).psnr_db, 35.0);
}

// voxel_size = "auto" is the pixel footprint where the camera sees the surface finest: twice
// the resolution, half the voxel. An explicit voxel size too fine for the memory cap is refused
// before anything is allocated.
TEST(ProceduralSolid, AutoVoxelSizeFollowsThePixelsAndTheCapIsKept) {
  auto voxel = [](const std::string& resolution) {
    std::string scene = turned_marble(0.0f, "object");
    scene.replace(scene.find("colors ="), 0, "bake = { voxel_size = \"auto\" }\n");
    scene.replace(scene.find("resolution = [64, 64]"), 21, "resolution = " + resolution);
    const auto built = build_scene(load_scene_from_string(scene, "a.toml"), 1);
    return built->figures.at("textures.marble").grid->voxel_size;
  };
  const double coarse = voxel("[64, 64]"), fine = voxel("[128, 128]");
  EXPECT_GT(coarse, 0.0);
  EXPECT_NEAR(fine / coarse, 0.5, 0.03);
  std::string tiny = turned_marble(0.0f, "object");
  tiny.replace(tiny.find("colors ="), 0, "bake = { voxel_size = 1e-5 }\n");
  const std::string too_fine = test::scene_error(tiny, "t.toml").what();
  EXPECT_NE(too_fine.find("GiB"), std::string::npos) << too_fine;
  EXPECT_NE(too_fine.find("raise 'voxel_size'"), std::string::npos) << too_fine;
  // Far from the texture's origin, voxel indices would pass int32: refused before the samples
  // are made.
  std::string far = turned_marble(0.0f, "object");
  far.replace(far.find("colors ="), 0, "bake = { voxel_size = 1e-3 }\n");
  far.replace(far.find("transform = { scale = 0.5 }"), 27,
              "transform = { translate = [1e6, 0, 0] }");
  const std::string too_far = test::scene_error(far, "f.toml").what();
  EXPECT_NE(too_far.find("than a grid can address"), std::string::npos) << too_far;
}

TEST(ProceduralSolid, FootprintFadesToTheMean) {
  Solid::Params params;
  params.pattern = Solid::Pattern::kMarble;
  params.bands = 4.0f;
  const Solid clamp(params, Solid::Filter::kClamp), point(params, Solid::Filter::kPoint);
  TextureQuery query;
  query.p_object = {0.3f, 0.2f, 0.1f};
  query.dp_object_dx = {0.5f, 0.0f, 0.0f};  // twice a stripe's period (0.25)
  EXPECT_FLOAT_EQ(clamp.eval_scalar(query), 0.5f);
  const float exact = point.eval_scalar(query);
  EXPECT_FLOAT_EQ(exact, point.value_at(query.p_object, 0.0f));
  query.dp_object_dx = glm::vec3(0.0f);  // no footprint: the exact value
  EXPECT_FLOAT_EQ(clamp.eval_scalar(query), exact);
  EXPECT_TRUE(clamp.uses_footprint());
  EXPECT_FALSE(point.uses_footprint());
  EXPECT_TRUE(point.uses_object_point());

  // The texture's own transform: scaled up 2x, the pattern at p is the unscaled one's at p/2.
  Solid::Params scaled = params;
  scaled.placement.texture_from_space = glm::mat4(glm::mat3(0.5f));
  const Solid big(scaled, Solid::Filter::kPoint);
  EXPECT_FLOAT_EQ(big.eval_scalar(query), point.value_at(0.5f * query.p_object, 0.0f));
}

TEST(ProceduralSolid, RampColoursTheValue) {
  Solid::Params params;
  params.colors = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const Solid ramp(params, Solid::Filter::kPoint);
  EXPECT_EQ(ramp.color(0.0f), glm::vec3(1, 0, 0));
  EXPECT_EQ(ramp.color(0.5f), glm::vec3(0, 1, 0));
  EXPECT_EQ(ramp.color(1.0f), glm::vec3(0, 0, 1));
  EXPECT_EQ(ramp.color(0.25f), glm::vec3(0.5f, 0.5f, 0.0f));
  EXPECT_EQ(Solid(Solid::Params{}, Solid::Filter::kPoint).color(0.3f), glm::vec3(0.3f));
}

}  // namespace
}  // namespace mapray
