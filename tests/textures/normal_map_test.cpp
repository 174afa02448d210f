// Normal maps: the stored tangent-space normal turned into world space in the hit's frame, and
// tangents generated from uv the way glTF defines them.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "renderer/core/mesh.h"
#include "renderer/shapes/primitives.h"
#include "textures/constant_texture.h"
#include "textures/normal_map.h"

namespace mapray {
namespace {

void expect_near(const glm::vec3& a, const glm::vec3& b, float tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

// The built-in plane faces +y with u along +x and v along +z: T = +x, and B = w (N x T) =
// w (-z) must point up the image, towards decreasing v (-z), so w = +1 (glTF's convention: a
// normal map's +y is up the image, where v = 0 is the top row).
TEST(NormalMap, GeneratedTangentsFollowGltfsFrame) {
  TriangleMesh plane = make_plane({2.0f, 2.0f}, 2);
  plane.normals.assign(plane.positions.size(), glm::vec3(0.0f, 1.0f, 0.0f));
  generate_tangents(plane);
  ASSERT_EQ(plane.tangents.size(), plane.positions.size());
  for (const glm::vec4& t : plane.tangents) {
    expect_near(glm::vec3(t), {1.0f, 0.0f, 0.0f}, 1e-6f);
    EXPECT_EQ(t.w, 1.0f);
  }
  // A mirror (x -> -x) turns the tangent with the surface and the bitangent's side with it.
  plane.transform(glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f)));
  for (const glm::vec4& t : plane.tangents) {
    expect_near(glm::vec3(t), {-1.0f, 0.0f, 0.0f}, 1e-6f);
    EXPECT_EQ(t.w, -1.0f);
  }
}

SurfaceHit tangent_frame_hit(bool from_above) {
  SurfaceHit hit;
  hit.shading_normal = hit.geometric_normal = {0.0f, from_above ? 1.0f : -1.0f, 0.0f};
  hit.front_face = from_above;
  hit.tangent = {1.0f, 0.0f, 0.0f, -1.0f};  // B = +z
  return hit;
}

// Stored (r, g, b) = (0.8, 0.5, 0.9): n = (0.6, 0, 0.8) in (T, B, N).
TEST(NormalMap, StoredNormalIsReadInTheTangentFrame) {
  const NormalMap map{std::make_shared<ConstantTexture>(glm::vec3(0.8f, 0.5f, 0.9f)), 1.0f};
  TextureQuery query;
  expect_near(mapped_normal(map, tangent_frame_hit(true), query), {0.6f, 0.8f, 0.0f}, 1e-6f);
  // Seen from below, the same surface normal, turned to the ray.
  expect_near(mapped_normal(map, tangent_frame_hit(false), query), {-0.6f, -0.8f, 0.0f}, 1e-6f);
  // scale multiplies x and y before normalising; green tilts along B.
  const NormalMap half{map.texture, 0.5f};
  expect_near(mapped_normal(half, tangent_frame_hit(true), query),
              glm::normalize(glm::vec3(0.3f, 0.8f, 0.0f)), 1e-6f);
  const NormalMap green{std::make_shared<ConstantTexture>(glm::vec3(0.5f, 0.8f, 0.9f)), 1.0f};
  expect_near(mapped_normal(green, tangent_frame_hit(true), query), {0.0f, 0.8f, 0.6f}, 1e-6f);
  // No tangent: the hit's own normal.
  SurfaceHit bare = tangent_frame_hit(true);
  bare.tangent = glm::vec4(0.0f);
  EXPECT_EQ(mapped_normal(map, bare, query), bare.shading_normal);
}

}  // namespace
}  // namespace mapray
