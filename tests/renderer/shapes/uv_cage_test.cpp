// The analytic shapes' displacement cages: closed where the shape is, their uv the hits' own,
// and their zero-height limit surfaces close to the shapes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <tuple>
#include <utility>

#include "renderer/core/embree_scene.h"
#include "renderer/shapes/cylinder.h"
#include "renderer/shapes/displaced_mesh.h"
#include "renderer/shapes/primitives.h"
#include "renderer/shapes/sphere.h"
#include "tests/test_util.h"
#include "textures/constant_texture.h"
#include "textures/sine_texture.h"

namespace mapray {
namespace {

// How many faces of the welded cage share each undirected edge.
std::map<std::pair<int, int>, int> edge_uses(const PolygonMesh& cage) {
  std::map<std::pair<int, int>, int> uses;
  size_t first = 0;
  for (int size : cage.face_sizes) {
    for (int i = 0; i < size; ++i) {
      const int a = cage.face_vertices[first + i], b = cage.face_vertices[first + (i + 1) % size];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
    first += size_t(size);
  }
  return uses;
}

// Every cage vertex off the uv seams carries the uv a ray from outside hitting the shape there
// reads; `on_seam` says which other vertices have two uvs (a cylinder's rims).
template <typename OnSeam>
void expect_cage_uv_is_hit_uv(const Shape& shape, const TriangleMesh& cage, const glm::vec3& centre,
                              OnSeam&& on_seam) {
  EmbreeDevice device(1);
  EmbreeScene scene(device);
  shape.add_to(scene);
  scene.commit();
  int checked = 0;
  for (size_t v = 0; v < cage.positions.size(); v += 7) {
    const glm::vec2 uv = cage.uvs[v];
    if (uv.x < 0.01f || uv.x > 0.99f || uv.y < 0.01f || uv.y > 0.99f) continue;  // seams, poles
    const glm::vec3 target = cage.positions[v];
    if (on_seam(target)) continue;
    const glm::vec3 outward = glm::normalize(target - centre);
    TracedRay traced{Ray{target + 3.0f * outward, -outward}, {}, {}, {}};
    if (!scene.intersect(traced.ray, traced.record)) continue;
    SurfaceHit hit;
    shape.fill({&traced, 1}, kHitUv, {&hit, 1});
    if (glm::length(hit.position - target) > 1e-4f) continue;  // met another part first
    EXPECT_NEAR(hit.uv.x, uv.x, 1e-5f) << "vertex " << v;
    EXPECT_NEAR(hit.uv.y, uv.y, 1e-5f) << "vertex " << v;
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(UvCage, SphereCageIsClosedWithTheHitsUv) {
  const SphereShape sphere("ball", glm::mat4(1.0f), 1.5f);
  const std::shared_ptr<const TriangleMesh> cage = sphere.uv_cage();
  for (const auto& [edge, count] : edge_uses(welded_cage(*cage))) EXPECT_EQ(count, 2);
  expect_cage_uv_is_hit_uv(sphere, *cage, glm::vec3(0.0f), [](const glm::vec3&) { return false; });
  // The limit of its cage lies inside it, within 0.5% of the radius.
  const DisplacedMesh limit = displace(*cage, {std::make_shared<ConstantTexture>(glm::vec3(0.0f)),
                                               1.0f, 2, SubdivisionScheme::kLoop});
  for (const glm::vec3& p : limit.mesh.positions) {
    EXPECT_LE(glm::length(p), 1.5f * (1.0f + 1e-6f));
    EXPECT_GE(glm::length(p), 1.5f * 0.995f);
  }
}

// Every edge of the displaced mesh, its positions compared exactly, shared by two triangles.
void expect_watertight(const TriangleMesh& mesh) { EXPECT_EQ(test::open_edges(mesh), 0u); }

// A height that differs across the cages' own uv seams (the sphere's poles, where each pole
// triangle has its own u, and the cylinder's rims, where cap and side meet) moves each seam
// vertex once: the displaced surfaces stay closed.
TEST(UvCage, DisplacedAcrossTheSeamsStaysClosed) {
  const auto height = std::make_shared<SineTexture>(SineTexture::Wave{1.0f, 9.0f, 0.4f},
                                                    glm::vec2(1.0f), SineTexture::Filter::kPoint);
  const SphereShape sphere("ball", glm::mat4(1.0f), 1.0f);
  expect_watertight(displace(*sphere.uv_cage(), {height, 0.05f, 2}).mesh);
  const CylinderShape tube("tube", glm::mat4(1.0f), 0.5f, 2.0f, true);
  expect_watertight(displace(*tube.uv_cage(), {height, 0.05f, 2}).mesh);
}

TEST(UvCage, CylinderCageIsClosedWithTheHitsUvAndKeepsItsRims) {
  const float radius = 0.5f, height = 2.0f;
  const CylinderShape tube("tube", glm::mat4(1.0f), radius, height, true);
  const std::shared_ptr<const TriangleMesh> cage = tube.uv_cage();
  const PolygonMesh welded = welded_cage(*cage);
  for (const auto& [edge, count] : edge_uses(welded)) EXPECT_EQ(count, 2);
  EXPECT_EQ(welded.creases.size(), 2u * 64u);  // both rims, nothing else
  // The rims belong to a cap and to the side at once (two uvs): left out.
  expect_cage_uv_is_hit_uv(tube, *cage, glm::vec3(0.0f), [&](const glm::vec3& p) {
    return std::abs(std::abs(p.y) - 0.5f * height) < 1e-6f;
  });
  // Creased rims: the caps stay flat and the side stays within the radius.
  const DisplacedMesh limit = displace(*cage, {std::make_shared<ConstantTexture>(glm::vec3(0.0f)),
                                               1.0f, 2, SubdivisionScheme::kLoop});
  for (const glm::vec3& p : limit.mesh.positions) {
    EXPECT_LE(std::abs(p.y), 0.5f * height + 1e-5f);
    EXPECT_LE(std::hypot(p.x, p.z), radius * (1.0f + 1e-5f));
  }
}

// A constant height folds no shape, at any level, by either scheme: a convex or flat surface
// moved out along its normals only grows. (The sphere's cage had 64 triangles around each pole,
// where the limit surface turns saddle-shaped: 256 triangles folded at level 3 under Loop,
// 10,368 under Catmull-Clark.) Real folds are still counted (DisplacedMesh.FoldsAreCounted).
TEST(UvCage, AConstantHeightFoldsNoShape) {
  const SphereShape sphere("ball", glm::mat4(1.0f), 1.0f);
  const CylinderShape tube("tube", glm::mat4(1.0f), 1.0f, 2.0f, true);
  const std::pair<const char*, TriangleMesh> cages[] = {
      {"sphere", *sphere.uv_cage()},
      {"cylinder", *tube.uv_cage()},
      {"box", make_box(glm::vec3(1.0f), 2)},
      {"plane", make_plane(glm::vec2(2.0f), 2)}};
  const auto height = std::make_shared<ConstantTexture>(glm::vec3(1.0f));
  for (const auto& [name, cage] : cages) {
    for (const float scale : {0.02f, 0.2f}) {
      for (const int level : {2, 3, 4}) {
        SCOPED_TRACE(std::string(name) + " scale " + std::to_string(scale) + " level " +
                     std::to_string(level));
        EXPECT_EQ(displace(cage, {height, scale, level, SubdivisionScheme::kLoop}).folded_triangles,
                  0u);
        if (level < 4) {
          EXPECT_EQ(
              displace(cage, {height, scale, level, SubdivisionScheme::kCatmullClark})
                  .folded_triangles,
              0u);
        }
      }
    }
  }
}

}  // namespace
}  // namespace mapray
