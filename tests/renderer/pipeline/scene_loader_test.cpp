// The scene loader on good input: every key lands in its SceneDesc field, defaults apply,
// `--set` overrides are spliced in and validated like the file, and to_reference swaps
// approximations for references.
#include "renderer/pipeline/scene_loader.h"
#include "renderer/shapes/box.h"
#include "renderer/shapes/gltf_mesh.h"
#include "renderer/shapes/plane.h"
#include "renderer/shapes/sphere.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <glm/glm.hpp>

#include "renderer/core/errors.h"
#include "renderer/lights/directional_light.h"
#include "renderer/lights/point_light.h"
#include "renderer/lights/rect_light.h"
#include "renderer/lights/spot_light.h"
#include "renderer/materials/diffuse_material.h"
#include "renderer/materials/mirror_material.h"
#include "renderer/pipeline/approximations.h"
#include "renderer/scene/scene_desc.h"
#include "renderer/textures/checkerboard.h"
#include "renderer/textures/constant.h"
#include "renderer/textures/image.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

namespace fs = std::filesystem;

// A fresh folder of its own under the system temp dir (unique per process, so concurrent runs
// do not collide), removed at the end of the test.
class TempDir {
 public:
  explicit TempDir(const std::string& name) : path_(test::temp_dir("scene-loader-" + name)) {}
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path file = path_ / name;
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file.string();
  }

 private:
  fs::path path_;
};

void expect_vec3(const glm::vec3& actual, const glm::vec3& expected) {
  EXPECT_FLOAT_EQ(actual.x, expected.x);
  EXPECT_FLOAT_EQ(actual.y, expected.y);
  EXPECT_FLOAT_EQ(actual.z, expected.z);
}

// Exercises every key of the format once.
constexpr const char* kFullScene = R"(format = 1

[render]
resolution = [320, 200]
spp = 16
reference_spp = 256
max_depth = 3
seed = 7
background = [0.1, 0.2, 0.3]

[camera]
type = "perspective"
position = [0, 2, 6]
look_at = [0, 1, 0]
up = [0, 1, 0]
fov = 50

[textures.bricks]
type = "image"
file = "assets/bricks.png"
colorspace = "srgb"
wrap = "mirror"
filter = "bilinear"
uv_scale = [4, 2]

[textures.checker]
type = "checkerboard"
color_a = [1, 1, 1]
color_b = [0, 0, 0.5]

[textures.grey]
type = "constant"
value = [0.25, 0.25, 0.25]

[materials.wall]
type = "diffuse"
albedo = "bricks"

[materials.red]
type = "diffuse"
albedo = [0.8, 0.1, 0.1]

[materials.chrome]
type = "mirror"
reflectance = [0.9, 0.9, 0.8]

[lights.key]
type = "point"
position = [1, 4, 2]
intensity = 50
shadow = { method = "ray" }

[lights.spot]
type = "spot"
position = [0, 5, 0]
look_at = [0, 0, 0]
intensity = [10, 20, 30]
inner_angle = 15
outer_angle = 25.5

[lights.sun]
type = "directional"
direction = [0, -1, -1]
irradiance = 2.5

[lights.panel]
type = "rect"
position = [0, 3, 0]
look_at = [0, 0, 0]
size = [2, 0.5]
radiance = [4, 4, 3]
samples = 64

[lights.panel.shadow]
method = "ray"

[objects.floor]
type = "plane"
material = "wall"
size = [10, 8]
subdivisions = 4

[objects.ball]
type = "sphere"
material = "chrome"
radius = 0.75
transform = { translate = [1, 0.75, 0], scale = 2 }

[objects.crate]
type = "box"
material = "red"
size = [1, 2, 3]
subdivisions = 2

[objects.crate.transform]
rotate = [0, 45, 0]
scale = [1, 2, 3]

[objects.cube]
type = "mesh"
file = "assets/cube.glb"
)";

