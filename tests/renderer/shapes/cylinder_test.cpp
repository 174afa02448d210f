// The analytic cylinder against closed forms: where rays meet it (side, caps, the inside of an
// open tube), the hit's normal, uv and footprint, its tessellation (closed, outward, within its
// tolerance), exact shadow rays through it, shadow volumes over it, and its scene keys.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "renderer/integrator/integrator.h"
#include "renderer/pipeline/build.h"
#include "renderer/pipeline/scene_loader.h"
#include "renderer/shapes/cylinder.h"
#include "shadows/ray_shadow.h"
#include "shadows/shadow_volume.h"
#include "tests/shadows/shadow_test_scene.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

constexpr float kRadius = 0.5f, kHeight = 2.0f;

struct Traced {
  bool found = false;
  SurfaceHit hit;
};

// One upright cylinder (axis +y, centred at the origin) alone in a scene.
class CylinderScene {
 public:
  explicit CylinderScene(bool capped, const glm::mat4& world_from_object = glm::mat4(1.0f))
      : shape_(
            std::make_shared<CylinderShape>("tube", world_from_object, kRadius, kHeight, capped)) {
    shape_->add_to(scene_);
    scene_.commit();
  }
  Traced trace(const glm::vec3& origin, const glm::vec3& direction) const {
    Traced out;
    TracedRay traced{Ray{origin, glm::normalize(direction)}, {}, {}, {}};
    out.found = scene_.intersect(traced.ray, traced.record);
    if (out.found) shape_->fill({&traced, 1}, kHitUv | kHitTangents, {&out.hit, 1});
    return out;
  }
  const EmbreeScene& scene() const { return scene_; }
  const CylinderShape& shape() const { return *shape_; }

 private:
  EmbreeDevice device_{1};
  EmbreeScene scene_{device_};
  std::shared_ptr<CylinderShape> shape_;
};

