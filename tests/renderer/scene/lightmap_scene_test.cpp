// Light maps in scenes: a baked luxel of a plane under a point light is the closed-form
// irradiance I cos(theta) / r^2 at its centre within what the light varies over the luxel; a
// box lit from straight above keeps its dark sides exactly dark up to the lit top's edge (the
// gutters); a partial re-bake after a light moves gives the full re-bake's luxels bit for bit;
// a light-mapped room traces no shadow ray and stays close to its reference.
#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <string>

#include "renderer/commands/compare.h"
#include "renderer/pipeline/approximations.h"
#include "renderer/pipeline/build.h"
#include "renderer/pipeline/render.h"
#include "renderer/pipeline/scene_loader.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

constexpr char kPlaneUnderPoint[] = R"(format = 1
[render]
resolution = [8, 8]
[materials.m]
type = "diffuse"
albedo = [0.5, 0.5, 0.5]
[lights.bulb]
type = "point"
position = [0.3, 1.5, -0.2]
intensity = 10
[objects.floor]
type = "plane"
material = "m"
size = [4, 4]
lightmap = { luxel_size = 0.25, samples = 8 }
)";

const GeometryLightMap& only_map(const BuiltScene& scene) {
  for (const GeometryLightMap& m : scene.lightmaps)
    if (m.map) return m;
  throw std::runtime_error("no light map");
}

TEST(LightMapScene, ALuxelIsTheClosedFormIrradianceAtItsCentre) {
  const auto scene = build_scene(load_scene_from_string(kPlaneUnderPoint, "p.toml"), 1);
  const LightMap& map = *only_map(*scene).map;
  const glm::vec3 light(0.3f, 1.5f, -0.2f);
  const auto irradiance = [&](const glm::vec3& q) {  // I cos(theta) / r^2 = I h / r^3
    const glm::vec3 d = light - q;
    const float r = glm::length(d);
    return 10.0f * d.y / (r * r * r);
  };
  ASSERT_EQ(map.atlas().charts().size(), 1u);
  const LightMapChart& chart = map.atlas().charts()[0];
  ASSERT_EQ(chart.luxels, glm::ivec2(16, 16));
  const auto world = [&](glm::vec2 ab) {
    return chart.origin + ab.x * chart.axis_u + ab.y * chart.axis_v;
  };
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      const glm::vec2 corner = glm::vec2(x, y) * chart.luxel_size;
      const float centre = irradiance(world(corner + 0.5f * chart.luxel_size));
      // The luxel's mean, densely: each of its 8 x 8 strata holds one sample, which differs from
      // its stratum's mean by at most the light's spread over a stratum (an eighth of the
      // luxel's spread, near enough for this smooth light: 2x that is the bound).
      double mean = 0.0;
      float spread = 0.0f;
      for (int j = 0; j < 64; ++j) {
        for (int i = 0; i < 64; ++i) {
          const glm::vec2 at = corner + (glm::vec2(i, j) + 0.5f) / 64.0f * chart.luxel_size;
          const float e = irradiance(world(at));
          mean += e / 4096.0;
          spread = std::max(spread, std::abs(e - centre));
        }
      }
      const size_t luxel = map.index(chart, x, y);
      const float baked = map.irradiance(luxel).x;
      EXPECT_NEAR(baked, float(mean), 2.0f * spread / 8.0f + 1e-5f * centre) << x << ", " << y;
      // And within the spread of I cos(theta) / r^2 at its centre, the closed form itself.
      EXPECT_NEAR(baked, centre, 1.05f * spread + 1e-5f * centre) << x << ", " << y;
      // The lookup reads a luxel's own value at its centre: bake and lookup agree on where it is.
      const glm::vec3 middle = world(corner + 0.5f * chart.luxel_size);
      EXPECT_FLOAT_EQ(map.lookup(0, middle, LightMap::Filter::kBilinear).x, baked);
    }
  }
}