class FullSceneTest : public ::testing::Test {
 protected:
  FullSceneTest() : dir_("full") {
    dir_.write("assets/bricks.png", "not really a png: the loader only checks it can be read");
    dir_.write("assets/cube.glb", "glTF");
    scene_path_ = dir_.write("scene.toml", kFullScene);
  }
  TempDir dir_;
  std::string scene_path_;
};

TEST_F(FullSceneTest, EveryKeyRoundTrips) {
  const SceneDesc scene = load_scene(scene_path_);
  EXPECT_EQ(scene.path, scene_path_);
  EXPECT_EQ(scene.dir, dir_.path().string());

  EXPECT_EQ(scene.render.width, 320);
  EXPECT_EQ(scene.render.height, 200);
  EXPECT_EQ(scene.render.spp, 16);
  EXPECT_EQ(scene.render.reference_spp, 256);
  EXPECT_EQ(scene.render.max_depth, 3);
  EXPECT_EQ(scene.render.seed, 7u);
  expect_vec3(scene.render.background, {0.1f, 0.2f, 0.3f});
  EXPECT_EQ(scene.render.loc.line, 3);

  EXPECT_EQ(scene.camera.type, CameraType::kPerspective);
  expect_vec3(scene.camera.position, {0, 2, 6});
  expect_vec3(scene.camera.look_at, {0, 1, 0});
  expect_vec3(scene.camera.up, {0, 1, 0});
  EXPECT_FLOAT_EQ(scene.camera.fov_deg, 50.0f);  // an integer where a float is expected

  ASSERT_EQ(scene.textures.size(), 3u);
  EXPECT_NE(dynamic_cast<const ImageTextureDesc*>(scene.textures.at("bricks").get()), nullptr);
  const auto& bricks = test::texture_as<ImageTextureDesc>(scene, "bricks");
  EXPECT_EQ(bricks.name, "bricks");
  EXPECT_EQ(bricks.file, (dir_.path() / "assets" / "bricks.png").string());
  EXPECT_EQ(bricks.file_loc.file, scene_path_);
  EXPECT_EQ(bricks.file_loc.line, 20);
  EXPECT_EQ(bricks.file_loc.column, 8);
  EXPECT_EQ(bricks.colorspace, ColorSpace::kSrgb);
  EXPECT_EQ(bricks.wrap, WrapMode::kMirror);
  EXPECT_EQ(bricks.filter, TextureFilter::kBilinear);
  EXPECT_FLOAT_EQ(bricks.uv_scale.x, 4.0f);
  EXPECT_FLOAT_EQ(bricks.uv_scale.y, 2.0f);
  EXPECT_NE(dynamic_cast<const CheckerboardTextureDesc*>(scene.textures.at("checker").get()),
            nullptr);
  const auto& checker = test::texture_as<CheckerboardTextureDesc>(scene, "checker");
  expect_vec3(checker.color_a, {1, 1, 1});
  expect_vec3(checker.color_b, {0, 0, 0.5f});
  EXPECT_FLOAT_EQ(checker.uv_scale.x, 1.0f);
  EXPECT_NE(dynamic_cast<const ConstantTextureDesc*>(scene.textures.at("grey").get()), nullptr);
  const auto& grey = test::texture_as<ConstantTextureDesc>(scene, "grey");
  expect_vec3(grey.value, glm::vec3(0.25f));

  ASSERT_EQ(scene.materials.size(), 3u);
  const auto& wall = test::material_as<DiffuseMaterialDesc>(scene, "wall");
  EXPECT_EQ(wall.albedo.texture, "bricks");
  EXPECT_EQ(wall.albedo.loc.line, 37);
  EXPECT_NE(dynamic_cast<const DiffuseMaterialDesc*>(scene.materials.at("red").get()), nullptr);
  const auto& red = test::material_as<DiffuseMaterialDesc>(scene, "red");
  EXPECT_TRUE(red.albedo.texture.empty());
  expect_vec3(red.albedo.value, {0.8f, 0.1f, 0.1f});
  EXPECT_NE(dynamic_cast<const MirrorMaterialDesc*>(scene.materials.at("chrome").get()), nullptr);
  expect_vec3(test::material_as<MirrorMaterialDesc>(scene, "chrome").reflectance,
              {0.9f, 0.9f, 0.8f});

  ASSERT_EQ(scene.lights.size(), 4u);
  EXPECT_NE(dynamic_cast<const PointLightDesc*>(scene.lights.at("key").get()), nullptr);
  const auto& key = test::light_as<PointLightDesc>(scene, "key");
  expect_vec3(key.position, {1, 4, 2});
  expect_vec3(key.intensity, glm::vec3(50.0f));  // a scalar is grey
  EXPECT_EQ(key.shadow.method, shadow_method("ray"));
  EXPECT_EQ(key.shadow.loc.line, 51);
  EXPECT_NE(dynamic_cast<const SpotLightDesc*>(scene.lights.at("spot").get()), nullptr);
  const auto& spot = test::light_as<SpotLightDesc>(scene, "spot");
  expect_vec3(spot.intensity, {10, 20, 30});
  EXPECT_FLOAT_EQ(spot.inner_angle_deg, 15.0f);
  EXPECT_FLOAT_EQ(spot.outer_angle_deg, 25.5f);
  EXPECT_NE(dynamic_cast<const DirectionalLightDesc*>(scene.lights.at("sun").get()), nullptr);
  const auto& sun = test::light_as<DirectionalLightDesc>(scene, "sun");
  expect_vec3(sun.direction, {0, -1, -1});
  expect_vec3(sun.irradiance, glm::vec3(2.5f));
  EXPECT_EQ(sun.shadow.method, shadow_method("ray"));  // the default
  EXPECT_NE(dynamic_cast<const RectLightDesc*>(scene.lights.at("panel").get()), nullptr);
  const auto& panel = test::light_as<RectLightDesc>(scene, "panel");
  EXPECT_FLOAT_EQ(panel.size.x, 2.0f);
  EXPECT_FLOAT_EQ(panel.size.y, 0.5f);
  expect_vec3(panel.radiance, {4, 4, 3});
  EXPECT_EQ(panel.samples, 64);
  EXPECT_EQ(panel.shadow.loc.line, 74);

  ASSERT_EQ(scene.objects.size(), 4u);
  const ObjectDesc& floor = scene.objects.at("floor");
  EXPECT_EQ(floor.type->name, "plane");
  EXPECT_EQ(floor.material, "wall");
  EXPECT_EQ(floor.material_loc.line, 79);
  EXPECT_EQ(floor.material_loc.column, 12);
  EXPECT_FLOAT_EQ(floor.shape_as<PlaneDesc>().size.x, 10.0f);
  EXPECT_FLOAT_EQ(floor.shape_as<PlaneDesc>().size.y, 8.0f);
  EXPECT_EQ(floor.shape_as<PlaneDesc>().subdivisions, 4);
  const ObjectDesc& ball = scene.objects.at("ball");
  EXPECT_EQ(ball.type->name, "sphere");
  EXPECT_FLOAT_EQ(ball.shape_as<SphereDesc>().radius, 0.75f);
  expect_vec3(ball.transform.translate, {1, 0.75f, 0});
  expect_vec3(ball.transform.scale, glm::vec3(2.0f));
  const ObjectDesc& crate = scene.objects.at("crate");
  EXPECT_EQ(crate.type->name, "box");
  expect_vec3(crate.shape_as<BoxDesc>().size, {1, 2, 3});
  EXPECT_EQ(crate.shape_as<BoxDesc>().subdivisions, 2);
  expect_vec3(crate.transform.rotate_deg, {0, 45, 0});
  expect_vec3(crate.transform.scale, {1, 2, 3});
  const ObjectDesc& cube = scene.objects.at("cube");
  EXPECT_EQ(cube.type->name, "mesh");
  EXPECT_TRUE(cube.material.empty());
  EXPECT_EQ(cube.shape_as<GltfMeshDesc>().file, (dir_.path() / "assets" / "cube.glb").string());
  EXPECT_EQ(cube.shape_as<GltfMeshDesc>().file_loc.line, 101);
}