void expect_vec_near(const glm::vec3& a, const glm::vec3& b, float tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(Cylinder, SideAndCapHitsHaveClosedFormPointNormalAndUv) {
  const CylinderScene s(true);
  // From +x at height 0.3: the side at x = R, u = 1/2 (atan2(0, R) = 0), v = (0.3 + 1) / 2.
  Traced side = s.trace({2.0f, 0.3f, 0.0f}, {-1.0f, 0.0f, 0.0f});
  ASSERT_TRUE(side.found);
  EXPECT_NEAR(side.hit.t, 2.0f - kRadius, 1e-6f);
  expect_vec_near(side.hit.position, {kRadius, 0.3f, 0.0f}, 1e-6f);
  expect_vec_near(side.hit.geometric_normal, {1, 0, 0}, 1e-6f);
  EXPECT_NEAR(side.hit.uv.x, 0.5f, 1e-6f);
  EXPECT_NEAR(side.hit.uv.y, 0.65f, 1e-6f);
  // dp/du runs once around (2 pi R), dp/dv along the height.
  expect_vec_near(side.hit.dpdu, {0.0f, 0.0f, glm::two_pi<float>() * kRadius}, 1e-5f);
  expect_vec_near(side.hit.dpdv, {0.0f, kHeight, 0.0f}, 1e-6f);
  // A quarter turn on, from +z: u = 3/4.
  Traced quarter = s.trace({0.0f, 0.0f, 3.0f}, {0.0f, 0.0f, -1.0f});
  ASSERT_TRUE(quarter.found);
  EXPECT_NEAR(quarter.hit.uv.x, 0.75f, 1e-6f);

  // From above: the top cap at y = H / 2, uv = 1/2 + (x, z) / 2R.
  Traced top = s.trace({0.1f, 5.0f, 0.2f}, {0.0f, -1.0f, 0.0f});
  ASSERT_TRUE(top.found);
  EXPECT_NEAR(top.hit.t, 4.0f, 1e-6f);
  expect_vec_near(top.hit.geometric_normal, {0, 1, 0}, 1e-6f);
  EXPECT_NEAR(top.hit.uv.x, 0.6f, 1e-6f);
  EXPECT_NEAR(top.hit.uv.y, 0.7f, 1e-6f);
  EXPECT_EQ(top.hit.dn_dx, glm::vec3(0.0f));  // flat

  // Past the rim, and above the top: misses.
  EXPECT_FALSE(s.trace({2.0f, 1.01f, 0.0f}, {-1.0f, 0.0f, 0.0f}).found);
  EXPECT_FALSE(s.trace({0.51f, 5.0f, 0.0f}, {0.0f, -1.0f, 0.0f}).found);
}

TEST(Cylinder, OpenTubeShowsItsInsideAndNoCaps) {
  const CylinderScene s(false);
  // Straight down the axis: nothing to hit.
  EXPECT_FALSE(s.trace({0.1f, 5.0f, 0.2f}, {0.0f, -1.0f, 0.0f}).found);
  // Slanting in through the open top: the inner wall, its normal turned to face the ray.
  const glm::vec3 origin(0.0f, 3.0f, 0.0f), direction = glm::normalize(glm::vec3(1, -4, 0));
  Traced inside = s.trace(origin, direction);
  ASSERT_TRUE(inside.found);
  expect_vec_near(inside.hit.position, {kRadius, 1.0f, 0.0f}, 1e-5f);
  expect_vec_near(inside.hit.geometric_normal, {-1, 0, 0}, 1e-6f);
  EXPECT_LT(glm::dot(inside.hit.geometric_normal, direction), 0.0f);
}

TEST(Cylinder, TransformPlacesAndTurnsIt) {
  // Lying along world x (rotated -90 degrees about z), moved to (0, 2, 0), scaled by 2.
  glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(0, 2, 0));
  m = glm::rotate(m, -glm::half_pi<float>(), glm::vec3(0, 0, 1));
  m = glm::scale(m, glm::vec3(2.0f));
  // The shape takes world sizes: the scene's radius and height times the scale.
  EmbreeDevice device(1);
  EmbreeScene scene(device);
  CylinderShape shape("tube", m, 2.0f * kRadius, 2.0f * kHeight, true);
  shape.add_to(scene);
  scene.commit();
  // Down onto it from above: the side's top at y = 2 + 2R, within the length |x| <= H.
  for (float x : {-1.9f, 0.0f, 1.9f}) {
    TracedRay traced{Ray{{x, 10.0f, 0.0f}, {0, -1, 0}}, {}, {}, {}};
    ASSERT_TRUE(scene.intersect(traced.ray, traced.record)) << x;
    EXPECT_NEAR(traced.record.t, 10.0f - (2.0f + 2.0f * kRadius), 1e-5f) << x;
  }
  TracedRay beyond{Ray{{2.1f, 10.0f, 0.0f}, {0, -1, 0}}, {}, {}, {}};
  EXPECT_FALSE(scene.intersect(beyond.ray, beyond.record));
  // Along its axis from +x: the cap at x = H.
  TracedRay along{Ray{{5.0f, 2.0f, 0.1f}, {-1, 0, 0}}, {}, {}, {}};
  ASSERT_TRUE(scene.intersect(along.ray, along.record));
  EXPECT_NEAR(along.record.t, 5.0f - kHeight, 1e-5f);
}

TEST(Cylinder, AllHitsAndOcclusionSeeItLikeAnyGeometry) {
  const CylinderScene capped(true), open(false);
  std::vector<HitRecord> hits;
  const Ray across{{2.0f, 0.0f, 0.0f}, {-1.0f, 0.0f, 0.0f}};
  capped.scene().all_hits(across, hits);
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_NEAR(hits[0].t, 2.0f - kRadius, 1e-6f);
  EXPECT_NEAR(hits[1].t, 2.0f + kRadius, 1e-6f);
  const Ray down_axis{{0.0f, 5.0f, 0.0f}, {0.0f, -1.0f, 0.0f}};
  capped.scene().all_hits(down_axis, hits);
  EXPECT_EQ(hits.size(), 2u);  // both caps
  open.scene().all_hits(down_axis, hits);
  EXPECT_EQ(hits.size(), 0u);
  // Occlusion honours the interval: stopping short of the side is not occluded.
  EXPECT_TRUE(capped.scene().occluded(across));
  EXPECT_FALSE(capped.scene().occluded(Ray{{2.0f, 0.0f, 0.0f}, {-1.0f, 0.0f, 0.0f}, 0.0f, 1.4f}));
}

