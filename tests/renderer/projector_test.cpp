// The slide projector: its texture matrix's orientation, the closed form of a wall facing it,
// no light behind it unless it has no depth test (then back projection, counted), and its
// scene errors.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "renderer/analysis/metrics.h"
#include "renderer/core/errors.h"
#include "renderer/lights/projector_light.h"
#include "renderer/pipeline/approximations.h"
#include "renderer/pipeline/render.h"
#include "renderer/pipeline/scene_loader.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

// An image of w x h linear texels, colour(x, y) each, read with `filter` and clamped.
template <typename Colour>
std::shared_ptr<const ImageTexture> slide(int w, int h, TextureFilter filter, Colour colour) {
  Image image(w, h, {"R", "G", "B"});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = colour(x, y)[c];
  ImageSampling sampling;
  sampling.filter = filter;
  sampling.wrap = WrapMode::kClamp;
  return std::make_shared<ImageTexture>(image, sampling);
}

// 4 x 2 texels: red on the left half, green on the right, the top row brighter.
std::shared_ptr<const ImageTexture> two_colour_slide() {
  return slide(4, 2, TextureFilter::kBilinear, [](int x, int y) {
    return (x < 2 ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)) * (y == 0 ? 1.0f : 0.5f);
  });
}

// Along -z from the origin, 40 degrees high and 2:1, so 2 tan(20) x tan(20) at unit distance.
ProjectorLight projector(bool back_projection,
                         std::shared_ptr<const ImageTexture> image = two_colour_slide()) {
  return ProjectorLight("slide", glm::vec3(0.0f), {0, 0, -1}, {0, 1, 0}, 40.0f, std::move(image),
                        glm::vec3(10.0f), back_projection);
}

TEST(ProjectorLight, MapsWorldPointsOntoItsImage) {
  const ProjectorLight light = projector(false);
  glm::vec2 st;
  float q = 0.0f;
  ASSERT_TRUE(light.project({0, 0, -2}, st, q));
  EXPECT_NEAR(st.x, 0.5f, 1e-6f);
  EXPECT_NEAR(st.y, 0.5f, 1e-6f);
  EXPECT_FLOAT_EQ(q, 2.0f);
  const float half_height = 2.0f * std::tan(glm::radians(20.0f));  // at distance 2
  ASSERT_TRUE(light.project({0.5f * 2.0f * half_height, 0.5f * half_height, -2}, st, q));
  EXPECT_NEAR(st.x, 0.75f, 1e-5f);                                   // right: the image's right
  EXPECT_NEAR(st.y, 0.25f, 1e-5f);                                   // up: towards row 0
  EXPECT_FALSE(light.project({0, 1.01f * half_height, -2}, st, q));  // above the image
  // The intensity is the image's colour there times `intensity`, over the distance squared.
  const LightAnswer right =
      light.sample_one({0.5f * 2.0f * half_height, 0.5f * half_height, -2}, 0, glm::vec2(0.5f));
  ASSERT_TRUE(right.reached);
  const float dist2 = 4.0f + std::pow(half_height, 2.0f) * 1.25f;
  EXPECT_NEAR(right.weight.g, 10.0f / dist2, 1e-4f);  // the top right texel is green, 1
  EXPECT_EQ(right.weight.r, 0.0f);
}

// Behind the projector (q < 0) nothing is lit; without a depth test the bare texture matrix
// projects the image there too, turned half a turn, and the light counts those points.
TEST(ProjectorLight, LightsBehindItselfOnlyWithoutADepthTest) {
  const glm::vec3 behind(0.2f, 0.1f, 2.0f);  // up and right of the axis, behind
  EXPECT_FALSE(projector(false).sample_one(behind, 0, glm::vec2(0.5f)).reached);
  const ProjectorLight naive = projector(true);
  glm::vec2 st;
  float q = 0.0f;
  ASSERT_TRUE(naive.project(behind, st, q));
  EXPECT_LT(q, 0.0f);
  EXPECT_LT(st.x, 0.5f);  // right of the axis lands on the image's left: turned
  EXPECT_GT(st.y, 0.5f);
  EXPECT_TRUE(naive.sample_one(behind, 0, glm::vec2(0.5f)).reached);
  naive.sample_one({0, 0, -2}, 0, glm::vec2(0.5f));
  EXPECT_EQ(naive.lit_points(), 2u);
  EXPECT_EQ(naive.behind_points(), 1u);
}