constexpr const char* kMinimalScene = R"(format = 1
[materials.m]
type = "diffuse"
[objects.ball]
type = "sphere"
material = "m"
)";

TEST(SceneLoader, DefaultsApplyWhenKeysAreAbsent) {
  const SceneDesc scene = load_scene_from_string(kMinimalScene, "minimal.toml");
  EXPECT_EQ(scene.path, "minimal.toml");
  EXPECT_EQ(scene.dir, ".");
  const RenderDesc render;
  EXPECT_EQ(scene.render.width, render.width);
  EXPECT_EQ(scene.render.height, render.height);
  EXPECT_EQ(scene.render.spp, render.spp);
  EXPECT_FALSE(scene.render.reference_spp.has_value());
  EXPECT_EQ(scene.render.max_depth, render.max_depth);
  EXPECT_EQ(scene.render.seed, render.seed);
  EXPECT_EQ(scene.render.loc.file, "minimal.toml");
  const CameraDesc camera;
  EXPECT_EQ(scene.camera.type, camera.type);
  expect_vec3(scene.camera.position, camera.position);
  EXPECT_FLOAT_EQ(scene.camera.fov_deg, camera.fov_deg);
  EXPECT_TRUE(scene.lights.empty());  // zero lights is allowed
  const DiffuseMaterialDesc material;
  expect_vec3(test::material_as<DiffuseMaterialDesc>(scene, "m").albedo.value,
              material.albedo.value);
  const ObjectDesc& ball = scene.objects.at("ball");
  EXPECT_EQ(ball.name, "ball");
  EXPECT_EQ(ball.loc.line, 4);
  EXPECT_FLOAT_EQ(ball.shape_as<SphereDesc>().radius, 1.0f);
  expect_vec3(ball.transform.scale, glm::vec3(1.0f));
}