// Closed and outward: every edge is shared by exactly two triangles, the enclosed volume (sum of
// signed tetrahedra) is pi R^2 h to the tessellation's accuracy, and every vertex lies within
// the tolerance of the surface.
TEST(Cylinder, TessellationIsClosedOutwardAndWithinTolerance) {
  const CylinderScene s(true);
  const std::shared_ptr<const TriangleMesh> mesh = s.shape().triangles();
  std::map<std::pair<unsigned, unsigned>, int> edges;
  double volume = 0.0;
  for (const glm::uvec3& t : mesh->triangles) {
    for (int k = 0; k < 3; ++k) {
      const unsigned a = t[k], b = t[(k + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
    const glm::dvec3 p0 = mesh->positions[t.x], p1 = mesh->positions[t.y],
                     p2 = mesh->positions[t.z];
    volume += glm::dot(p0, glm::cross(p1, p2)) / 6.0;
  }
  for (const auto& [edge, count] : edges) ASSERT_EQ(count, 2) << edge.first << "-" << edge.second;
  const double exact = glm::pi<double>() * kRadius * kRadius * kHeight;
  EXPECT_NEAR(volume, exact, 1e-4 * exact);
  // Vertices at R (1 + e), chords down to R (1 - e): e = (1 - cos(pi/N)) / (1 + cos(pi/N)).
  const double c = std::cos(glm::pi<double>() / CylinderShape::kSegments);
  const double tolerance = (1.0 - c) / (1.0 + c);
  EXPECT_LT(tolerance, 7e-5);
  for (const glm::vec3& p : mesh->positions) {
    const double rho = std::hypot(double(p.x), double(p.z));
    if (rho > 0.0) {
      EXPECT_NEAR(rho, kRadius * (1.0 + tolerance), 1e-6);
    }
  }
  EXPECT_EQ(CylinderScene(false).shape().triangles()->triangles.size(),
            2u * CylinderShape::kSegments);  // the side only
}

// Under a light straight above, a floor point is in the cylinder's shadow exactly when it lies
// under the disc: exact rays through the analytic surface, and shadow volumes over its
// tessellation agree with them; an open tube is an open mesh, and the volume says so.
TEST(Cylinder, ShadowsFollowTheDisc) {
  test::ShadowTestScene s;
  s.add_floor(20.0f);
  const unsigned tube = s.add(std::make_shared<CylinderShape>(
      "tube", glm::translate(glm::mat4(1.0f), glm::vec3(0, 2, 0)), kRadius, kHeight, true));
  s.scene.commit();
  const ShadowLight light = test::directional_light({0.0f, -1.0f, 0.0f});
  RayShadow rays;
  rays.build(s.context(light));
  ShadowQueryStats stats;
  int checked = 0;
  for (float x = -0.7f; x <= 0.7f; x += 0.05f) {
    for (float z = -0.7f; z <= 0.7f; z += 0.05f) {
      const float rho = std::hypot(x, z);
      if (std::abs(rho - kRadius) < 1e-3f) continue;
      const glm::vec3 p(x, 0.0f, z);
      const ShadingPoint point = test::shading_point(p, {0, 1, 0});
      const float v = rays.visibility(point, test::light_sample(light, p), stats);
      EXPECT_EQ(v, rho < kRadius ? 0.0f : 1.0f) << x << "," << z;
      ++checked;
    }
  }
  EXPECT_GT(checked, 700);

  ShadowVolume volume(ShadowSettings{});
  volume.build(s.context(light));
  const std::vector<ShadingPoint> points =
      test::camera_points(s, {3.0f, 4.0f, 5.0f}, {0.0f, 1.0f, 0.0f}, 50.0f, 120);
  const test::Tally t = test::tally_against_rays(volume, s, light, points);
  test::figure("capped cylinder under shadow volumes: %d points, %d ray-shadowed, %d mismatched",
               t.points, t.ray_shadowed, t.false_shadow + t.false_lit);
  EXPECT_GT(t.ray_shadowed, 100);
  EXPECT_LE(t.mismatch(), 1e-3);
  // The tube's own lit and dark sides come from its exact self-shadowing test.
  EXPECT_TRUE(s.shapes[tube]->knows_self_shadowing());

  test::ShadowTestScene open;
  open.add(std::make_shared<CylinderShape>("tube", glm::mat4(1.0f), kRadius, kHeight, false));
  open.scene.commit();
  ShadowVolume open_volume(ShadowSettings{});
  open_volume.build(open.context(light));
  ASSERT_EQ(open_volume.stats().warnings.size(), 1u);
  EXPECT_NE(open_volume.stats().warnings[0].find("'tube'"), std::string::npos)
      << open_volume.stats().warnings[0];
}

// Through the scene file: keys, defaults, and the integrator's footprint against finite
// differences of neighbouring pixels' hits on the side.
TEST(Cylinder, SceneKeysAndFootprint) {
  const char* scene = R"(
format = 1
[render]
resolution = [160, 120]
spp = 1
[camera]
position = [0, 1, 4]
look_at = [0, 0.5, 0]
fov = 40
[textures.checker]
type = "checkerboard"
uv_scale = [8, 4]
[materials.board]
type = "diffuse"
albedo = "checker"
[objects.tube]
type = "cylinder"
material = "board"
radius = 0.6
height = 1.5
transform = { translate = [0, 0.75, 0] }
)";
  const SceneDesc desc = load_scene_from_string(scene, "tube.toml");
  const CylinderDesc& keys = desc.objects.at("tube").shape_as<CylinderDesc>();
  EXPECT_FLOAT_EQ(keys.radius, 0.6f);
  EXPECT_FLOAT_EQ(keys.height, 1.5f);
  EXPECT_TRUE(keys.capped);
  EXPECT_FALSE(load_scene_from_string(scene, "tube.toml", {{"objects.tube.capped", "false"}})
                   .objects.at("tube")
                   .shape_as<CylinderDesc>()
                   .capped);

  const std::unique_ptr<BuiltScene> built = build_scene(desc, 1);
  const Integrator integrator(*built);
  auto probe = [&](float x, float y) {
    SurfaceHit hit;
    const Ray ray = built->camera->generate(x, y);
    EXPECT_TRUE(integrator.intersect(ray, built->camera->differential(x, y), RayCone{}, hit));
    return hit;
  };
  // Left of the centre line, on the side: away from the seam (u = 0 at -x) and the rims.
  for (glm::vec2 pixel : {glm::vec2(70.5f, 70.5f), glm::vec2(95.5f, 60.5f)}) {
    const SurfaceHit c = probe(pixel.x, pixel.y), l = probe(pixel.x - 1, pixel.y),
                     r = probe(pixel.x + 1, pixel.y), u = probe(pixel.x, pixel.y - 1),
                     d = probe(pixel.x, pixel.y + 1);
    auto near = [](auto a, auto b, const char* what) {
      const float scale = std::max(glm::length(a), glm::length(b));
      EXPECT_LE(glm::length(a - b), 2e-2f * scale + 1e-7f) << what;
    };
    near(c.dp.dp_dx, 0.5f * (r.position - l.position), "dp/dx");
    near(c.dp.dp_dy, 0.5f * (d.position - u.position), "dp/dy");
    near(c.duv_dx, 0.5f * (r.uv - l.uv), "duv/dx");
    near(c.duv_dy, 0.5f * (d.uv - u.uv), "duv/dy");
    near(c.dn_dx, 0.5f * (r.shading_normal - l.shading_normal), "dn/dx");
  }
}

}  // namespace
}  // namespace mapray
