// Bump and displacement maps in scenes: what each does to the surface rays meet, what compare
// takes as their reference, and the objects displacement refuses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "renderer/core/errors.h"
#include "renderer/materials/diffuse_material.h"
#include "renderer/pipeline/approximations.h"
#include "renderer/pipeline/build.h"
#include "renderer/pipeline/scene_loader.h"
#include "renderer/shapes/displaced_mesh.h"
#include "renderer/shapes/embree_subdivision.h"
#include "renderer/shapes/mesh_shape.h"
#include "renderer/shapes/primitives.h"
#include "tests/test_util.h"
#include "textures/sine_texture.h"

namespace mapray {
namespace {

// A plane of side 2 whose height is sin(k u), 4 periods across, as a bump map or displaced.
std::string sine_plane(const std::string& surface) {
  return R"(format = 1
[render]
resolution = [32, 32]
[camera]
position = [0, 3, 3]
[textures.h]
type = "sine"
wavenumber = 25.1327412   # 2 pi * 4
filter = "point"
[materials.m]
type = "diffuse"
)" + std::string(surface == "bump" ? "bump = { texture = \"h\", scale = 0.05 }\n" : "") +
         R"([objects.p]
type = "plane"
material = "m"
size = [2, 2]
)" +
         (surface == "displaced" ? "displacement = { texture = \"h\", scale = 0.05, level = 6 }\n"
          : surface == "embree"
              ? "displacement = { texture = \"h\", scale = 0.05, level = 6, method = "
                "\"embree_subdiv\" }\n"
              : "");
}

// The highest and lowest points vertical rays find over the plane.
std::pair<float, float> height_range(const BuiltScene& built) {
  float highest = -INFINITY, lowest = INFINITY;
  for (int i = 0; i < 400; ++i) {
    Ray ray;
    ray.origin = {-0.9f + 1.8f * (i + 0.5f) / 400.0f, 1.0f, 0.13f};
    ray.direction = {0.0f, -1.0f, 0.0f};
    HitRecord hit;
    if (!built.scene->intersect(ray, hit)) continue;
    const float y = 1.0f - hit.t;
    highest = std::max(highest, y);
    lowest = std::min(lowest, y);
  }
  return {highest, lowest};
}

// Displacement moves the surface by up to scale * amplitude (0.05, less what the level-6
// vertices miss of the crests: 0.05 * (1 - cos(k / 2^7)) < 0.1%, plus the facets' sag
// between vertices, under 0.2% at 16 edges per period); bump mapping leaves it flat.
TEST(DisplacementScene, DisplacementMovesTheSurfaceBumpMappingDoesNot) {
  const auto displaced = build_scene(load_scene_from_string(sine_plane("displaced"), "d.toml"), 1);
  const auto [high, low] = height_range(*displaced);
  EXPECT_NEAR(high, 0.05f, 0.05f * 0.01f);
  EXPECT_NEAR(low, -0.05f, 0.05f * 0.01f);
  const auto bumped = build_scene(load_scene_from_string(sine_plane("bump"), "b.toml"), 1);
  const auto [flat_high, flat_low] = height_range(*bumped);
  EXPECT_NEAR(flat_high, 0.0f, 1e-6f);
  EXPECT_NEAR(flat_low, 0.0f, 1e-6f);

  const Figures& figures = displaced->figures.at(displacement_name("p"));
  EXPECT_EQ(figures.extra_primitives, (size_t(2) << 12) - 2);  // 2 * 4^6 triangles from 2
  EXPECT_GT(figures.memory_bytes, 0u);
  ASSERT_TRUE(figures.refinement);
  const RefinementFigures& refinement = *figures.refinement;
  EXPECT_EQ(refinement.triangles, size_t(2) << 12);
  EXPECT_GT(refinement.refine_s, 0.0);
  EXPECT_GT(refinement.displace_s, 0.0);
  const auto* mesh = dynamic_cast<const MeshShape*>(displaced->shapes.at(0).get());
  ASSERT_NE(mesh, nullptr);
  EXPECT_EQ(refinement.vertex_bytes, mesh->mesh().memory_bytes());
  // The plane is all of the scene's primitives: its share is all of Embree's bytes.
  EXPECT_EQ(refinement.bvh_bytes, displaced->scene->memory_bytes());
  EXPECT_GT(refinement.bvh_bytes, 0u);

  // Beside a sphere (one primitive) and a 12-triangle box, its share is its triangles' of all.
  const auto crowded =
      build_scene(load_scene_from_string(sine_plane("displaced") +
                                             "[objects.ball]\ntype = \"sphere\"\nmaterial = \"m\"\n"
                                             "[objects.crate]\ntype = \"box\"\nmaterial = \"m\"\n",
                                         "c.toml"),
                  1);
  EXPECT_EQ(crowded->scene->primitive_count(), (size_t(2) << 12) + 1 + 12);
  const double share = double(size_t(2) << 12) / double(crowded->scene->primitive_count());
  EXPECT_NEAR(double(crowded->figures.at(displacement_name("p")).refinement->bvh_bytes),
              share * double(crowded->scene->memory_bytes()), 1.0);
}