TEST(SceneLoader, OrthographicCameraReadsHeight) {
  const std::string text = std::string(kMinimalScene) +
                           "[camera]\ntype = \"orthographic\"\nheight = 3.5\n"
                           "position = [0, 10, 0]\nlook_at = [0, 0, 0]\nup = [0, 0, -1]\n";
  const SceneDesc scene = load_scene_from_string(text, "ortho.toml");
  EXPECT_EQ(scene.camera.type, CameraType::kOrthographic);
  EXPECT_FLOAT_EQ(scene.camera.height, 3.5f);
}

// The coordinate cap (1e7) and the scale floor (1e-6) are inclusive, and a scaled length may
// reach the cap.
TEST(SceneLoader, ValuesAtTheLimitsLoad) {
  const std::string text =
      std::string(kMinimalScene) +
      "radius = 1e4\ntransform = { translate = [1e7, -1e7, 1e7], scale = -1e3 }\n"
      "[objects.tiny]\ntype = \"box\"\nmaterial = \"m\"\nsize = [1e7, 1, 1e-30]\n"
      "transform = { scale = [1, 1e7, 1e-6] }\n"
      "[camera]\ntype = \"orthographic\"\nheight = 1e7\n"
      "position = [1e7, 1e7, 1e7]\nlook_at = [-1e7, -1e7, -1e7]\n"
      "up = [0, 1e18, 1e-18]\n"
      "[lights.panel]\ntype = \"rect\"\nposition = [-1e7, 0, 0]\n"
      "look_at = [1e7, 0, 0]\nsize = [1e7, 1e7]\n"
      "[lights.sun]\ntype = \"directional\"\ndirection = [1e-18, -1e18, 0]\n"
      "[textures.t]\ntype = \"checkerboard\"\ncolor_a = [0, 0, 0]\n"
      "color_b = [1, 1, 1]\n";
  const SceneDesc scene = load_scene_from_string(text, "limits.toml");
  EXPECT_FLOAT_EQ(scene.objects.at("ball").shape_as<SphereDesc>().radius, 1e4f);
  expect_vec3(scene.objects.at("tiny").transform.scale, {1, 1e7f, 1e-6f});
  EXPECT_FLOAT_EQ(scene.camera.height, 1e7f);
  expect_vec3(test::light_as<DirectionalLightDesc>(scene, "sun").direction, {1e-18f, -1e18f, 0});
}

