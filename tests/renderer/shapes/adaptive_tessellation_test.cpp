// Adaptive refinement (`max_edge_pixels`): the limit surface evaluated at a face's parameters,
// a flat cage kept flat with its uv, edges measured in the camera, and a closed cage left
// closed where neighbouring units have different rates (no crack, no T-junction, no hole for
// rays aimed at the joins).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

#include <glm/gtc/constants.hpp>

#include "renderer/core/camera.h"
#include "renderer/core/embree_scene.h"
#include "renderer/core/limit_surface.h"
#include "renderer/shapes/adaptive_tessellation.h"
#include "renderer/shapes/displaced_mesh.h"
#include "renderer/shapes/primitives.h"
#include "renderer/shapes/sphere.h"
#include "tests/test_util.h"
#include "textures/constant_texture.h"
#include "textures/sine_texture.h"

namespace mapray {
namespace {

// A regular octahedron of radius 1 (closed, every vertex of valence 4: extraordinary under
// Loop), faces counter-clockwise seen from outside.
PolygonMesh octahedron() {
  PolygonMesh cage;
  cage.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  cage.face_vertices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  cage.face_sizes.assign(8, 3);
  return cage;
}

Camera camera_at(const glm::vec3& eye, const glm::vec3& target, int width = 200, int height = 200) {
  return Camera(Camera::Projection::kPerspective, CameraFrame::look_at(eye, target, {0, 1, 0}),
                45.0f, width, height);
}

// The corners of a face's parameter domain are its vertices' limit points, which uniform
// refinement at level 0 computes by OpenSubdiv's limit masks; the normals point outwards.
TEST(LimitSurface, FaceParametersRunFromTheFirstVertex) {
  const PolygonMesh cage = octahedron();
  const SubdivisionResult limit = subdivide_uniform(cage, SubdivisionScheme::kLoop, 0);
  const LimitSurface surface(cage, SubdivisionScheme::kLoop);
  const glm::vec2 corners[3] = {{0, 0}, {1, 0}, {0, 1}};
  for (int f = 0; f < 8; ++f) {
    for (int k = 0; k < 3; ++k) {
      const LimitPoint p = surface.evaluate(f, corners[k]);
      const glm::vec3& expected = limit.limit_positions[size_t(cage.face_vertices[3 * f + k])];
      EXPECT_NEAR(glm::length(p.position - expected), 0.0f, 1e-5f)
          << "face " << f << " corner " << k;
    }
    const LimitPoint centre = surface.evaluate(f, {1.0f / 3.0f, 1.0f / 3.0f});
    EXPECT_NEAR(glm::length(centre.normal), 1.0f, 1e-5f);
    EXPECT_GT(glm::dot(centre.normal, glm::normalize(centre.position)), 0.99f);
  }
  EXPECT_THROW(LimitSurface(box_cage({0, 0, 0}, {1, 1, 1}), SubdivisionScheme::kLoop),
               std::invalid_argument);
}

// A flat cage's limit is its plane, and uv stays the affine function of position the cage
// has (u along +x, v along +z on the built-in plane): the face parameters and the uv patches
// agree on every sample.
TEST(AdaptiveTessellation, ZeroHeightKeepsThePlaneAndItsUv) {
  const PolygonMesh cage = welded_cage(make_plane({2.0f, 2.0f}, 1));
  const LimitSurface surface(cage, SubdivisionScheme::kLoop);
  const Camera camera = camera_at({0.0f, 0.5f, 2.5f}, {0, 0, 0});
  AdaptiveRule rule;
  rule.max_edge_pixels = 4.0f;
  const LimitTessellation t = tessellate_adaptive(
      cage, surface, [](glm::vec2, const glm::vec3&) { return 0.0f; }, camera, rule);
  ASSERT_GT(t.triangles.size(), 100u);
  for (const glm::vec3& p : t.positions) {
    EXPECT_NEAR(p.y, 0.0f, 1e-6f);
    EXPECT_LE(std::abs(p.x), 1.0f + 1e-5f);
    EXPECT_LE(std::abs(p.z), 1.0f + 1e-5f);
  }
  for (size_t v = 0; v < t.uvs.size(); ++v) {
    const glm::vec3& p = t.positions[size_t(t.point_of[v])];
    EXPECT_NEAR(t.uvs[v].x, 0.5f * (p.x + 1.0f), 1e-5f);
    EXPECT_NEAR(t.uvs[v].y, 0.5f * (p.z + 1.0f), 1e-5f);
  }
}

// Seen at a grazing angle, the near part of a plane gets small triangles and the far part
// large ones: every edge in view within the rule (the zip's crossing edges may reach about
// 1.5 E), most within E itself, those out of view within kOutOfViewCoarsening times that, and
// far fewer triangles than the uniform level whose edges meet E as well.
TEST(AdaptiveTessellation, EdgesMeetTheRuleWithFewerTrianglesThanUniform) {
  const PolygonMesh cage = welded_cage(make_plane({8.0f, 8.0f}, 1));
  const LimitSurface surface(cage, SubdivisionScheme::kLoop);
  const Camera camera = camera_at({0.0f, 0.5f, 6.0f}, {0.0f, 0.0f, 0.0f}, 320, 240);
  const auto ridges = std::make_shared<SineTexture>(SineTexture::Wave{1.0f, 60.0f, 0.0f},
                                                    glm::vec2(1.0f), SineTexture::Filter::kPoint);
  auto height = [&](glm::vec2 uv, const glm::vec3& = {}) {
    TextureQuery q;
    q.uv = uv;
    return 0.02f * ridges->eval_scalar(q);
  };
  AdaptiveRule rule;
  rule.max_edge_pixels = 2.0f;
  const LimitTessellation t = tessellate_adaptive(cage, surface, height, camera, rule);
  // The edges of a tessellation as the rule measures them: in view (its margin, an eighth of
  // the width), projected on the film; out of view, at their distance.
  struct EdgeStats {
    size_t in_view = 0, within = 0, beyond_stitch = 0;
    float longest_out_of_view = 0.0f;
  };
  auto measure = [&](const std::vector<glm::uvec3>& triangles, auto&& moved) {
    EdgeStats stats;
    for (const glm::uvec3& tri : triangles) {
      for (int k = 0; k < 3; ++k) {
        const glm::vec3 a = moved(tri[k]), b = moved(tri[(k + 1) % 3]);
        if (!camera.may_see_segment(a, b, 40.0f)) {
          stats.longest_out_of_view =
              std::max(stats.longest_out_of_view, camera.segment_pixels(a, b));
          continue;
        }
        const float pixels = camera.projected_pixels(a, b);
        ++stats.in_view;
        stats.within += pixels <= rule.max_edge_pixels * 1.0001f;
        stats.beyond_stitch += pixels > 1.6f * rule.max_edge_pixels;
      }
    }
    return stats;
  };
  const EdgeStats adaptive = measure(t.triangles, [&](unsigned v) {
    const size_t p = size_t(t.point_of[v]);
    return t.positions[p] + height(t.uvs[v]) * t.normals[p];
  });
  // Measured: 91% within E, 0.9% beyond 1.6 E (stitches to the coarse edges just out of view,
  // and to edges that a grazing view foreshortens).
  const double within = double(adaptive.within) / double(adaptive.in_view);
  const double beyond = double(adaptive.beyond_stitch) / double(adaptive.in_view);
  EXPECT_GT(within, 0.9);
  EXPECT_LT(beyond, 0.02);
  EXPECT_LE(adaptive.longest_out_of_view, 1.6f * kOutOfViewCoarsening * rule.max_edge_pixels);

  // The uniform level that meets the rule as well: the first whose edges in view are as
  // often within E and as seldom beyond 1.6 E.
  DisplacementMap map{ridges, 0.02f, 0};
  for (int level = 4; level <= kMaxSubdivisionLevel; ++level) {
    map.level = level;
    const DisplacedMesh uniform = displace(make_plane({8.0f, 8.0f}, 1), map);
    const EdgeStats stats =
        measure(uniform.mesh.triangles, [&](unsigned v) { return uniform.mesh.positions[v]; });
    if (double(stats.within) < within * double(stats.in_view) ||
        double(stats.beyond_stitch) > beyond * double(stats.in_view))
      continue;
    // Measured: 26% of level 9's (the 25% is at equal error: `mapray sweep`).
    EXPECT_LT(double(t.triangles.size()), 0.5 * double(uniform.mesh.triangles.size()))
        << t.triangles.size() << " adaptive triangles against " << uniform.mesh.triangles.size()
        << " at level " << level;
    return;
  }
  ADD_FAILURE() << "no uniform level meets the rule as well as adaptive refinement";
}

// Of rays from the centre in every direction of a fine grid (0.35 degrees apart), how many
// miss the mesh: holes, since traversal is robust (a ray through a shared vertex or edge does
// not slip between the triangles' own tests).
size_t rays_missing(const TriangleMesh& mesh) {
  EmbreeDevice device(1);
  EmbreeScene scene(device);
  rtcSetSceneFlags(scene.handle(), rtcGetSceneFlags(scene.handle()) | RTC_SCENE_FLAG_ROBUST);
  scene.add_triangles(mesh);
  scene.commit();
  size_t missed = 0;
  const int columns = 1024, rows = 512;
  for (int i = 0; i < columns; ++i) {
    for (int j = 0; j < rows; ++j) {
      const float phi = 2.0f * glm::pi<float>() * (float(i) + 0.5f) / float(columns);
      const float theta = glm::pi<float>() * (float(j) + 0.5f) / float(rows);
      const glm::vec3 direction(std::sin(theta) * std::cos(phi), std::cos(theta),
                                std::sin(theta) * std::sin(phi));
      HitRecord hit;
      missed += !scene.intersect(Ray{glm::vec3(0.0f), direction}, hit);
    }
  }
  return missed;
}

// A sphere seen from close by, displaced by a height that differs across its uv seams: the
// side facing the camera is refined more than the side away from it, and where units of
// different rates meet the surface stays closed: every edge shared by two triangles, and rays
// from the centre in every direction of a fine grid hit it.
TEST(AdaptiveTessellation, ClosedCageStaysClosedWhereRatesDiffer) {
  const SphereShape sphere("ball", glm::mat4(1.0f), 1.0f);
  const auto height = std::make_shared<SineTexture>(SineTexture::Wave{1.0f, 9.0f, 0.4f},
                                                    glm::vec2(1.0f), SineTexture::Filter::kPoint);
  const Camera camera = camera_at({0.0f, 0.0f, 1.5f}, {0, 0, 0});
  // Under Catmull-Clark the triangle cage is refined into quads first.
  for (SubdivisionScheme scheme : {SubdivisionScheme::kLoop, SubdivisionScheme::kCatmullClark}) {
    SCOPED_TRACE(scheme == SubdivisionScheme::kLoop ? "Loop" : "Catmull-Clark");
    DisplacementMap map{height, 0.05f, 0, scheme};
    map.max_edge_pixels = 4.0f;
    const DisplacedMesh ball = displace(*sphere.uv_cage(), map, &camera);
    EXPECT_EQ(test::open_edges(ball.mesh), 0u);
    size_t near = 0, far = 0;
    for (const glm::uvec3& t : ball.mesh.triangles) {
      const float z =
          ball.mesh.positions[t.x].z + ball.mesh.positions[t.y].z + ball.mesh.positions[t.z].z;
      (z > 0.0f ? near : far) += 1;
    }
    // Measured 1.36 times as many under Loop, 1.18 under Catmull-Clark (every cage face gets at
    // least one unit's worth, and the quads made of the triangles are half again as many units).
    const double more = scheme == SubdivisionScheme::kLoop ? 1.3 : 1.15;
    EXPECT_GT(double(near), more * double(far)) << near << " facing the camera, " << far << " away";
    EXPECT_EQ(rays_missing(ball.mesh), 0u);  // the grid is finer than the near triangles
  }
}

// Where the surface is flat against its edges (a plane without height), flat_stretch lets
// them grow to that many times E: about its square fewer triangles, every edge in view still
// within the stitches' bound (twice flat_stretch E).
TEST(AdaptiveTessellation, FlatPartsGetLongerEdges) {
  const PolygonMesh cage = welded_cage(make_plane({2.0f, 2.0f}, 1));
  const LimitSurface surface(cage, SubdivisionScheme::kLoop);
  const Camera camera = camera_at({0.0f, 1.0f, 2.0f}, {0, 0, 0});
  AdaptiveRule strict;
  strict.max_edge_pixels = 1.0f;
  AdaptiveRule relaxed = strict;
  relaxed.flat_stretch = 8.0f;
  auto flat = [](glm::vec2, const glm::vec3&) { return 0.0f; };
  const LimitTessellation fine = tessellate_adaptive(cage, surface, flat, camera, strict);
  const LimitTessellation coarse = tessellate_adaptive(cage, surface, flat, camera, relaxed);
  EXPECT_LT(16 * coarse.triangles.size(), fine.triangles.size())
      << coarse.triangles.size() << " against " << fine.triangles.size();
  float longest = 0.0f;
  for (const glm::uvec3& tri : coarse.triangles) {
    for (int k = 0; k < 3; ++k) {
      const glm::vec3& a = coarse.positions[size_t(coarse.point_of[tri[k]])];
      const glm::vec3& b = coarse.positions[size_t(coarse.point_of[tri[(k + 1) % 3]])];
      if (camera.may_see_segment(a, b, 25.0f))
        longest = std::max(longest, camera.projected_pixels(a, b));
    }
  }
  EXPECT_LE(longest, 2.0f * relaxed.flat_stretch * relaxed.max_edge_pixels);  // measured 1.72
  EXPECT_GT(longest, 2.0f * relaxed.max_edge_pixels);
}

// No edge is split finer than uniform refinement at the rule's deepest level: asked for far
// too small an E, every unit is whole at that level's rate, with uniform refinement's count.
TEST(AdaptiveTessellation, NoFinerThanTheDeepestLevel) {
  const PolygonMesh cage = welded_cage(make_plane({2.0f, 2.0f}, 1));
  const LimitSurface surface(cage, SubdivisionScheme::kLoop);
  AdaptiveRule rule;
  rule.max_edge_pixels = 1e-3f;
  rule.max_level = 5;
  const LimitTessellation t = tessellate_adaptive(
      cage, surface, [](glm::vec2, const glm::vec3&) { return 0.0f; },
      camera_at({0.0f, 1.0f, 2.0f}, {0, 0, 0}), rule);
  EXPECT_EQ(double(t.triangles.size()), refined_triangles(2, SubdivisionScheme::kLoop, 5));
  EXPECT_EQ(t.positions.size(), size_t(33 * 33));  // the level's lattice, each point once
}

// The box's six quads with one split into two triangles, and the top face's outline creased:
// a mixed Catmull-Clark cage. (A crease that ends at a vertex, a dart, would make uniform
// refinement's limit masks miss the limit there by up to 1% of the box at level 2: its
// refined vertices converge to the patches' limit instead.)
PolygonMesh mixed_box() {
  PolygonMesh cage = box_cage({-1, -1, -1}, {1, 1, 1});
  cage.face_sizes = {4, 4, 4, 4, 4, 3, 3};
  cage.face_vertices.resize(20);  // the last quad, 4 5 7 6, as 4 5 7 and 4 7 6
  cage.face_vertices.insert(cage.face_vertices.end(), {4, 5, 7, 4, 7, 6});
  cage.creases = {{2, 6}, {6, 7}, {7, 3}, {3, 2}};  // the +y face's
  for (int v = 0; v < 8; ++v) cage.uvs.emplace_back(float(v & 1), float((v >> 1) & 1));
  cage.face_uvs = cage.face_vertices;
  return cage;
}

// The points of one set missing from another (none within `tolerance`).
size_t missing_points(const std::vector<glm::vec3>& points, const std::vector<glm::vec3>& in,
                      float tolerance) {
  size_t missing = 0;
  for (const glm::vec3& p : points) {
    missing += std::none_of(in.begin(), in.end(),
                            [&](const glm::vec3& q) { return glm::length(p - q) <= tolerance; });
  }
  return missing;
}

// A mixed cage refined once into quads has the cage's limit surface: refined uniformly one
// level less, it gives the cage's limit points, uv and all, creases included.
TEST(CatmullClarkQuads, KeepTheCagesLimitSurface) {
  const PolygonMesh cage = mixed_box();
  const PolygonMesh quads = catmull_clark_quads(cage);
  EXPECT_EQ(quads.face_count(), 5u * 4u + 2u * 3u);
  for (int size : quads.face_sizes) EXPECT_EQ(size, 4);
  EXPECT_EQ(quads.creases.size(), 4u * 2u);
  const SubdivisionResult expected = subdivide_uniform(cage, SubdivisionScheme::kCatmullClark, 3);
  const SubdivisionResult got = subdivide_uniform(quads, SubdivisionScheme::kCatmullClark, 2);
  ASSERT_EQ(got.limit_positions.size(), expected.limit_positions.size());
  EXPECT_EQ(missing_points(got.limit_positions, expected.limit_positions, 1e-5f), 0u);
  auto uv_points = [](const std::vector<glm::vec2>& uvs) {
    std::vector<glm::vec3> out;
    for (const glm::vec2& uv : uvs) out.emplace_back(uv, 0.0f);
    return out;
  };
  EXPECT_EQ(missing_points(uv_points(got.limit_uvs), uv_points(expected.limit_uvs), 1e-5f), 0u);
  const PolygonMesh box = box_cage({0, 0, 0}, {1, 1, 1});
  EXPECT_EQ(catmull_clark_quads(box).face_vertices, box.face_vertices);  // all quads: itself

  // An open cage keeps its corners: the two-triangle plane's diagonal ends, which two faces
  // share, are corners only because the cage says so (the other two by the boundary's rule),
  // and all four stay on the limit surface.
  const PolygonMesh plane = welded_cage(make_plane({2.0f, 2.0f}, 1));
  ASSERT_EQ(plane.corners.size(), 4u);
  const PolygonMesh plane_quads = catmull_clark_quads(plane);
  EXPECT_GE(plane_quads.corners.size(), 2u);
  const SubdivisionResult plane_expected =
      subdivide_uniform(plane, SubdivisionScheme::kCatmullClark, 3);
  const SubdivisionResult plane_got =
      subdivide_uniform(plane_quads, SubdivisionScheme::kCatmullClark, 2);
  EXPECT_EQ(missing_points(plane_got.limit_positions, plane_expected.limit_positions, 1e-5f), 0u);
  const std::vector<glm::vec3> square = {{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}};
  EXPECT_EQ(missing_points(square, plane_got.limit_positions, 1e-5f), 0u);
}

// Adaptive refinement under Catmull-Clark: a zero height leaves the limit surface (the unit
// lattice's corners are the limit points of uniform refinement at the unit level, one more
// for a cage refined into quads first), and a closed mixed cage stays closed.
TEST(AdaptiveTessellation, CatmullClarkKeepsTheLimitSurfaceAndStaysClosed) {
  const PolygonMesh cage = mixed_box();
  const PolygonMesh quads = catmull_clark_quads(cage);
  const LimitSurface surface(quads, SubdivisionScheme::kCatmullClark);
  const Camera camera = camera_at({0.5f, 1.0f, 4.0f}, {0, 0, 0});
  AdaptiveRule rule;
  rule.max_edge_pixels = 3.0f;
  const LimitTessellation t = tessellate_adaptive(
      quads, surface, [](glm::vec2, const glm::vec3&) { return 0.0f; }, camera, rule);
  const SubdivisionResult lattice =
      subdivide_uniform(cage, SubdivisionScheme::kCatmullClark, t.unit_level + 1);
  EXPECT_EQ(missing_points(lattice.limit_positions, t.positions, 1e-5f), 0u);
  EXPECT_GT(t.positions.size(), 4 * lattice.limit_positions.size());  // finer than the units

  TriangleMesh mesh;
  for (int point : t.point_of) mesh.positions.push_back(t.positions[size_t(point)]);
  mesh.triangles = t.triangles;
  EXPECT_EQ(test::open_edges(mesh), 0u);
}

TEST(AdaptiveTessellation, RefusesWhatItCannotRefine) {
  const TriangleMesh plane = make_plane({2.0f, 2.0f}, 64);  // 8192 triangles
  const Camera camera = camera_at({0.0f, 0.2f, 1.2f}, {0, 0, 0});
  DisplacementMap tiny{std::make_shared<ConstantTexture>(glm::vec3(0.0f)), 1.0f, 0};
  tiny.max_edge_pixels = 1e-3f;  // level 10 everywhere: 8.6 G triangles
  try {
    displace(plane, tiny, &camera);
    FAIL() << "a refinement beyond the triangle limit was accepted";
  } catch (const DisplacementError& e) {
    EXPECT_NE(std::string(e.what()).find("raise 'max_edge_pixels'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mapray