// The footprint's image as the projector sees it is the Jacobian of (s, t) applied to the
// footprint: a 256 x 128 checker of single texels (mean 1/2) reads black or white through
// bilinear taps on texel centres, and its mean through trilinear where the footprint spans 16
// texels; the Jacobian is what the finite difference of project() says.
TEST(ProjectorLight, FiltersItsImageOverTheFootprintItSees) {
  auto checker = [](int x, int y) { return glm::vec3(float((x + y) % 2)); };
  const ProjectorLight bilinear =
      projector(false, slide(256, 128, TextureFilter::kBilinear, checker));
  const ProjectorLight trilinear =
      projector(false, slide(256, 128, TextureFilter::kTrilinear, checker));
  EXPECT_FALSE(bilinear.uses_footprint());
  EXPECT_TRUE(trilinear.uses_footprint());
  // At distance q the image is 2 q tan_x = 4 q tan(20) wide over 256 texels, square ones. The
  // axis meets the corner of texels 127..128 and rows 63..64: p is the centre of the white
  // texel (129, 64).
  const float q = 2.0f, texel = 4.0f * q * std::tan(glm::radians(20.0f)) / 256.0f;
  const glm::vec3 p(1.5f * texel, -0.5f * texel, -q);
  const LightFootprint wide{{glm::vec3(16.0f * texel, 0, 0), glm::vec3(0, 16.0f * texel, 0)}};
  auto grey = [&](const ProjectorLight& light, const LightFootprint* footprint) {
    const LightQuery query{p, 0, glm::vec2(0.5f)};
    LightAnswer answer;
    if (footprint)
      light.sample_with_footprints({&query, 1}, {footprint, 1}, {&answer, 1});
    else
      light.sample({&query, 1}, {&answer, 1});
    EXPECT_TRUE(answer.reached || footprint == nullptr);
    return answer.reached ? answer.weight.g * glm::dot(p, p) / 10.0f : 0.0f;
  };
  const float point = grey(trilinear, nullptr);
  EXPECT_NEAR(point, 1.0f, 1e-4f);                   // level 0 at a texel centre
  EXPECT_NEAR(grey(bilinear, &wide), point, 1e-5f);  // bilinear ignores the footprint
  EXPECT_NEAR(grey(trilinear, &wide), 0.5f, 1e-3f);
  // The Jacobian against project()'s finite difference, off the axis, in front and behind.
  const ProjectorLight naive = projector(true);
  for (const glm::vec3& at : {glm::vec3(0.3f, -0.2f, -2.0f), glm::vec3(0.2f, 0.1f, 3.0f)}) {
    const glm::vec3 dp(0.011f, -0.007f, 0.013f);
    glm::vec2 st, st0, st1;
    float q, q0, q1;
    ASSERT_TRUE(naive.project(at, st, q));
    ASSERT_TRUE(naive.project(at - 0.05f * dp, st0, q0));  // central: second-order exact
    ASSERT_TRUE(naive.project(at + 0.05f * dp, st1, q1));
    const glm::vec2 expected = (st1 - st0) / 0.1f, got = naive.image_differential(at, q, dp);
    EXPECT_NEAR(got.x, expected.x, 1e-3f * glm::length(expected) + 1e-5f);
    EXPECT_NEAR(got.y, expected.y, 1e-3f * glm::length(expected) + 1e-5f);
  }
}

std::string wall_scene(const std::string& image, const std::string& method) {
  return "format = 1\n[render]\nresolution = [9, 9]\nspp = 1\n[camera]\nposition = [0, 0, 0.5]\n"
         "look_at = [0, 0, -3]\nfov = 10\n[materials.white]\ntype = \"diffuse\"\n"
         "albedo = [0.5, 0.5, 0.5]\n[lights.slide]\ntype = \"projector\"\nposition = [0, 0, 2]\n"
         "look_at = [0, 0, -3]\nfov = 30\nimage = \"" +
         image + "\"\nintensity = 20\nshadow = { method = \"" + method +
         "\" }\n[objects.wall]\ntype = \"plane\"\nmaterial = \"white\"\nsize = [20, 20]\n"
         "transform = { translate = [0, 0, -3], rotate = [90, 0, 0] }\n"
         "[objects.back]\ntype = \"plane\"\nmaterial = \"white\"\nsize = [20, 20]\n"
         "transform = { translate = [0, 0, 6], rotate = [-90, 0, 0] }\n";
}

