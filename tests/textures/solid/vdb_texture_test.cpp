// `type = "vdb"`: a file's float grid as a texture, read in its object's space and counted
// where it reads the background; a missing grid, a grid of another type and a missing file
// are scene errors at the key that names them.
#include <gtest/gtest.h>

#include <string>

#include "renderer/core/errors.h"
#include "renderer/pipeline/build.h"
#include "renderer/pipeline/render.h"
#include "renderer/pipeline/scene_loader.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

std::string ball_scene(const std::string& file, const std::string& grid, float radius) {
  return "format = 1\n[render]\nresolution = [24, 24]\n[camera]\nposition = [0, 0, 3]\n"
         "[textures.d]\ntype = \"vdb\"\nfile = \"" +
         file + "\"\ngrid = \"" + grid +
         "\"\n[materials.m]\ntype = \"diffuse\"\nalbedo = \"d\"\n[objects.ball]\n"
         "type = \"sphere\"\nmaterial = \"m\"\nradius = " +
         std::to_string(radius) + "\n";
}

const std::string kAsset = (test::source_dir() / "scenes/assets/smoke_ball.vdb").string();

// Inside the stored ball (radius 1, less the diagonal of a trilinear lookup's eight voxels,
// sqrt(3) / 16) no lookup reads a voxel that is not stored; a sphere larger than the ball
// does, and the figures say how often.
TEST(VdbTexture, CountsLookupsOutsideTheGrid) {
  const RenderResult inside =
      render_scene(load_scene_from_string(ball_scene(kAsset, "density", 0.85f), "a.toml"),
                   test::quiet());
  const Figures& figures = inside.figures.at("textures.d");
  ASSERT_TRUE(figures.grid);
  EXPECT_EQ(figures.grid->outside_fraction, 0.0);
  EXPECT_EQ(figures.grid->active_voxels, 17077u);
  const RenderResult outside =
      render_scene(load_scene_from_string(ball_scene(kAsset, "density", 1.3f), "b.toml"),
                   test::quiet());
  EXPECT_EQ(outside.figures.at("textures.d").grid->outside_fraction, 1.0);
}

// The error's position: line and column of the key that names what is wrong.
TEST(VdbTexture, RefusesWhatItCannotRead) {
  EXPECT_EQ(test::scene_error(ball_scene(kAsset, "mask", 0.9f)).loc().line, 9);  // grid = ...
  EXPECT_EQ(test::scene_error(ball_scene(kAsset, "smoke", 0.9f)).loc().line, 9);
  EXPECT_NE(std::string(test::scene_error(ball_scene(kAsset, "smoke", 0.9f)).what())
                .find("(its grids: 'density', 'mask', 'velocity')"),
            std::string::npos);
  // file = ...
  EXPECT_EQ(test::scene_error(ball_scene(kAsset + ".missing", "density", 0.9f)).loc().line, 8);
}

}  // namespace
}  // namespace mapray