// The Embree peer builds Embree's own displaced subdivision surface over the same plane: rays
// find it moved by the same height (a Catmull-Clark limit, its crests within 1% of the
// amplitude at level 6), and its reference is OpenSubdiv's, refined below the pixels.
TEST(DisplacementScene, EmbreePeerDisplacesTheSamePlane) {
  const SceneDesc scene = load_scene_from_string(sine_plane("embree"), "e.toml");
  const auto built = build_scene(scene, 1);
  ASSERT_EQ(built->shapes.size(), 1u);
  EXPECT_NE(dynamic_cast<const EmbreeSubdivisionShape*>(built->shapes[0].get()), nullptr);
  const auto [high, low] = height_range(*built);
  EXPECT_NEAR(high, 0.05f, 0.05f * 0.01f);
  EXPECT_NEAR(low, -0.05f, 0.05f * 0.01f);
  const auto reference = build_scene(to_reference(scene), 1);
  EXPECT_EQ(dynamic_cast<const EmbreeSubdivisionShape*>(reference->shapes[0].get()), nullptr);
  // Its triangles are an estimate (each of the plane's 2 triangles 3/2 level^2, at level 2^6),
  // and they are all of the scene's primitives.
  const RefinementFigures& refinement = *built->figures.at(displacement_name("p")).refinement;
  EXPECT_EQ(refinement.triangles, 2u * 3u * 64u * 64u / 2u);
  EXPECT_EQ(refinement.bvh_bytes, built->scene->memory_bytes());
}

// A glTF cube written as quads split along their diagonals (tools/make_assets.py) is refined
// as six quads by Catmull-Clark by default (2 * 4^level triangles each); with scheme = "loop"
// as its twelve triangles.
TEST(DisplacementScene, GltfQuadsAreCatmullClarkCagesByDefault) {
  const std::string file = (test::source_dir() / "scenes/assets/textured_cube.gltf").string();
  auto scene = [&](const std::string& scheme) {
    return std::string(
               "format = 1\n[render]\nresolution = [16, 16]\n[camera]\n"
               "position = [0, 1, 4]\n[textures.h]\ntype = \"constant\"\n"
               "[objects.cube]\ntype = \"mesh\"\nfile = \"") +
           file + "\"\ndisplacement = { texture = \"h\", scale = 0.01, level = 2" + scheme + " }\n";
  };
  const auto quads = build_scene(load_scene_from_string(scene(""), "q.toml"), 1);
  EXPECT_EQ(quads->figures.at(displacement_name("cube")).extra_primitives, 6u * 2u * 16u - 6u);
  const auto loop = build_scene(load_scene_from_string(scene(", scheme = \"loop\""), "l.toml"), 1);
  EXPECT_EQ(loop->figures.at(displacement_name("cube")).extra_primitives, 12u * 16u - 12u);
}