// A white slide on a wall 5 m away facing it: L = albedo / pi * I / d^2 at the image's
// centre, which the camera sees head on. Turned to the wall 4 m behind the projector, the
// camera sees it dark with a depth test, and without one lit by the same law (back
// projection), every point the frame lit lying behind the projector.
TEST(ProjectorLight, LightsAWallFacingItByTheClosedForm) {
  const std::string dir = test::temp_dir("projector").string();
  write_png_rgb8(dir + "/white.png", 8, 8, std::vector<unsigned char>(8 * 8 * 3, 255));
  const std::string image = dir + "/white.png";
  auto render = [&](const std::string& method, bool behind) {
    std::string text = wall_scene(image, method);
    if (behind) {
      text.replace(text.find("position = [0, 0, 0.5]"), 22, "position = [0, 0, 3.0]");
      text.replace(text.find("look_at = [0, 0, -3]"), 20, "look_at = [0, 0, 6.0]");
    }
    return render_scene(load_scene_from_string(text, "w.toml"), RenderOptions{});
  };
  const RenderResult ray = render("ray", false), none = render("none", false);
  const float front = 0.5f / 3.14159265f * 20.0f / 25.0f;
  EXPECT_NEAR(ray.film.at(4, 4, 0), front, 1e-3f * front);
  EXPECT_NEAR(none.film.at(4, 4, 0), front, 1e-3f * front);
  EXPECT_EQ(ray.figures.at(light_shadow_name("slide")).projector->behind_fraction, 0.0);
  const RenderResult ray_behind = render("ray", true), none_behind = render("none", true);
  EXPECT_EQ(ray_behind.film.at(4, 4, 0), 0.0f);
  const float back = 0.5f / 3.14159265f * 20.0f / 16.0f;
  EXPECT_NEAR(none_behind.film.at(4, 4, 0), back, 1e-3f * back);
  const ProjectorFigures& figures = *none_behind.figures.at(light_shadow_name("slide")).projector;
  EXPECT_GT(figures.lit_points, 0u);
  EXPECT_EQ(figures.behind_fraction, 1.0);
}

// A spot light simulated as a projector whose slide is its falloff (tools/make_assets.py), read
// bilinearly at each point as the spot is evaluated (a footprint filter would average it over
// the pixel, which the 1-sample spot does not): on every pixel within the slide's 8-bit
// quantisation of the analytic spot. Near the top of the
// range one sRGB step (1/255) is 0.9% of the linear value (d linear / d sRGB = 2.4 / 1.055 at
// 1), and a rounded value is within half a step, so no pixel errs by more than 1.5% of the
// brightest, plus float rounding.
TEST(ProjectorLight, SimulatesASpotLightWithItsFalloffAsTheSlide) {
  const std::string scene =
      (test::source_dir() / "scenes/projector/spot-as-projector.toml").string();
  const RenderResult spot =
      render_scene(load_scene(scene, {{"render.resolution", "[100, 75]"}}), RenderOptions{});
  const RenderResult projector =
      render_scene(load_scene(scene, {{"render.resolution", "[100, 75]"},
                                      {"lights.key",
                                       "{ type = \"projector\", position = [0.0, 3.0, 1.0], "
                                       "look_at = [0.0, 0.0, -0.5], fov = 60, image = "
                                       "\"../assets/spot_falloff_256.png\", intensity = 40, "
                                       "filter = \"bilinear\" }"}}),
                   RenderOptions{});
  float brightest = 0.0f, worst = 0.0f;
  for (int y = 0; y < 75; ++y) {
    for (int x = 0; x < 100; ++x) {
      brightest = std::max(brightest, spot.film.at(x, y, 0));
      worst = std::max(worst, std::abs(projector.film.at(x, y, 0) - spot.film.at(x, y, 0)));
    }
  }
  EXPECT_GT(brightest, 0.1f);
  EXPECT_LT(worst, 0.015f * brightest + 1e-4f);
}

