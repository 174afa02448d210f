// Texgen: object-linear coordinates follow the object and ignore the camera, eye-linear ones
// follow the camera and ignore the object's transform, and the footprint goes through the
// same planes.
#include <gtest/gtest.h>

#include <memory>

#include <glm/gtc/matrix_transform.hpp>

#include "textures/linear/texgen_texture.h"

namespace mapray {
namespace {

// Reads back the uv and footprint it is asked at.
class UvProbe final : public Texture {
 public:
  void eval_rgb(std::span<const TextureQuery> queries, std::span<glm::vec3> out) const override {
    for (size_t i = 0; i < queries.size(); ++i) out[i] = glm::vec3(queries[i].uv, 0.0f);
    last_ = queries.empty() ? TextureQuery{} : queries.back();
  }
  size_t memory_bytes() const override { return 0; }
  mutable TextureQuery last_;
};

const glm::vec4 kS(2.0f, 0.0f, 0.0f, 0.5f), kT(0.0f, 0.0f, 1.0f, -1.0f);

TEST(Texgen, ObjectCoordinatesFollowTheObject) {
  auto probe = std::make_shared<UvProbe>();
  const TexgenTexture texgen(probe, TexgenTexture::Space::kObject, kS, kT, glm::mat4(1.0f));
  EXPECT_TRUE(texgen.uses_object_point());
  TextureQuery query;
  query.p_object = glm::vec3(0.25f, 7.0f, 3.0f);
  query.p = glm::vec3(100.0f, -4.0f, 2.0f);  // wherever the object's transform put it
  const glm::vec3 uv = texgen.eval(query);
  EXPECT_FLOAT_EQ(uv.x, 2.0f * 0.25f + 0.5f);
  EXPECT_FLOAT_EQ(uv.y, 3.0f - 1.0f);
  query.p = glm::vec3(-3.0f, 1.0f, 0.0f);  // the object moved: the same coordinates
  EXPECT_EQ(texgen.eval(query), uv);
  // The footprint in object space through the planes.
  query.dp_object_dx = glm::vec3(0.1f, 5.0f, 0.0f);
  query.dp_object_dy = glm::vec3(0.0f, 0.0f, 0.3f);
  texgen.eval(query);
  EXPECT_FLOAT_EQ(probe->last_.duv_dx.x, 0.2f);
  EXPECT_FLOAT_EQ(probe->last_.duv_dx.y, 0.0f);
  EXPECT_FLOAT_EQ(probe->last_.duv_dy.y, 0.3f);
}

TEST(Texgen, EyeCoordinatesFollowTheCamera) {
  auto probe = std::make_shared<UvProbe>();
  const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
  const TexgenTexture texgen(probe, TexgenTexture::Space::kEye, kS, kT, view);
  EXPECT_FALSE(texgen.uses_object_point());
  TextureQuery query;
  query.p = glm::vec3(0.25f, 0.0f, 1.0f);  // 4 in front of the camera: eye z = -4
  query.p_object = glm::vec3(9.0f);        // ignored
  glm::vec3 uv = texgen.eval(query);
  EXPECT_FLOAT_EQ(uv.x, 2.0f * 0.25f + 0.5f);
  EXPECT_FLOAT_EQ(uv.y, -4.0f - 1.0f);
  // The camera and the point moved together: the same eye coordinates.
  const glm::vec3 shift(3.0f, -1.0f, 2.0f);
  const TexgenTexture moved(probe, TexgenTexture::Space::kEye, kS, kT,
                            glm::lookAt(glm::vec3(0, 0, 5) + shift, shift, glm::vec3(0, 1, 0)));
  query.p += shift;
  uv = moved.eval(query);
  EXPECT_NEAR(uv.x, 1.0f, 1e-5f);
  EXPECT_NEAR(uv.y, -5.0f, 1e-5f);
  // Its footprint turned into the camera's frame: a step along world +x is one along eye +x.
  query.dp_dx = glm::vec3(0.1f, 0.0f, 0.0f);
  moved.eval(query);
  EXPECT_NEAR(probe->last_.duv_dx.x, 0.2f, 1e-6f);
  // A camera on +x looking back at the origin: its right is world -z, its view world -x.
  const TexgenTexture turned(probe, TexgenTexture::Space::kEye, kS, kT,
                             glm::lookAt(glm::vec3(5, 0, 0), glm::vec3(0), glm::vec3(0, 1, 0)));
  TextureQuery side;
  side.p = glm::vec3(1.0f, 0.5f, 0.25f);  // eye (-0.25, 0.5, -4)
  side.dp_dx = glm::vec3(0.0f, 0.0f, 0.1f);
  uv = turned.eval(side);
  EXPECT_NEAR(uv.x, 2.0f * -0.25f + 0.5f, 1e-5f);
  EXPECT_NEAR(uv.y, -4.0f - 1.0f, 1e-5f);
  EXPECT_NEAR(probe->last_.duv_dx.x, -0.2f, 1e-6f);
}

}  // namespace
}  // namespace mapray