TEST(LightMapScene, GuttersKeepABoxsDarkSidesDarkUpToItsLitTop) {
  const char* text = R"(format = 1
[materials.m]
type = "diffuse"
albedo = [0.5, 0.5, 0.5]
[lights.sun]
type = "directional"
direction = [0, -1, 0]
irradiance = 1
[objects.crate]
type = "box"
material = "m"
size = [1, 1, 1]
lightmap = { luxel_size = 0.3, filter = "bicubic" }
)";
  const auto scene = build_scene(load_scene_from_string(text, "b.toml"), 1);
  const LightMap& map = *only_map(*scene).map;
  const TriangleMesh& mesh = map.atlas().mesh();
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const LightMapChart& chart = map.atlas().charts()[map.atlas().chart_of(t)];
    // The top faces the sun (irradiance 1 exactly, cosine 1, nothing in the way); every other
    // face gets nothing. Each reads its own value on its own edges, where they meet.
    const float expected = chart.normal.y > 0.5f ? 1.0f : 0.0f;
    const glm::uvec3& tri = mesh.triangles[t];
    for (uint32_t k : {tri.x, tri.y, tri.z}) {
      const glm::vec3 p = mesh.positions[k];
      const glm::vec3 mid = 0.5f * (p + mesh.positions[tri.x == k ? tri.y : tri.x]);
      for (LightMap::Filter filter : {LightMap::Filter::kBilinear, LightMap::Filter::kBicubic}) {
        EXPECT_NEAR(map.lookup(t, p, filter).x, expected, 1e-5f);
        EXPECT_NEAR(map.lookup(t, mid, filter).x, expected, 1e-5f);
      }
    }
  }
}

// A floor with a crate, an L-shaped block (whose caps are not rectangles) and a crate laid out
// by its own TEXCOORD_1 on it, under a
// lamp, a spot aimed at `aim` and a panel; `extra` is appended, then `sets` applied.
SceneDesc room(const std::string& aim, const std::string& lamp = "[-1, 2.5, 1]",
               const std::string& extra = "", const std::vector<Override>& sets = {}) {
  const std::string text = R"(format = 1
[materials.m]
type = "diffuse"
albedo = [0.5, 0.5, 0.5]
[lights.lamp]
type = "point"
position = )" + lamp + R"(
intensity = 8
[lights.spot]
type = "spot"
position = [1.5, 2.5, 1.5]
look_at = )" + aim + R"(
intensity = 30
inner_angle = 12
outer_angle = 18
[lights.panel]
type = "rect"
position = [0, 2.9, -1.5]
look_at = [0, 0, -1.5]
size = [0.5, 0.5]
samples = 4
[objects.floor]
type = "plane"
material = "m"
size = [6, 6]
lightmap = { luxel_size = 0.1, samples = 2 }
[objects.crate]
type = "box"
material = "m"
size = [0.8, 0.8, 0.8]
transform = { translate = [0.2, 0.4, -0.3] }
lightmap = { luxel_size = 0.1, samples = 2 }
[objects.block]
type = "mesh"
file = ")" + (test::source_dir() / "scenes/assets/l_block.gltf").string() +
                           R"("
material = "m"
transform = { translate = [-1.5, 0.5, 0.5], scale = 0.5 }
lightmap = { luxel_size = 0.1, samples = 2 }
[objects.uv_crate]
type = "mesh"
file = ")" + (test::source_dir() / "scenes/assets/crate_uv1.gltf").string() +
                           R"("
material = "m"
transform = { translate = [1.2, 0.3, -1.4], scale = 0.6 }
lightmap = { resolution = 48, samples = 2 }
)" + extra;
  return load_scene_from_string(text, "room.toml", sets);
}

// Every layer value of every map, as bits.
std::vector<uint32_t> luxel_bits(const BuiltScene& scene) {
  std::vector<uint32_t> bits;
  for (const GeometryLightMap& m : scene.lightmaps) {
    if (!m.map) continue;
    for (size_t luxel = 0; luxel < m.map->atlas().luxel_count(); ++luxel) {
      for (size_t l = 0; l < m.map->lights().size(); ++l) {
        const glm::vec3 v = m.map->at(luxel, l);
        uint32_t word[3];
        std::memcpy(word, &v, sizeof(word));
        bits.insert(bits.end(), word, word + 3);
      }
    }
  }
  return bits;
}