// A solid texture displaces at the limit surface's points: in object space the plane moved
// sideways keeps its relief (the same heights at the same object points), in world space it
// moves through a fixed relief.
TEST(DisplacementScene, SolidHeightsAreReadAtTheSurfacePoints) {
  auto heights = [](const std::string& space, float shift) {
    const std::string scene =
        "format = 1\n[render]\nresolution = [16, 16]\n[camera]\n"
        "position = [0, 3, 3]\n[textures.h]\ntype = \"fbm\"\nspace = \"" +
        space +
        "\"\ntransform = { scale = 0.3 }\n[materials.m]\n"
        "type = \"diffuse\"\n[objects.p]\ntype = \"plane\"\n"
        "material = \"m\"\nsize = [2, 2]\ntransform = { translate = [" +
        std::to_string(shift) +
        ", 0, 0] }\ndisplacement = { texture = \"h\", scale = 0.1, "
        "level = 4 }\n";
    const auto built = build_scene(load_scene_from_string(scene, "s.toml"), 1);
    const auto& mesh = dynamic_cast<const MeshShape&>(*built->shapes.at(0)).mesh();
    std::vector<float> y;
    for (const glm::vec3& p : mesh.positions) y.push_back(p.y);
    std::sort(y.begin(), y.end());
    return y;
  };
  const std::vector<float> here = heights("object", 0.0f), moved = heights("object", 0.37f);
  ASSERT_EQ(here.size(), moved.size());
  float largest = 0.0f, difference = 0.0f;
  for (size_t i = 0; i < here.size(); ++i) {
    largest = std::max(largest, std::abs(here[i] - 0.05f));  // the relief about fbm's 0.5
    difference = std::max(difference, std::abs(here[i] - moved[i]));
  }
  EXPECT_GT(largest, 0.01f);  // there is a relief
  EXPECT_LT(difference, 1e-5f);
  const std::vector<float> world = heights("world", 0.0f), world_moved = heights("world", 0.37f);
  float world_difference = 0.0f;
  for (size_t i = 0; i < world.size(); ++i)
    world_difference = std::max(world_difference, std::abs(world[i] - world_moved[i]));
  EXPECT_GT(world_difference, 0.005f);
}

// compare's reference of a bump map is the displaced surface it imitates, refined below the
// pixels, without the bump.
TEST(DisplacementScene, BumpReferenceIsSubPixelDisplacement) {
  const SceneDesc scene = load_scene_from_string(sine_plane("bump"), "b.toml");
  bool declared = false;
  for (const Approximation& a : approximations(scene)) declared |= a.name == bump_name("m");
  EXPECT_TRUE(declared);
  const SceneDesc reference = to_reference(scene);
  EXPECT_TRUE(test::material_as<DiffuseMaterialDesc>(reference, "m").bump.texture.empty());
  const DisplacementDesc& displacement = reference.objects.at("p").displacement;
  EXPECT_EQ(displacement.texture, "h");
  EXPECT_EQ(displacement.scale, 0.05f);
  EXPECT_TRUE(displacement.sub_pixel);

  // Built, the plane is refined adaptively until its displaced edges project within a
  // quarter pixel in this camera, not to the scene's own level: finer than the level-6 the
  // scene asks for, and without a warning that the triangle cap coarsened it.
  const auto built = build_scene(reference, 1);
  const Figures& figures = built->figures.at(displacement_name("p"));
  DisplacementMap map{std::make_shared<SineTexture>(SineTexture::Wave{1.0f, 25.1327412f, 0.0f},
                                                    glm::vec2(1.0f), SineTexture::Filter::kPoint),
                      0.05f, 0};
  map.max_edge_pixels = kSubPixelEdge;
  const DisplacedMesh expected = displace(make_plane({2.0f, 2.0f}, 1), map, built->camera.get());
  EXPECT_EQ(figures.extra_primitives, expected.mesh.triangles.size() - 2);
  EXPECT_GT(figures.extra_primitives, refined_triangles(2, SubdivisionScheme::kLoop, 6));
  EXPECT_TRUE(figures.warnings.empty());

  const SceneDesc displaced = load_scene_from_string(sine_plane("displaced"), "d.toml");
  EXPECT_FALSE(displaced.objects.at("p").displacement.sub_pixel);
  EXPECT_TRUE(to_reference(displaced).objects.at("p").displacement.sub_pixel);
}

// An icosphere mesh (`tessellation`) has no uv to read a height at.
TEST(DisplacementScene, MeshesWithoutUvAreRefusedAtTheirDisplacementKey) {
  const std::string text = R"(format = 1
[textures.h]
type = "sine"
[materials.m]
type = "diffuse"
[objects.s]
type = "sphere"
material = "m"
tessellation = 1
displacement = { texture = "h" }
)";
  const SceneError e = test::scene_error(text, "s.toml");
  EXPECT_EQ(e.loc().line, 10);
  EXPECT_EQ(e.loc().column, 16);
  EXPECT_NE(e.message().find("object 's': displacement needs texture coordinates"),
            std::string::npos)
      << e.what();
}

}  // namespace
}  // namespace mapray
