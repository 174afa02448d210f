// Embree's grid points on a patch border are named once, whichever patch gives them: a shared
// cage vertex, a point on a shared cage edge (each side's coordinates a few bits apart, the
// edge running the other way in the other face) and a point on the seam between two
// sub-patches of a triangle map to one (face, u, v); a point inside a patch stays as it is.
#include <gtest/gtest.h>

#include "renderer/shapes/embree_patch_seams.h"

namespace mapray {
namespace {

constexpr float kBits = 3e-7f;  // how far apart two patches' coordinates of one point may be

PolygonMesh mesh(std::vector<int> sizes, std::vector<int> vertices, int vertex_count) {
  PolygonMesh cage;
  cage.positions.resize(size_t(vertex_count));
  cage.face_sizes = std::move(sizes);
  cage.face_vertices = std::move(vertices);
  return cage;
}

void expect_same(const PatchPoint& a, const PatchPoint& b) {
  EXPECT_TRUE(a.shared && b.shared);
  EXPECT_EQ(a.face, b.face);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.v, b.v);
}

TEST(PatchSeams, TwoQuadsNameTheirSharedEdgeOnce) {
  // Face 0's edge 1 (vertex 1 to 2) is face 1's edge 3 (vertex 2 to 1).
  const PolygonMesh cage = mesh({4, 4}, {0, 1, 2, 3, 1, 4, 5, 2}, 6);
  const PatchSeams seams(cage, std::vector<float>(8, 4.0f));
  // A quarter of the way from vertex 1 to vertex 2, from each side.
  expect_same(seams.canonical(0, 1.0f - kBits, 0.25f + kBits),
              seams.canonical(1, kBits, 0.25f - kBits));
  // Vertex 1: face 0's (1, 0), face 1's (0, 0).
  expect_same(seams.canonical(0, 1.0f, kBits), seams.canonical(1, kBits, 0.0f));
  const PatchPoint inside = seams.canonical(1, 0.25f, 0.5f);
  EXPECT_FALSE(inside.shared);
  EXPECT_EQ(inside.face, 1u);
  EXPECT_EQ(inside.u, 0.25f);
  EXPECT_EQ(inside.v, 0.5f);
}

TEST(PatchSeams, TrianglesNameTheirEdgesAndSubPatchSeamsOnce) {
  // Face 0's edge 1 (vertex 1 to 2) is face 1's edge 0 (vertex 2 to 1). A triangle is three
  // sub-patches; sub-patch i sits at (2i + 0.5, 0.5).
  const PolygonMesh cage = mesh({3, 3}, {0, 1, 2, 2, 1, 3}, 4);
  const PatchSeams seams(cage, std::vector<float>(6, 8.0f));
  // A quarter of the way from vertex 1 to vertex 2: face 0's sub-patch 1 at (0.5, 0); face 1's
  // three quarters from vertex 2, on sub-patch 1's left side at (0, 0.5).
  expect_same(seams.canonical(0, 3.0f + kBits, 0.5f + kBits),
              seams.canonical(1, 2.5f - kBits, 1.0f - kBits));
  // The seam between face 0's sub-patches 0 and 1 (from the middle of edge 0 to the centre):
  // sub-patch 0's right side at 1/4, sub-patch 1's top at 1/4.
  expect_same(seams.canonical(0, 1.5f - kBits, 0.75f), seams.canonical(0, 2.75f + kBits, 1.5f));
  // The centre, from sub-patches 0 and 2.
  expect_same(seams.canonical(0, 1.5f, 1.5f), seams.canonical(0, 5.5f - kBits, 1.5f));
  // The middle of the shared edge: face 0's sub-patch 1 corner (1, 0), face 1's sub-patch 1
  // corner (0, 1).
  expect_same(seams.canonical(0, 3.5f, 0.5f), seams.canonical(1, 2.5f, 1.5f));
  EXPECT_FALSE(seams.canonical(0, 2.75f, 0.75f).shared);
}

}  // namespace
}  // namespace mapray