uint64_t figure(const BuiltScene& scene, const std::string& object,
                uint64_t LightMapFigures::*member) {
  return (*scene.figures.at(lightmap_name(object)).lightmap).*member;
}

TEST(LightMapScene, APartialRebakeGivesTheFullRebakesLuxelsBitForBit) {
  struct Step {
    const char* what;
    SceneDesc before, after;
    const char* light;
  };
  const std::string sun =
      "[lights.sun]\ntype = \"directional\"\ndirection = [0.3, -1, 0.2]\nirradiance = 0.5\n";
  const std::string turned_sun =
      "[lights.sun]\ntype = \"directional\"\ndirection = [-0.4, -1, 0]\nirradiance = 0.5\n";
  const std::string same_lamp = "[-1, 2.5, 1]";
  const Step steps[] = {
      {"the spot turns", room("[-1, 0, -1]"), room("[0.5, 0, 0]"), "spot"},
      {"the lamp moves", room("[0, 0, 0]"), room("[0, 0, 0]", "[1.2, 2.0, -1.6]"), "lamp"},
      {"the panel takes more samples", room("[0, 0, 0]"),
       room("[0, 0, 0]", same_lamp, "", {{"lights.panel.samples", "9"}}), "panel"},
      {"a sun comes out", room("[0, 0, 0]"), room("[0, 0, 0]", same_lamp, sun), "sun"},
      {"the sun turns", room("[0, 0, 0]", same_lamp, sun), room("[0, 0, 0]", same_lamp, turned_sun),
       "sun"},
  };
  for (const Step& step : steps) {
    SCOPED_TRACE(step.what);
    LightMapHistory history;
    const auto first = build_scene(step.before, 2, &history);
    history.changed_lights = std::set<std::string>{step.light};
    const auto partial = build_scene(step.after, 2, &history);
    const auto full = build_scene(step.after, 2);
    EXPECT_EQ(luxel_bits(*partial), luxel_bits(*full));
    EXPECT_NE(luxel_bits(*first), luxel_bits(*full));  // the change changed the map
    for (const char* object : {"floor", "crate", "block", "uv_crate"}) {
      EXPECT_EQ(figure(*full, object, &LightMapFigures::baked_luxels),
                figure(*full, object, &LightMapFigures::luxels));
    }
    // Each light reaches only part of the surfaces (a spot's cone, the faces that face a lamp,
    // the sun or the panel's front), so every step keeps luxels.
    uint64_t baked = 0, all = 0;
    for (const char* object : {"floor", "crate", "block", "uv_crate"}) {
      baked += figure(*partial, object, &LightMapFigures::baked_luxels);
      all += figure(*full, object, &LightMapFigures::luxels);
    }
    EXPECT_LT(baked, all);
    if (std::string(step.light) == "lamp") {  // the file-layout crate's bottom faces away
      EXPECT_LT(figure(*partial, "uv_crate", &LightMapFigures::baked_luxels),
                figure(*full, "uv_crate", &LightMapFigures::luxels));
    }
  }
}

TEST(LightMapScene, StaleMapsAreKeptWhenAskedAndAnythingElseBakesWhole) {
  LightMapHistory history;
  history.rebake = Rebake::kNone;
  build_scene(room("[-1, 0, -1]"), 1, &history);
  history.changed_lights = std::set<std::string>{"spot"};
  const auto stale = build_scene(room("[0.5, 0, 0]"), 1, &history);
  // The first frame's light, not this one's.
  EXPECT_EQ(luxel_bits(*stale), luxel_bits(*build_scene(room("[-1, 0, -1]"), 1)));
  EXPECT_NE(luxel_bits(*stale), luxel_bits(*build_scene(room("[0.5, 0, 0]"), 1)));
  EXPECT_EQ(figure(*stale, "floor", &LightMapFigures::baked_luxels), 0u);
  history.rebake = Rebake::kPartial;
  history.changed_lights.reset();  // something else changed
  const auto whole = build_scene(room("[0.5, 0, 0]"), 1, &history);
  EXPECT_EQ(figure(*whole, "floor", &LightMapFigures::baked_luxels),
            figure(*whole, "floor", &LightMapFigures::luxels));
}