TEST(SceneLoader, DirIsTheParentFolderOfThePath) {
  EXPECT_EQ(load_scene_from_string(kMinimalScene, "scenes/a/b.toml").dir, "scenes/a");
  EXPECT_EQ(load_scene_from_string(kMinimalScene, "/abs/b.toml").dir, "/abs");
}

TEST(SceneLoader, MissingFileIsASceneErrorWithoutLine) {
  const SceneError e = test::thrown_scene_error(
      [&] { load_scene("/nonexistent/mapray/scene.toml"); });
  EXPECT_EQ(e.loc().file, "/nonexistent/mapray/scene.toml");
  EXPECT_EQ(e.loc().line, 0);
  EXPECT_NE(e.message().find("cannot read scene file"), std::string::npos) << e.what();
}

TEST(TransformDesc, ScalesThenRotatesXThenYThenZThenTranslates) {
  TransformDesc transform;
  transform.translate = {1, 2, 3};
  transform.rotate_deg = {90, 90, 0};
  transform.scale = glm::vec3(2.0f);
  // (0,1,0) · 2 → (0,2,0); about X by 90° → (0,0,2); about Y by 90° → (2,0,0); + t.
  const glm::vec4 p = transform.world_from_object() * glm::vec4(0, 1, 0, 1);
  EXPECT_NEAR(p.x, 3.0f, 1e-5f);
  EXPECT_NEAR(p.y, 2.0f, 1e-5f);
  EXPECT_NEAR(p.z, 3.0f, 1e-5f);
  EXPECT_FLOAT_EQ(p.w, 1.0f);

  TransformDesc z_only;
  z_only.rotate_deg = {0, 0, 90};
  const glm::vec4 x = z_only.world_from_object() * glm::vec4(1, 0, 0, 0);
  EXPECT_NEAR(x.x, 0.0f, 1e-6f);
  EXPECT_NEAR(x.y, 1.0f, 1e-6f);
  EXPECT_EQ(TransformDesc().world_from_object(), glm::mat4(1.0f));
}

// The scene reference's complete example (its last ```toml block) must stay a valid scene.
// It is anchored in scenes/, where its assets live.
TEST(SceneFormatDoc, CompleteExampleLoads) {
  const fs::path doc = fs::path(MAPRAY_SOURCE_DIR) / "docs" / "scene-reference.md";
  std::ifstream in(doc);
  ASSERT_TRUE(in) << doc;
  std::stringstream text;
  text << in.rdbuf();
  const std::string markdown = text.str();
  const size_t begin = markdown.rfind("```toml\n");
  ASSERT_NE(begin, std::string::npos);
  const size_t end = markdown.find("```", begin + 8);
  ASSERT_NE(end, std::string::npos);
  const std::string example = markdown.substr(begin + 8, end - begin - 8);
  const std::string path = (fs::path(MAPRAY_SOURCE_DIR) / "scenes" / "example.toml").string();
  const SceneDesc scene = load_scene_from_string(example, path);
  EXPECT_EQ(scene.objects.size(), 4u);
  EXPECT_EQ(scene.lights.size(), 2u);
}

// --- overrides -------------------------------------------------------------------------------

