// Legal but extreme values must give a finite, non-negative image: huge texture scales, a
// background near the float maximum, a light almost touching a surface, image textures
// whose texels are not colours.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "renderer/core/errors.h"
#include "renderer/core/image.h"
#include "renderer/core/warnings.h"
#include "renderer/pipeline/render.h"
#include "renderer/pipeline/scene_loader.h"
#include "renderer/textures/image.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

// A textured plane under a point light, seen from above; `extra` is appended verbatim.
std::string textured_scene(const std::string& texture, const std::string& extra = "") {
  return R"(
format = 1
[render]
resolution = [32, 24]
spp = 4
[camera]
position = [0, 3, 3]
look_at = [0, 0, 0]
[textures.t]
)" + texture +
         R"(
[materials.m]
type = "diffuse"
albedo = "t"
[lights.key]
type = "point"
position = [0, 2, 0]
intensity = 10
[objects.floor]
type = "plane"
material = "m"
size = [4, 4]
)" + extra;
}

// Every value of every channel is finite, and the colour channels are not negative.
void expect_finite_image(const Image& film, const std::string& what) {
  int bad = 0;
  for (int y = 0; y < film.height(); ++y) {
    for (int x = 0; x < film.width(); ++x) {
      const float* px = film.pixel(x, y);
      for (int c = 0; c < film.channels(); ++c) {
        const bool colour = c < 3;
        if (!std::isfinite(px[c]) || (colour && px[c] < 0.0f)) ++bad;
      }
    }
  }
  EXPECT_EQ(bad, 0) << what;
}

Image render_film(const std::string& text, const std::string& dir = ".") {
  const SceneDesc scene = load_scene_from_string(text, dir + "/extreme.toml");
  RenderOptions options;
  options.threads = 2;
  return render_scene(scene, options).film;
}

TEST(FiniteImage, HugeUvScaleWithEveryImageFilter) {
  for (const char* lod : {"differentials", "cones"}) {
    for (const char* filter : {"nearest", "bilinear", "trilinear", "ewa"}) {
      for (const char* scale :
           {"[1e30, 1e30]", "[3e38, -3e38]", "[1e-30, 1e-30]", "[3e38, 1]", "[1e-38, 3e38]"}) {
        const std::string texture = "type = \"image\"\nfile = \"" +
                                    test::asset("bricks_512.png").string() + "\"\nfilter = \"" +
                                    filter + "\"\nuv_scale = " + scale;
        std::string scene = textured_scene(texture);
        scene.replace(scene.find("spp = 4"), 7, "spp = 4\nlod = \"" + std::string(lod) + "\"");
        expect_finite_image(render_film(scene), std::string(lod) + " " + filter + " " + scale);
      }
    }
  }
}

// The committed scenes' own textures (on spheres, meshes and behind mirrors), scaled to the
// float range with every image filter.
TEST(FiniteImage, HugeUvScaleInTheCommittedScenes) {
  for (const char* name : {"mip/checker-plane.toml", "mip/gltf-textured.toml",
                           "mip/mirror-sphere.toml", "showcase.toml"}) {
    const std::string path = (test::source_dir() / "scenes" / name).string();
    const SceneDesc original = load_scene(path);
    for (const auto& [texture, desc] : original.textures) {
      for (const char* filter : {"trilinear", "ewa"}) {
        std::vector<Override> overrides = {{"render.resolution", "[32, 24]"},
                                           {"render.spp", "2"},
                                           {"textures." + texture + ".uv_scale", "[3e38, 3e38]"}};
        if (dynamic_cast<const ImageTextureDesc*>(desc.get()))
          overrides.push_back({"textures." + texture + ".filter", filter});
        RenderOptions options;
        options.threads = 2;
        expect_finite_image(render_scene(load_scene(path, overrides), options).film,
                            std::string(name) + " " + texture + " " + filter);
      }
    }
  }
}