// scenes/projector/fine-slide.toml at 1 sample a pixel against bilinear at 64: the slide's
// checker aliases far down the floor when read at (s, t), and reading it over the footprint
// (trilinear) removes a good part of that error (the rest is the floor's own edge, unfiltered
// at 1 sample).
TEST(ProjectorLight, MipMappedSlideAliasesLessThanBilinear) {
  const std::string scene = (test::source_dir() / "scenes/projector/fine-slide.toml").string();
  auto render = [&](const std::string& filter, int spp) {
    return render_scene(load_scene(scene, {{"render.resolution", "[240, 135]"},
                                           {"render.spp", std::to_string(spp)},
                                           {"lights.slide.filter", filter}}),
                        RenderOptions{})
        .film;
  };
  const Image reference = render("\"bilinear\"", 64);
  const double bilinear = compare_images(render("\"bilinear\"", 1), reference).rmse;
  const double trilinear = compare_images(render("\"trilinear\"", 1), reference).rmse;
  EXPECT_LT(trilinear, 0.85 * bilinear) << trilinear << " against " << bilinear;
}

// lights.NAME.image is an approximation: its reference reads the slide bilinearly (and is it
// when the scene does), and its figures hold the slide's bytes, mip levels included.
TEST(ProjectorLight, TheSlideFilterIsAnApproximationWithFigures) {
  const std::string scene = (test::source_dir() / "scenes/projector/fine-slide.toml").string();
  const SceneDesc trilinear = load_scene(scene, {{"render.resolution", "[8, 6]"}});
  const SceneDesc reference = to_reference(trilinear, std::nullopt, "lights.slide.image");
  EXPECT_EQ(test::light_as<ProjectorLightDesc>(trilinear, "slide").image_filter,
            TextureFilter::kTrilinear);
  EXPECT_EQ(test::light_as<ProjectorLightDesc>(reference, "slide").image_filter,
            kReferenceImageFilter);
  bool found = false;
  for (const Approximation& a : approximations(reference))
    if (a.name == "lights.slide.image") found = a.is_reference;
  EXPECT_TRUE(found);
  const uint64_t level0 = 512u * 512u * 12u;
  const RenderResult mipped = render_scene(trilinear, RenderOptions{});
  const RenderResult plain = render_scene(reference, RenderOptions{});
  EXPECT_EQ(plain.figures.at("lights.slide.image").memory_bytes, level0);
  EXPECT_GT(mipped.figures.at("lights.slide.image").memory_bytes, level0 * 4 / 3 - 100);
}

// The whole reference swaps both of a projector's approximations, its shadow method and its
// slide's filter: each swap keeps what the other made of the light.
TEST(ProjectorLight, TheReferenceSwapsItsShadowAndItsSlide) {
  const std::string scene = (test::source_dir() / "scenes/projector/fine-slide.toml").string();
  const SceneDesc mapped = load_scene(scene, {{"render.resolution", "[8, 6]"},
                                              {"lights.slide.shadow.method", "\"map\""}});
  const SceneDesc reference = to_reference(mapped);
  EXPECT_EQ(reference.lights.at("slide")->shadow.method, reference_shadow_method());
  EXPECT_EQ(test::light_as<ProjectorLightDesc>(reference, "slide").image_filter,
            kReferenceImageFilter);
  EXPECT_EQ(mapped.lights.at("slide")->shadow.method, shadow_method("map"));  // pure
}

TEST(ProjectorLight, RefusesBadSettings) {
  // image = ...
  EXPECT_EQ(test::scene_error(wall_scene("missing.png", "ray"), "p.toml").loc().line, 17);
  std::string parallel =
      wall_scene((test::source_dir() / "scenes/assets/marble_256.png").string(), "ray");
  parallel.replace(parallel.find("fov = 30"), 8, "up = [0, 0, 1]");
  EXPECT_EQ(test::scene_error(parallel, "p.toml").loc().line, 16);
  std::string wide =
      wall_scene((test::source_dir() / "scenes/assets/marble_256.png").string(), "ray");
  wide.replace(wide.find("fov = 30"), 8, "fov = 179.5");
  EXPECT_EQ(test::scene_error(wide, "p.toml").loc().line, 16);
}

}  // namespace
}  // namespace mapray
