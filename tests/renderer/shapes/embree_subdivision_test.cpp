// The Embree subdivision peer: heights move a flat cage outwards by their amount, hits carry
// the cage's uv and which side they are on, and edge levels follow the rule they name.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/core/camera.h"
#include "renderer/core/embree_scene.h"
#include "renderer/shapes/displaced_mesh.h"
#include "renderer/shapes/embree_subdivision.h"
#include "renderer/shapes/primitives.h"
#include "textures/constant_texture.h"

namespace mapray {
namespace {

TracedRay traced(glm::vec3 origin, glm::vec3 direction) {
  TracedRay t;
  t.ray.origin = origin;
  t.ray.direction = glm::normalize(direction);
  return t;
}

// The plane y = 0 (its cage's limit, flat), displaced by a constant 0.1: rays from above
// meet it at y = 0.1 on its outer side, rays from below at the same height on its inner side,
// with about the plane's uv (u along +x, v along +z) at the point.
TEST(EmbreeSubdivision, ConstantHeightMovesAFlatCageOutwards) {
  const PolygonMesh cage = welded_cage(make_plane({2.0f, 2.0f}, 1));
  EmbreeDisplacement displacement{std::make_shared<ConstantTexture>(glm::vec3(1.0f)), 0.1f, nullptr,
                                  0.0f};
  const EmbreeSubdivisionShape shape("p", glm::mat4(1.0f), cage, uniform_edge_levels(cage, 3),
                                     displacement);
  EmbreeDevice device(1);
  EmbreeScene scene(device);
  shape.add_to(scene);
  scene.commit();
  for (const float x : {-0.3f, 0.1f, 0.45f}) {
    for (const float above : {1.0f, -1.0f}) {
      TracedRay ray = traced({x, 5.0f * above, 0.2f}, {0.0f, -above, 0.0f});
      ASSERT_TRUE(scene.intersect(ray.ray, ray.record));
      SurfaceHit hit;
      shape.fill({&ray, 1}, kHitUv | kHitTangents, {&hit, 1});
      EXPECT_NEAR(hit.position.y, 0.1f, 1e-4f);
      EXPECT_EQ(hit.front_face, above > 0.0f);
      EXPECT_NEAR(hit.shading_normal.y, above, 1e-4f);  // facing the ray
      // Embree interpolates a hit's parameters linearly across its tessellated cell (8 a cage
      // edge here), which the limit's curved parametrisation departs from (measured 1.6e-3).
      EXPECT_NEAR(hit.uv.x, 0.5f * (x + 1.0f), 4e-3f);
      EXPECT_NEAR(hit.uv.y, 0.5f * (0.2f + 1.0f), 4e-3f);
    }
  }
}

TEST(EmbreeSubdivision, EdgeLevelsFollowTheirRule) {
  const PolygonMesh cage = welded_cage(make_plane({2.0f, 2.0f}, 1));
  for (float level : uniform_edge_levels(cage, 4)) EXPECT_EQ(level, 16.0f);
  const Camera camera(Camera::Projection::kPerspective,
                      CameraFrame::look_at({0, 2, 2}, {0, 0, 0}, {0, 1, 0}), 45.0f, 200, 200);
  const std::vector<float> levels = screen_edge_levels(cage, camera, 2.0f);
  ASSERT_EQ(levels.size(), cage.face_vertices.size());
  for (size_t i = 0; i < levels.size(); ++i) {
    const glm::vec3& a = cage.positions[size_t(cage.face_vertices[i])];
    const glm::vec3& b = cage.positions[size_t(cage.face_vertices[i % 3 == 2 ? i - 2 : i + 1])];
    EXPECT_EQ(levels[i], std::ceil(camera.projected_pixels(a, b) / 2.0f)) << i;
  }
}

}  // namespace
}  // namespace mapray