// A footprint centre just past uv 1 times a scale near the float maximum is beyond the float
// range although the sample's own uv is not (a fuzz finding: NaN pixels with trilinear and
// EWA lookups on the mirror-sphere scene's walls).
TEST(FiniteImage, FootprintCentreScaledBeyondTheFloatRange) {
  const std::string path = (test::source_dir() / "scenes/mip/mirror-sphere.toml").string();
  for (const char* filter : {"trilinear", "ewa"}) {
    for (const char* lod : {"differentials", "cones"}) {
      const std::vector<Override> overrides = {{"textures.bricks.uv_scale", "[3.4e38, 2]"},
                                               {"textures.bricks.filter", filter},
                                               {"render.lod", lod}};
      RenderOptions options;
      options.threads = 2;
      take_warnings();
      const RenderResult result = render_scene(load_scene(path, overrides), options);
      expect_finite_image(result.film, std::string(filter) + " " + lod);
      // NaN samples count as black, so the film is finite either way: the warning tells.
      for (const std::string& warning : take_warnings())
        EXPECT_EQ(warning.find("NaN"), std::string::npos) << filter << " " << lod << ": " << warning;
    }
  }
}

TEST(FiniteImage, HugeUvScaleOnACheckerboard) {
  for (const char* filter : {"point", "box"}) {
    const std::string texture = "type = \"checkerboard\"\nfilter = \"" + std::string(filter) +
                                "\"\nuv_scale = [3e38, 3e38]";
    expect_finite_image(render_film(textured_scene(texture)), filter);
  }
}

TEST(FiniteImage, BackgroundNearTheFloatMaximumSummedOverSamples) {
  const std::string text =
      textured_scene("type = \"constant\"\nvalue = [0.5, 0.5, 0.5]") +
      "[objects.floor.transform]\ntranslate = [100, 0, 0]\n";  // out of view: all background
  std::string scene = text;
  scene.replace(scene.find("spp = 4"), 7, "spp = 64\nbackground = [3.4e38, 3.4e38, 3.4e38]");
  const Image film = render_film(scene);
  expect_finite_image(film, "background");
  EXPECT_GT(film.pixel(0, 0)[0], 1e38f);  // clamped, not dropped
}

TEST(FiniteImage, BrightLightAlmostTouchingTheSurface) {
  for (const char* position : {"[0, 1e-30, 0]", "[0, 0, 0]", "[1e-20, 1e-25, 0]"}) {
    std::string scene = textured_scene("type = \"constant\"\nvalue = [0.5, 0, 0.5]");
    const std::string light = "position = [0, 2, 0]\nintensity = 10";
    scene.replace(scene.find(light), light.size(),
                  "position = " + std::string(position) + "\nintensity = [3e38, 0, 3e38]");
    expect_finite_image(render_film(scene), position);
  }
}

// An EXR texture written with the given value in one texel (the rest mid grey).
std::string exr_with_texel(const std::filesystem::path& dir, float value) {
  Image image(4, 4, {"R", "G", "B"});
  for (float& v : image.data()) v = 0.5f;
  image.pixel(1, 2)[1] = value;
  const std::string path = (dir / "texels.exr").string();
  write_image(image, path);
  return path;
}

TEST(FiniteImage, NonFiniteTexelsAreAnErrorNamingTheTexel) {
  const std::filesystem::path dir = test::temp_dir("texels");
  for (float value : {NAN, INFINITY, -INFINITY}) {
    const std::string texture = "type = \"image\"\nfile = \"" + exr_with_texel(dir, value) + "\"";
    const SceneError e = test::thrown_scene_error(
        [&] { render_film(textured_scene(texture)); },
        (testing::Message() << "no error for texel " << value).GetString());
    EXPECT_NE(e.message().find("texel (1, 2)"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("channel G"), std::string::npos) << e.what();
    EXPECT_EQ(e.loc().line, 11) << e.what();  // the texture's `file` key
  }
}

TEST(FiniteImage, AlbedoTexelsOutsideZeroToOneAreClampedWithAWarning) {
  const std::filesystem::path dir = test::temp_dir("texels");
  for (float value : {-1.59f, 40.0f}) {
    take_warnings();
    const std::string texture = "type = \"image\"\nfile = \"" + exr_with_texel(dir, value) + "\"";
    const Image film = render_film(textured_scene(texture));
    expect_finite_image(film, std::to_string(value));
    const std::vector<std::string> warnings = take_warnings();
    ASSERT_EQ(warnings.size(), 1u) << value;
    EXPECT_NE(warnings[0].find("1 texel"), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[0].find("clamped to 0..1"), std::string::npos) << warnings[0];
  }
}

}  // namespace
}  // namespace mapray