TEST(ParseOverride, SplitsAtTheFirstEquals) {
  const Override o = parse_override("lights.key.intensity=[1, 2, 3]");
  EXPECT_EQ(o.path, "lights.key.intensity");
  EXPECT_EQ(o.value, "[1, 2, 3]");
  EXPECT_EQ(parse_override("a.b=x=y").value, "x=y");
  EXPECT_EQ(parse_override("render.spp=").value, "");
}

TEST(ParseOverride, RejectsMissingEqualsOrPath) {
  EXPECT_THROW(parse_override("render.spp"), UsageError);
  EXPECT_THROW(parse_override("=5"), UsageError);
  EXPECT_THROW(parse_override(""), UsageError);
}

TEST(Overrides, ReplaceExistingValuesAndCreateTables) {
  const SceneDesc scene = load_scene_from_string(
      kMinimalScene, "o.toml",
      {parse_override("render.spp=32"), parse_override("render.resolution=[64, 48]"),
       parse_override("objects.ball.radius=2.5"), parse_override("lights.fill.type=spot"),
       parse_override("lights.fill.intensity=[1, 2, 3]"),
       parse_override("lights.fill.shadow.method=ray"),  // a bare word is a string
       parse_override("objects.ball.transform={ translate = [0, 1, 0] }")});
  EXPECT_EQ(scene.render.spp, 32);
  EXPECT_EQ(scene.render.width, 64);
  EXPECT_EQ(scene.render.height, 48);
  EXPECT_FLOAT_EQ(scene.objects.at("ball").shape_as<SphereDesc>().radius, 2.5f);
  EXPECT_NE(dynamic_cast<const SpotLightDesc*>(scene.lights.at("fill").get()), nullptr);
  const auto& fill = test::light_as<SpotLightDesc>(scene, "fill");
  expect_vec3(fill.intensity, {1, 2, 3});
  EXPECT_EQ(fill.shadow.method, shadow_method("ray"));
  expect_vec3(scene.objects.at("ball").transform.translate, {0, 1, 0});
}

TEST(Overrides, LaterOverridesWin) {
  const SceneDesc scene = load_scene_from_string(
      kMinimalScene, "o.toml", {parse_override("render.spp=2"), parse_override("render.spp=3")});
  EXPECT_EQ(scene.render.spp, 3);
}

// Errors in an overridden value point at the --set argument, columns counted in the value.
TEST(Overrides, AreValidatedLikeTheFile) {
  struct Case {
    const char* argument;
    const char* file;
    int column;
    const char* message;
  };
  const Case cases[] = {
      {"render.spp=0", "--set render.spp", 1, "'spp' must be in 1..65536, got 0"},
      {"render.spp=4.5", "--set render.spp", 1, "expected an integer for 'spp', got float"},
      {"render.resolution=[640, -1]", "--set render.resolution", 7,
       "'resolution[1]' must be in 1..16384, got -1"},
      {"camera.fov=nan", "--set camera.fov", 1, "value must be finite"},
      {"camera.fvo=30", "--set camera.fvo", 1,
       "unknown key 'fvo' in [camera]; did you mean 'fov'?"},
      {"objects.ball.material=steel", "--set objects.ball.material", 1,
       "no material named 'steel'"},
      {"camera.position=[2e18,1,4]", "--set camera.position", 2,
       "'position[0]' must be in [-1e+07, 1e+07], got 2e+18"},
      {"objects.ball.radius=1e8", "--set objects.ball.radius", 1,
       "'radius' must be in (0, 1e+07], got 1e+08"},
      {"objects.ball.transform.scale=1e-9", "--set objects.ball.transform.scale", 1,
       "'scale' must be in [-1e+07, -1e-06] or [1e-06, 1e+07], got 1e-09"},
      {"lights.k.type=point", "--set lights.k.type", 1, ""},  // valid: checked below
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.argument);
    if (*c.message == '\0') {
      EXPECT_NO_THROW(
          load_scene_from_string(kMinimalScene, "o.toml", {parse_override(c.argument)}));
      continue;
    }
    const SceneError e = test::thrown_scene_error(
        [&] { load_scene_from_string(kMinimalScene, "o.toml", {parse_override(c.argument)}); });
    EXPECT_EQ(e.loc().file, c.file) << e.what();
    EXPECT_EQ(e.loc().line, 1) << e.what();
    EXPECT_EQ(e.loc().column, c.column) << e.what();
    EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
  }
}

