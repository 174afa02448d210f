// Uniform Catmull-Clark and Loop subdivision: counts from Euler's formula, the limit points
// given by the schemes' limit masks, and convergence towards them.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <utility>

#include "renderer/core/subdivision.h"

namespace mapray {
namespace {

size_t edge_count(const PolygonMesh& mesh) {
  std::set<std::pair<int, int>> edges;
  size_t first = 0;
  for (int size : mesh.face_sizes) {
    for (int i = 0; i < size; ++i) {
      const int a = mesh.face_vertices[first + i];
      const int b = mesh.face_vertices[first + (i + 1) % size];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
    first += size_t(size);
  }
  return edges.size();
}

// The volume enclosed by a closed mesh (divergence theorem over its triangles): positive when
// the faces wind counter-clockwise seen from outside.
double enclosed_volume(const PolygonMesh& mesh) {
  const TriangleMesh triangles = triangulate(mesh);
  double volume = 0.0;
  for (const glm::uvec3& t : triangles.triangles) {
    const glm::dvec3 a(triangles.positions[t.x]), b(triangles.positions[t.y]),
        c(triangles.positions[t.z]);
    volume += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return volume;
}

const glm::vec3 kLower(-1.0f), kUpper(1.0f);

TEST(Subdivision, BoxCageIsAClosedOutwardCube) {
  const PolygonMesh cage = box_cage(kLower, kUpper);
  EXPECT_EQ(cage.positions.size(), 8u);
  EXPECT_EQ(cage.face_count(), 6u);
  EXPECT_EQ(edge_count(cage), 12u);
  EXPECT_NEAR(enclosed_volume(cage), 8.0, 1e-12);
  EXPECT_EQ(triangulate(cage).triangles.size(), 12u);
}

TEST(Subdivision, CatmullClarkCubeCountsFollowEulersFormula) {
  const PolygonMesh cage = box_cage(kLower, kUpper);
  for (int level = 0; level <= 4; ++level) {
    const SubdivisionResult refined =
        subdivide_uniform(cage, SubdivisionScheme::kCatmullClark, level);
    const PolygonMesh& mesh = refined.mesh;
    // F = 6 * 4^k quads; each edge borders two of them, so E = 4F / 2 = 2F; a closed surface of
    // genus 0 has V - E + F = 2, so V = F + 2.
    const size_t faces = 6u << (2 * level);
    ASSERT_EQ(mesh.face_count(), faces) << "level " << level;
    EXPECT_TRUE(
        std::all_of(mesh.face_sizes.begin(), mesh.face_sizes.end(), [](int n) { return n == 4; }));
    EXPECT_EQ(edge_count(mesh), 2 * faces);
    EXPECT_EQ(mesh.positions.size(), faces + 2);
    EXPECT_EQ(refined.limit_positions.size(), mesh.positions.size());
    EXPECT_GT(enclosed_volume(mesh), 0.0);  // still wound outwards
  }
}

TEST(Subdivision, CatmullClarkCubeLimitPointsMatchTheLimitMask) {
  // Catmull-Clark's limit mask at a vertex of valence n weighs the vertex n / (n + 5), each
  // neighbour along an edge 4 / (n (n + 5)) and each vertex across a quad 1 / (n (n + 5)).
  // The corner (1, 1, 1) of the cube [-1, 1]^3 (n = 3; edge neighbours with one coordinate
  // -1, diagonal ones with two) goes to x = (9 + 4 * (-1 + 1 + 1) + (-1 - 1 + 1)) / 24 = 1/2,
  // and so do y and z. The centre of face x = 1 is a level-1 vertex of valence 4 with edge
  // neighbours at x = 3/4 (edge points) and diagonal ones at x = 5/9 (the moved corners), so
  // its limit has x = (16 + 4 * 4 * 3/4 + 4 * 5/9) / 36 = 68/81.
  const PolygonMesh cage = box_cage(kLower, kUpper);
  for (int level = 1; level <= 3; ++level) {
    const SubdivisionResult refined =
        subdivide_uniform(cage, SubdivisionScheme::kCatmullClark, level);
    float corner = 0.0f, face_centre = 0.0f;
    for (const glm::vec3& p : refined.limit_positions) {
      if (p.x == p.y && p.y == p.z) corner = std::max(corner, p.x);
      if (p.y == 0.0f && p.z == 0.0f) face_centre = std::max(face_centre, p.x);
    }
    EXPECT_NEAR(corner, 0.5f, 1e-6f) << "level " << level;
    EXPECT_NEAR(face_centre, 68.0f / 81.0f, 1e-6f) << "level " << level;
  }
}

TEST(Subdivision, RefinedVerticesStayInTheCageAndConvergeToTheLimit) {
  // Every refined vertex is a convex combination of the cage's, so it and its limit point lie
  // in the cube. The largest distance between a vertex and its limit point is a corner's at
  // level 0 (|(1, 1, 1) - (1/2, 1/2, 1/2)|), then shrinks as h^2 with the edge length h, which
  // halves per level: measured 0.87, 0.20, 0.048, 0.012, 0.0029, 0.00073 at levels 0..5.
  const PolygonMesh cage = box_cage(kLower, kUpper);
  float previous = 0.0f;
  for (int level = 0; level <= 5; ++level) {
    const SubdivisionResult refined =
        subdivide_uniform(cage, SubdivisionScheme::kCatmullClark, level);
    float worst = 0.0f;
    for (size_t v = 0; v < refined.mesh.positions.size(); ++v) {
      const glm::vec3& p = refined.mesh.positions[v];
      ASSERT_TRUE(glm::all(glm::lessThanEqual(glm::abs(p), glm::vec3(1.0f)))) << "level " << level;
      ASSERT_TRUE(
          glm::all(glm::lessThanEqual(glm::abs(refined.limit_positions[v]), glm::vec3(1.0f))));
      worst = std::max(worst, glm::distance(p, refined.limit_positions[v]));
    }
    if (level == 0) {
      EXPECT_NEAR(worst, glm::distance(glm::vec3(1.0f), glm::vec3(0.5f)), 1e-6f);  // a corner
    } else {
      EXPECT_LT(worst, previous / 3.0f) << "level " << level;
    }
    previous = worst;
  }
}

TEST(Subdivision, LoopOctahedronCountsFollowEulersFormula) {
  PolygonMesh octahedron;
  octahedron.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  octahedron.face_vertices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4,
                              2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  octahedron.face_sizes.assign(8, 3);
  ASSERT_GT(enclosed_volume(octahedron), 0.0);
  for (int level = 0; level <= 4; ++level) {
    const SubdivisionResult refined =
        subdivide_uniform(octahedron, SubdivisionScheme::kLoop, level);
    // F = 8 * 4^k triangles, E = 3F / 2, V = 2 + E - F = F / 2 + 2.
    const size_t faces = 8u << (2 * level);
    ASSERT_EQ(refined.mesh.face_count(), faces);
    EXPECT_EQ(edge_count(refined.mesh), 3 * faces / 2);
    EXPECT_EQ(refined.mesh.positions.size(), faces / 2 + 2);
    EXPECT_EQ(triangulate(refined.mesh).triangles.size(), faces);
  }
}

TEST(Subdivision, RejectsBadCages) {
  const PolygonMesh cube = box_cage(kLower, kUpper);
  EXPECT_THROW(subdivide_uniform(cube, SubdivisionScheme::kCatmullClark, -1),
               std::invalid_argument);
  EXPECT_THROW(subdivide_uniform(cube, SubdivisionScheme::kCatmullClark, kMaxSubdivisionLevel + 1),
               std::invalid_argument);
  EXPECT_THROW(subdivide_uniform(cube, SubdivisionScheme::kLoop, 1), std::invalid_argument);
  PolygonMesh bad = cube;
  bad.face_vertices[5] = 8;  // out of range
  EXPECT_THROW(subdivide_uniform(bad, SubdivisionScheme::kCatmullClark, 1), std::invalid_argument);
  bad = cube;
  bad.face_sizes.back() = 2;
  EXPECT_THROW(subdivide_uniform(bad, SubdivisionScheme::kCatmullClark, 1), std::invalid_argument);
}

}  // namespace
}  // namespace mapray