TEST(LightMapScene, ALightMappedRoomTracesNoShadowRayAndStaysNearItsReference) {
  const SceneDesc scene =
      load_scene((test::source_dir() / "scenes/lightmap/quake-room.toml").string(),
                 {{"render.resolution", "[160, 90]"}});
  const std::string name = lightmap_name("room");
  const SceneDesc reference = to_reference(scene, std::nullopt, name);
  EXPECT_TRUE(scene.objects.at("room").lightmap.enabled);
  EXPECT_FALSE(reference.objects.at("room").lightmap.enabled);
  const RenderResult mapped = render_scene(scene, RenderOptions{});
  const RenderResult exact = render_scene(reference, RenderOptions{});
  EXPECT_EQ(mapped.shadow_rays, 0u);  // every surface the camera sees is light-mapped
  // Nothing sampled the lights, so no pixel counts a sample of them in its vis and reach.
  double counted = 0.0;
  for (const char* channel : {"vis.lamp", "reach.lamp", "vis.torch", "reach.torch"}) {
    const int c = mapped.film.channel_index(channel);
    for (int y = 0; y < mapped.film.height(); ++y)
      for (int x = 0; x < mapped.film.width(); ++x) counted += mapped.film.at(x, y, c);
  }
  EXPECT_EQ(counted, 0.0);
  EXPECT_GT(exact.shadow_rays, mapped.camera_rays);
  ASSERT_TRUE(mapped.figures.at(name).lightmap);
  EXPECT_GT(mapped.figures.at(name).memory_bytes, 0u);
  // Measured 50.5 dB at luxel size 0.1 on the full frame; a broken lookup or bake (a wrong
  // chart, a swapped axis, light counted twice, a half-luxel shift) falls below.
  EXPECT_GT(compare_renders(mapped, exact).image.psnr_db, 47.0);
}

TEST(LightMapScene, AFilesTexcoord1LaysOutItsMapUnlessChartsAreGenerated) {
  const std::string path = (test::source_dir() / "scenes/lightmap/quake-room-uv1.toml").string();
  const std::vector<Override> small = {{"render.resolution", "[160, 90]"}};
  const auto scene = build_scene(load_scene(path, small), 1);
  EXPECT_TRUE(only_map(*scene).map->atlas().file_layout());
  std::vector<Override> generated = small;
  generated.push_back({"objects.room.lightmap.charts", "\"generated\""});
  EXPECT_FALSE(only_map(*build_scene(load_scene(path, generated), 1)).map->atlas().file_layout());
  const SceneDesc desc = load_scene(path, small);
  const RenderResult mapped = render_scene(desc, RenderOptions{});
  const RenderResult exact =
      render_scene(to_reference(desc, std::nullopt, lightmap_name("room")), RenderOptions{});
  EXPECT_EQ(mapped.shadow_rays, 0u);
  // Measured 49.5 dB on the full frame at texels of about 0.1 m (generated charts: 50.5 dB); a
  // half-texel shift between bake and lookup costs several dB.
  EXPECT_GT(compare_renders(mapped, exact).image.psnr_db, 47.0);
}

TEST(LightMapScene, AnAtlasBeyondTheCapIsASceneErrorAtItsTable) {
  std::string text = kPlaneUnderPoint;
  text.replace(text.find("luxel_size = 0.25"), 17, "luxel_size = 1e-4");
  const SceneError e = test::scene_error(text, "p.toml");
  EXPECT_EQ(e.loc().line, 15);
  EXPECT_NE(e.message().find("needs 1.6e+09 luxels, above 1.68e+07"), std::string::npos)
      << e.what();
}

}  // namespace
}  // namespace mapray