// The mip-mapping keys: filters per texture type, their knobs' ranges, the LOD method.
TEST(Overrides, TextureFilterKeysAreValidated) {
  const std::string image = (fs::path(MAPRAY_SOURCE_DIR) / "scenes/assets/marble_256.png").string();
  const std::string scene = std::string(kMinimalScene) +
                            "[textures.board]\ntype = \"checkerboard\"\n"
                            "[textures.photo]\ntype = \"image\"\nfile = \"" +
                            image + "\"\n";
  const SceneDesc defaults = load_scene_from_string(scene, "f.toml");
  EXPECT_EQ(test::texture_as<ImageTextureDesc>(defaults, "photo").filter,
            TextureFilter::kTrilinear);
  EXPECT_EQ(test::texture_as<CheckerboardTextureDesc>(defaults, "board").filter,
            CheckerboardTexture::Filter::kBox);
  EXPECT_EQ(test::texture_as<ImageTextureDesc>(defaults, "photo").max_anisotropy, 8.0f);
  EXPECT_EQ(defaults.render.lod, LodMethod::kDifferentials);
  const SceneDesc set = load_scene_from_string(scene, "f.toml",
                                               {{"textures.photo.filter", "ewa"},
                                                {"textures.photo.max_anisotropy", "16"},
                                                {"textures.photo.lod_bias", "-0.5"},
                                                {"render.lod", "cones"}});
  EXPECT_EQ(test::texture_as<ImageTextureDesc>(set, "photo").filter, TextureFilter::kEwa);
  EXPECT_EQ(test::texture_as<ImageTextureDesc>(set, "photo").max_anisotropy, 16.0f);
  EXPECT_EQ(test::texture_as<ImageTextureDesc>(set, "photo").lod_bias, -0.5f);
  EXPECT_EQ(set.render.lod, LodMethod::kCones);

  const std::pair<Override, const char*> bad[] = {
      {{"textures.photo.filter", "trilinar"}, "did you mean \"trilinear\""},
      {{"textures.board.filter", "trilinear"}, "\"box\", \"point\""},
      {{"textures.photo.max_anisotropy", "0.5"}, "'max_anisotropy' must be in [1, 64]"},
      {{"textures.photo.lod_bias", "inf"}, "value must be finite"},
      {{"textures.board.lod_bias", "1"}, "unknown key 'lod_bias'"},
      {{"render.lod", "cone"}, "did you mean \"cones\""},
  };
  for (const auto& [override_, message] : bad) {
    SCOPED_TRACE(override_.path + "=" + override_.value);
    const SceneError e = test::thrown_scene_error(
        [&] { load_scene_from_string(scene, "f.toml", {override_}); });
    EXPECT_EQ(e.loc().file, "--set " + override_.path) << e.what();
    EXPECT_NE(e.message().find(message), std::string::npos) << e.what();
  }
}

TEST(Overrides, PathThroughANonTableIsAnError) {
  const std::string text = std::string(kMinimalScene) + "[render]\nspp = 4\n";
  const SceneError e = test::thrown_scene_error(
      [&] { load_scene_from_string(text, "o.toml", {parse_override("render.spp.x=1")}); });
  EXPECT_EQ(e.loc().file, "--set render.spp.x");
  EXPECT_EQ(e.loc().line, 1);
  EXPECT_NE(e.message().find("'render.spp' is integer, not a table"), std::string::npos)
      << e.what();
  EXPECT_THROW(load_scene_from_string(text, "o.toml", {parse_override("render..spp=1")}),
               SceneError);
}

// --- to_reference ----------------------------------------------------------------------------

