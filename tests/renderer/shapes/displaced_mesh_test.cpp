// Displacement through OpenSubdiv: refinement counts, the undisplaced limit surface, heights
// along the outward normal, a closed cage staying closed, and the cages and heights refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include <glm/gtc/constants.hpp>

#include "renderer/core/camera.h"
#include "renderer/shapes/displaced_mesh.h"
#include "renderer/shapes/primitives.h"
#include "textures/constant_texture.h"
#include "textures/sine_texture.h"

namespace mapray {
namespace {

std::shared_ptr<const Texture> constant_height(float h) {
  return std::make_shared<ConstantTexture>(glm::vec3(h));
}

DisplacedMesh displaced_plane(std::shared_ptr<const Texture> height, float scale, int level,
                              SubdivisionScheme scheme = SubdivisionScheme::kLoop) {
  return displace(make_plane({2.0f, 2.0f}, 1), {std::move(height), scale, level, scheme});
}

TEST(DisplacedMesh, EachLevelSplitsEveryTriangleInFour) {
  for (int level = 0; level <= 4; ++level) {
    const DisplacedMesh loop = displaced_plane(constant_height(0.0f), 1.0f, level);
    EXPECT_EQ(loop.mesh.triangles.size(), size_t(2) << (2 * level)) << "Loop, level " << level;
    EXPECT_EQ(loop.cage_faces, 2u);
    // Catmull-Clark splits a triangle into three quads, then each quad into four.
    const DisplacedMesh cc =
        displaced_plane(constant_height(0.0f), 1.0f, level, SubdivisionScheme::kCatmullClark);
    const size_t quads = level == 0 ? 0 : 2 * 3 * (size_t(1) << (2 * (level - 1)));
    EXPECT_EQ(cc.mesh.triangles.size(), level == 0 ? 2u : 2 * quads) << "Catmull-Clark " << level;
  }
}

// A flat cage's limit surface is the plane itself, its outline the square (its turning
// boundary vertices are corners), and uv stays the affine map of the position.
TEST(DisplacedMesh, ZeroHeightGivesThePlaneWithItsUv) {
  for (SubdivisionScheme scheme : {SubdivisionScheme::kLoop, SubdivisionScheme::kCatmullClark}) {
    const DisplacedMesh flat = displaced_plane(constant_height(0.0f), 1.0f, 4, scheme);
    glm::vec3 lower(INFINITY), upper(-INFINITY);
    for (size_t v = 0; v < flat.mesh.positions.size(); ++v) {
      const glm::vec3& p = flat.mesh.positions[v];
      lower = glm::min(lower, p);
      upper = glm::max(upper, p);
      EXPECT_NEAR(p.y, 0.0f, 1e-6f);
      EXPECT_NEAR(flat.mesh.uvs[v].x, 0.5f * (p.x + 1.0f), 1e-5f);
      EXPECT_NEAR(flat.mesh.uvs[v].y, 0.5f * (p.z + 1.0f), 1e-5f);
      EXPECT_NEAR(flat.mesh.normals[v].y, 1.0f, 1e-5f);
    }
    EXPECT_NEAR(lower.x, -1.0f, 1e-6f);
    EXPECT_NEAR(upper.x, 1.0f, 1e-6f);
    EXPECT_NEAR(lower.z, -1.0f, 1e-6f);
    EXPECT_NEAR(upper.z, 1.0f, 1e-6f);
  }
}

// The plane's outward normal is +y (its triangles wind counter-clockwise seen from above),
// so a positive height raises it, by scale times the height.
TEST(DisplacedMesh, HeightsMoveAlongTheOutwardNormal) {
  const DisplacedMesh raised = displaced_plane(constant_height(0.5f), 0.1f, 2);
  for (const glm::vec3& p : raised.mesh.positions) EXPECT_NEAR(p.y, 0.05f, 1e-6f);
  EXPECT_EQ(raised.folded_triangles, 0u);
}

// A sine of amplitude a: the surface reaches scale * a where a vertex lands on a crest, and
// never beyond. Vertices are 2^-level apart in u, so the highest is within the sine's drop
// over half that spacing.
TEST(DisplacedMesh, SineSurfaceReachesItsAmplitude) {
  const float a = 1.0f, k = 2.0f * glm::pi<float>() * 4.0f, scale = 0.05f;
  const int level = 6;
  const auto sine = std::make_shared<SineTexture>(SineTexture::Wave{a, k, 0.0f}, glm::vec2(1.0f),
                                                  SineTexture::Filter::kPoint);
  const DisplacedMesh wavy = displaced_plane(sine, scale, level);
  float highest = -INFINITY, lowest = INFINITY;
  for (const glm::vec3& p : wavy.mesh.positions) {
    highest = std::max(highest, p.y);
    lowest = std::min(lowest, p.y);
  }
  const float spacing = std::ldexp(1.0f, -level);
  const float drop = scale * a * (1.0f - std::cos(0.5f * k * spacing));
  EXPECT_LE(highest, scale * a + 1e-6f);
  EXPECT_GE(highest, scale * a - drop - 1e-6f);
  EXPECT_GE(lowest, -scale * a - 1e-6f);
  EXPECT_LE(lowest, -scale * a + drop + 1e-6f);
}

// Every edge of a closed surface is shared by exactly two triangles (positions compared
// exactly): the box's six uv squares are welded into one closed cage, so refining it leaves
// no crack along the faces' seams.
TEST(DisplacedMesh, ClosedCageStaysClosed) {
  const DisplacedMesh box = displace(make_box({1.0f, 2.0f, 1.5f}, 1),
                                     {constant_height(0.0f), 1.0f, 3, SubdivisionScheme::kLoop});
  using Point = std::tuple<float, float, float>;
  std::map<Point, int> id;
  auto vertex = [&](unsigned v) {
    const glm::vec3& p = box.mesh.positions[v];
    return id.try_emplace({p.x, p.y, p.z}, int(id.size())).first->second;
  };
  std::map<std::pair<int, int>, int> uses;
  for (const glm::uvec3& t : box.mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = vertex(t[k]), b = vertex(t[(k + 1) % 3]);
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  for (const auto& [edge, count] : uses) EXPECT_EQ(count, 2);
  EXPECT_EQ(box.mesh.triangles.size(), 12u * 64u);
  // A box of 3 x 3 quads a face computes its shared edges' points once per face, and not to
  // the same bits: they weld within a millionth of its size into one closed cage all the same.
  const PolygonMesh cage = welded_cage(make_box({1.0f, 1.0f, 1.0f}, 3));
  // Welded: 2 x 2 inner points per face, 2 per edge, the 8 corners.
  EXPECT_EQ(cage.positions.size(), 6u * 4u + 12u * 2u + 8u);
}

// A mesh with a tangent frame (a normal-mapped glTF mesh) keeps one once displaced: the
// plane's, u along +x, whatever the height does to the surface.
TEST(DisplacedMesh, TangentsAreGeneratedForTheDisplacedSurface) {
  TriangleMesh plane = make_plane({2.0f, 2.0f}, 1);
  plane.normals.assign(plane.positions.size(), glm::vec3(0.0f, 1.0f, 0.0f));
  generate_tangents(plane);
  const DisplacedMesh flat = displace(plane, {constant_height(0.0f), 1.0f, 3});
  ASSERT_EQ(flat.mesh.tangents.size(), flat.mesh.positions.size());
  for (const glm::vec4& t : flat.mesh.tangents) {
    EXPECT_NEAR(t.x, 1.0f, 1e-5f);
    EXPECT_EQ(t.w, 1.0f);
  }
  EXPECT_TRUE(displaced_plane(constant_height(0.0f), 1.0f, 3).mesh.tangents.empty());
}

TEST(DisplacedMesh, RefusesWhatItCannotDisplace) {
  TriangleMesh no_uv = make_plane({1.0f, 1.0f}, 1);
  no_uv.uvs.clear();
  EXPECT_THROW(welded_cage(no_uv), DisplacementError);

  // Three triangles around one edge (a fin on a plane).
  TriangleMesh fin = make_plane({1.0f, 1.0f}, 1);
  const glm::uvec3 first = fin.triangles[0];
  fin.positions.push_back({0.0f, 1.0f, 0.0f});
  fin.uvs.push_back({0.5f, 0.5f});
  fin.triangles.push_back({first.x, first.y, unsigned(fin.positions.size() - 1)});
  try {
    welded_cage(fin);
    ADD_FAILURE() << "expected DisplacementError";
  } catch (const DisplacementError& e) {
    EXPECT_NE(std::string(e.what()).find("2-manifold"), std::string::npos) << e.what();
  }

  const auto infinite = std::make_shared<SineTexture>(SineTexture::Wave{INFINITY, 3.0f, 0.5f},
                                                      glm::vec2(1.0f), SineTexture::Filter::kPoint);
  EXPECT_THROW(displaced_plane(infinite, 1.0f, 1), DisplacementError);
}

TEST(DisplacedMesh, FoldsAreCounted) {
  // A height field over a plane never folds (each point moves along the same normal)...
  const auto steep = std::make_shared<SineTexture>(SineTexture::Wave{1.0f, 200.0f, 0.0f},
                                                   glm::vec2(1.0f), SineTexture::Filter::kPoint);
  EXPECT_EQ(displaced_plane(steep, 1.0f, 5).folded_triangles, 0u);
  // ...but a long box without creases (a rounded tube at the limit, curved across, flat
  // along) pushed inwards by more than its radius folds over across its length.
  const float no_creases = glm::pi<float>();
  const DisplacedMesh folded =
      displace(make_box({0.5f, 0.5f, 4.0f}, 1),
               {constant_height(1.0f), -1.0f, 3, SubdivisionScheme::kLoop, no_creases});
  EXPECT_GT(folded.folded_triangles, folded.mesh.triangles.size() / 4);
  // Pushed in by a tenth of its radius it does not, creased or not.
  for (float crease_angle : {no_creases, kDefaultCreaseAngle}) {
    const DisplacedMesh dented =
        displace(make_box({0.5f, 0.5f, 4.0f}, 1),
                 {constant_height(1.0f), -0.01f, 3, SubdivisionScheme::kLoop, crease_angle});
    EXPECT_EQ(dented.folded_triangles, 0u) << "crease angle " << crease_angle;
  }
}

}  // namespace
}  // namespace mapray
