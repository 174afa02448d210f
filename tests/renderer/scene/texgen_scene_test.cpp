// Texgen and distance textures in scenes: eye-linear stripes stay on the screen when their
// object moves and object-linear ones go with it; a distance texture is an approximation whose
// reference point-samples it; what a texgen feeds counts as used.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "renderer/analysis/metrics.h"
#include "renderer/pipeline/approximations.h"
#include "renderer/pipeline/render.h"
#include "renderer/pipeline/scene_loader.h"
#include "renderer/textures/distance.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

// A square facing the camera under a light along the view, its stripes in `space`, moved
// sideways by `shift` in its own plane, the camera by `camera` along x.
Image stripes(const std::string& space, float shift, float camera = 0.0f) {
  const std::string c = std::to_string(camera);
  const std::string text =
      "format = 1\n[render]\nresolution = [40, 20]\nspp = 1\n[camera]\nposition = [" + c +
      ", 0, 4]\nlook_at = [" + c +
      ", 0, 0]\nfov = 30\n[textures.board]\ntype = \"checkerboard\"\nuv_scale = [1, 1]\nfilter = "
      "\"point\"\n[textures.lines]\ntype = \"texgen\"\ntexture = \"board\"\nspace = \"" +
      space +
      "\"\ns = [2.5, 0, 0, 0]\nt = [0, 0, 0, 0.25]\n[materials.m]\ntype = \"diffuse\"\n"
      "albedo = \"lines\"\n[lights.sun]\ntype = \"directional\"\ndirection = [0, 0, -1]\n"
      "[objects.square]\ntype = \"plane\"\nmaterial = \"m\"\nsize = [8, 8]\n"
      "transform = { translate = [" +
      std::to_string(shift) + ", 0, 0], rotate = [90, 0, 0] }\n";
  return render_scene(load_scene_from_string(text, "s.toml"), RenderOptions{}).film;
}

int differing_pixels(const Image& a, const Image& b) {
  int count = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) count += a.at(x, y, 0) != b.at(x, y, 0);
  return count;
}

TEST(TexgenScene, EyeLinearStaysOnTheScreenObjectLinearMovesWithTheObject) {
  // The square covers the whole frame at either place; 0.37 is not a whole number of stripes.
  EXPECT_EQ(differing_pixels(stripes("eye", 0.0f), stripes("eye", 0.37f)), 0);
  EXPECT_GT(differing_pixels(stripes("object", 0.0f), stripes("object", 0.37f)), 40 * 20 / 10);
  // The camera and the square moved together: both patterns go with the camera's frame and the
  // object's, so neither changes (world coordinates would).
  EXPECT_EQ(differing_pixels(stripes("eye", 0.0f), stripes("eye", 0.37f, 0.37f)), 0);
  EXPECT_EQ(differing_pixels(stripes("object", 0.0f), stripes("object", 0.37f, 0.37f)), 0);
}

TEST(TexgenScene, ADistanceTextureIsAnApproximationAndATexgensImageIsInUse) {
  const SceneDesc contours =
      load_scene((test::source_dir() / "scenes/texgen/terrain-contours.toml").string());
  const SceneDesc reference = to_reference(contours, std::nullopt, "textures.height");
  EXPECT_EQ(test::texture_as<DistanceTextureDesc>(contours, "height").filter,
            DistanceTexture::Filter::kBox);
  EXPECT_EQ(test::texture_as<DistanceTextureDesc>(reference, "height").filter,
            DistanceTexture::kReferenceFilter);
  const SceneDesc stripes_scene =
      load_scene((test::source_dir() / "scenes/texgen/eye-stripes.toml").string());
  bool image_in_use = false;
  for (const Approximation& a : approximations(stripes_scene))
    if (a.name == "textures.stripes") image_in_use = a.in_use;
  EXPECT_TRUE(image_in_use);
}

// Far away the box filter fades the contour lines that point samples alias: against 64
// point samples a pixel, one box-filtered sample errs less than one point sample.
TEST(TexgenScene, BoxFilteredContoursAliasLessThanPointSamples) {
  const std::string scene = (test::source_dir() / "scenes/texgen/terrain-contours.toml").string();
  auto render = [&](const char* filter, int spp) {
    return render_scene(load_scene(scene, {{"render.resolution", "[240, 135]"},
                                           {"render.spp", std::to_string(spp)},
                                           {"textures.height.filter", filter}}),
                        RenderOptions{})
        .film;
  };
  const Image reference = render("\"point\"", 64);
  const double box = compare_images(render("\"box\"", 1), reference).rmse;
  const double point = compare_images(render("\"point\"", 1), reference).rmse;
  EXPECT_LT(box, 0.7 * point) << box << " against " << point;
}

// Rings of distance from a ball's surface are the rings of distance from its centre, less its
// radius (a multiple of the interval, so the same lines): the two frames agree to the
// tessellation of the ball.
TEST(TexgenScene, DistanceFromAnObjectIsFromItsSurface) {
  const std::string scene = (test::source_dir() / "scenes/texgen/distance-sphere.toml").string();
  auto render = [&](const std::string& from, const std::string& range,
                    const std::string& tessellation = "0") {
    return render_scene(load_scene(scene, {{"render.resolution", "[120, 68]"},
                                           {"objects.ball.radius", "0.5"},
                                           {"objects.ball.tessellation", tessellation},
                                           {"textures.rings",
                                            "{ type = \"distance\", " + from + ", range = " +
                                                range + ", interval = 0.25, line_width = 0.03 }"}}),
                        RenderOptions{})
        .film;
  };
  const Image centre = render("point = [0.0, 0.6, 0.0]", "[0.5, 8.5]");
  auto rmse = [&](const Image& image) {
    double sum = 0.0;
    for (int y = 0; y < centre.height(); ++y)
      for (int x = 0; x < centre.width(); ++x)
        sum += std::pow(centre.at(x, y, 0) - image.at(x, y, 0), 2);
    return std::sqrt(sum / (120 * 68));
  };
  // The analytic ball's own surface, and an icosphere's 5 120 facets (the mesh query).
  EXPECT_LT(rmse(render("object = \"ball\"", "[0.0, 8.0]")), 0.003);
  EXPECT_LT(rmse(render("object = \"ball\"", "[0.0, 8.0]", "4")), 0.01);
  const double facets = rmse(render("object = \"ball\"", "[0.0, 8.0]", "4"));
  // A centre 5 cm off moves the rings by up to 5 cm: far more than the facets do.
  const double off = rmse(render("point = [0.05, 0.6, 0.0]", "[0.5, 8.5]"));
  EXPECT_GT(off, 4.0 * facets) << off << " against " << facets;
}

}  // namespace
}  // namespace mapray