TEST(ToReference, SwapsShadowMethodsAndFiltersAndRaisesSpp) {
  const std::string image = (fs::path(MAPRAY_SOURCE_DIR) / "scenes/assets/marble_256.png").string();
  SceneDesc scene = load_scene_from_string(
      std::string(kMinimalScene) +
          "[render]\nspp = 4\nreference_spp = 64\n[lights.a]\ntype = \"point\"\n"
          "[textures.t]\ntype = \"constant\"\n"
          "[textures.photo]\ntype = \"image\"\nfile = \"" +
          image +
          "\"\nfilter = \"ewa\"\n"
          "[textures.board]\ntype = \"checkerboard\"\n",
      "r.toml");
  std::shared_ptr<LightDesc> mapped = scene.lights.at("a")->clone();
  mapped->shadow.method = shadow_method("map");  // an approximation, once shadow maps exist
  scene.lights.at("a") = mapped;
  const SceneDesc reference = to_reference(scene);
  EXPECT_EQ(reference.lights.at("a")->shadow.method, shadow_method("ray"));
  EXPECT_EQ(test::texture_as<ImageTextureDesc>(reference, "photo").filter,
            TextureFilter::kBilinear);  // level 0, supersampled
  EXPECT_EQ(test::texture_as<CheckerboardTextureDesc>(reference, "board").filter,
            CheckerboardTexture::Filter::kPoint);
  // Constants have no filter: nothing to swap.
  for (const Approximation& approximation : approximations(scene))
    EXPECT_NE(approximation.name, "textures.t");
  EXPECT_EQ(reference.render.spp, 64);
  EXPECT_EQ(to_reference(scene, 1024).render.spp, 1024);
  // Pure: the input is untouched.
  EXPECT_EQ(scene.lights.at("a")->shadow.method, shadow_method("map"));
  EXPECT_EQ(test::texture_as<ImageTextureDesc>(scene, "photo").filter, TextureFilter::kEwa);
  EXPECT_EQ(scene.render.spp, 4);

  // With no reference spp named, an approximating scene gets a supersampled reference...
  scene.render.reference_spp.reset();
  EXPECT_EQ(to_reference(scene).render.spp, kDefaultReferenceSpp);
  // ...and a scene that is already exact keeps its spp, so it compares to itself exactly.
  SceneDesc exact = reference;
  exact.render.spp = 4;
  exact.render.reference_spp.reset();
  EXPECT_EQ(to_reference(exact).render.spp, 4);
}

// Only what an object uses counts as an approximation: a glTF mesh whose material the scene
// replaces, or a texture no material of an object uses, leaves the reference at spp.
TEST(ToReference, OnlyUsedApproximationsRaiseTheSpp) {
  const std::string cube =
      (fs::path(MAPRAY_SOURCE_DIR) / "scenes/assets/textured_cube.glb").string();
  const std::string image = (fs::path(MAPRAY_SOURCE_DIR) / "scenes/assets/marble_256.png").string();
  const std::string text =
      "format = 1\n[render]\nspp = 4\n"
      "[materials.red]\ntype = \"diffuse\"\nalbedo = [0.8, 0.1, 0.1]\n"
      "[textures.unused]\ntype = \"image\"\nfile = \"" +
      image +
      "\"\n"
      "[objects.crate]\ntype = \"mesh\"\nfile = \"" +
      cube + "\"\n";
  const SceneDesc replaced =
      load_scene_from_string(text, "m.toml", {{"objects.crate.material", "red"}});
  EXPECT_EQ(to_reference(replaced).render.spp, 4);
  EXPECT_EQ(to_reference(replaced).objects.at("crate").shape_as<GltfMeshDesc>().texture_filter,
            TextureFilter::kBilinear);
  const SceneDesc own = load_scene_from_string(text, "m.toml");
  EXPECT_EQ(to_reference(own).render.spp, kDefaultReferenceSpp);
}

}  // namespace
}  // namespace mapray
