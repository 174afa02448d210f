// Shadow volumes: the region each occluder darkens, built as a closed triangle mesh, and a
// signed count of the mesh's faces crossed per shading point.
//
// Method (Crow 1977, "Shadow algorithms for computer graphics"; Heidmann 1991, stencil
// counting; z-fail: Carmack 2000, Everitt and Kilgard 2002, "Practical and robust stenciled
// shadow volumes"). build() turns each occluder into one Embree geometry of the technique's
// own scene, wound with outward normals:
//   front cap  the occluder's light-facing triangles, unchanged;
//   sides      every silhouette edge (light-facing triangle on one side only) extruded away
//              from the light into a quad (two triangles);
//   far cap    the light-facing triangles moved to the far distance, wound the other way.
// This is the union of one prism per light-facing triangle (walls shared by two prisms cancel),
// so its winding number at a point is the number of light-facing triangles between the point
// and the light. The classic far cap (the back-facing triangles moved away) bounds the same
// region for a closed mesh with the light outside it; this one is also closed for open meshes
// (a floor's volume is the space below it), and a light inside a closed mesh (a room) gets an
// empty volume rather than one filling the room. Light-facing: cross(b - a, c - a) points to
// the light's side of the triangle; an edge-on triangle (exactly 0) is not, its prism is empty.
// Edges are found after welding vertices closer than 1e-6 of the mesh's size, since scene
// meshes split vertices at creases (a box has 24).
//
// Far distance: directional lights move each vertex along the light direction to a plane past
// the scene bounds. Point, spot and rect lights move it along its ray from the light to a
// distance D, with D large enough that every far triangle (a flat chord of that sphere) stays
// 1.5 times farther than the farthest bounds corner. Rect lights use their centre: hard
// shadows, an approximation. Receivers beyond the far distance are lit.
//
// Counting: a crossing is +1 where the ray enters a volume (dot(direction, outward normal)
// < 0) and -1 where it leaves. W is taken at q, the origin an exact shadow ray starts from
// (spawn_origin in ray.h: spawn_offset along the geometric normal, to the light's side).
// Along the normal, not back along the eye ray, so that grazing views still clear the
// surface; to the light's side, not the eye's, so that both ask the same question of the same
// point: a light-facing face has q outside its own front cap, a face turned from the light has
// q inside its mesh, in the prisms of the faces in front of it. (Towards the eye, unlit faces
// at grazing light came out lit in a band offset / tan(angle) wide along silhouette edges.)
//   "zpass"  from view_origin to q: the count is W(q) - W(eye), right while the eye is in no
//            volume.
//   "zfail"  from q away from the eye to infinity; W(q) = -count: right wherever the eye is.
// Non-zero W: shadowed (0); zero: lit (1). A query is one all-hits traversal of the volume
// scene; ShadowQueryStats::rays counts exact shadow rays only and stays 0.
//
// Spheres are tessellated by shadow_sphere() (mesh.h): an icosahedron subdivided
// kShadowSphereLevel times, scaled so that the facets straddle the true sphere; its silhouette
// is within shadow_unit_sphere().tolerance * radius
// (about 1.4e-4 radius) of the true one, so cast shadows are that far off. A point on a
// sphere ignores its own sphere's volume and uses the exact test dot(p - centre, to light)
// < 0 instead: the facets would move its terminator by about sqrt(2 * tolerance) radians.
//
// Requires closed, consistently wound 2-manifold meshes. Only light-facing triangles are in
// the volume, so where light reaches the back of a triangle through a hole (a box with its
// lid off) the mesh casts nothing there. Meshes with boundary edges (one triangle), edges of
// more than two triangles, or two triangles wound the same way along an edge get a warning
// naming the object and the counts; their volume is built regardless.
//
// Known failure modes: z-pass with the eye inside a volume (in a shadow, or a view origin on
// a surface, as for mirror rays) offsets every count by the eye's winding number and inverts
// the shadows; edge-on ties: EmbreeScene::all_hits merges one volume's crossings at equal t,
// right for a ray through an edge two faces share (one crossing reported twice) but wrong for
// a ray that only grazes a fold (+1 and -1 merged into one), and Embree's triangle test is not
// watertight, so a ray exactly through an edge may miss both faces; occluder features thinner
// than spawn_offset; far triangles spanning nearly 180 degrees from a point light (a big floor
// with the light just above it) cap D at kMaxFarScale times the bounds and warn; cost grows
// with the volume faces a query crosses, and the long thin side quads make a poor BVH.
// settings.occluders names the objects that cast (empty: every object).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/core/mesh.h"
#include "shadows/shadow_settings.h"
#include "shadows/shadow_technique.h"

namespace mapray {

class ShadowVolume final : public ShadowTechnique {
 public:
  static constexpr float kMaxFarScale = 1.0e4f;  // cap on D, in farthest-corner distances

  explicit ShadowVolume(const ShadowSettings& settings);

  void build(const ShadowBuildContext& context) override;
  float visibility_at(const ShadingPoint& point, const LightSample& sample,
                      ShadowQueryStats& stats) const override;
  // The same, with the span's occlusion pre-tests (most points cross no volume face) traced as
  // packets and only the points whose ray meets a face counted one by one.
  void visibility(std::span<const ShadingPoint> points, std::span<const LightSample> samples,
                  std::span<float> visible, ShadowQueryStats& stats) const override;
  using ShadowTechnique::visibility;
  TechniqueStats stats() const override;
  bool is_reference() const override { return false; }
  bool uses_light_sample() const override { return false; }

  // The count the method measures at the point (W(q) above; for z-pass relative to the eye),
  // without the volume of the point's own exact surface (a sphere's), if it is on one.
  int crossing_count(const ShadingPoint& point) const;

 private:
  struct Volume {
    // The occluder, when it is a tessellated surface that answers self-shadowing exactly
    // (Shape::faces_away): its own points skip its volume and ask it instead.
    const Shape* exact = nullptr;
  };
  struct Light {
    bool directional = false;
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, -1.0f, 0.0f};
  };

  // Adds one occluder's volume; returns its triangle count and sets volume_id (its geometry
  // ID in the volume scene) when it is not empty.
  uint64_t add_volume(const TriangleMesh& mesh, const std::string& object, glm::vec3 lower,
                      glm::vec3 upper, unsigned& volume_id);
  // add_volume's steps, on the occluder's welded mesh (positions and triangles only).
  std::vector<bool> light_facing(const TriangleMesh& welded) const;  // by triangle
  // Point lights: D, from the light; directional: the far plane's offset along the direction.
  float far_distance(const TriangleMesh& welded, const std::vector<bool>& lit, glm::vec3 lower,
                     glm::vec3 upper, const std::string& object);
  float far_plane_offset(glm::vec3 lower, glm::vec3 upper) const;
  float far_radius(const TriangleMesh& welded, const std::vector<bool>& lit, glm::vec3 lower,
                   glm::vec3 upper, const std::string& object);
  // The nearest approach of a far triangle to the light, in units of D (at most 1).
  float nearest_far_approach(const TriangleMesh& welded, const std::vector<bool>& lit) const;
  glm::vec3 far_point(const glm::vec3& p, float far) const;  // p moved to far_distance()
  // Front cap, far cap and a side on each silhouette edge (a, b), directed as its
  // light-facing triangle walks it; wound outwards, zero-area triangles left out.
  TriangleMesh extrude(const TriangleMesh& welded, const std::vector<bool>& lit,
                       const std::vector<std::pair<unsigned, unsigned>>& silhouette,
                       float far) const;
  // The ray whose crossings make the point's count; false when there is none (a count of 0).
  bool counting_ray(const ShadingPoint& point, Ray& ray) const;
  // The signed count of the volume faces the ray crosses, but skip_geometry's (W as above).
  int crossings_along(const Ray& ray, unsigned skip_geometry) const;
  // The volume of the point's own exact surface, which its count leaves out; or kNone.
  unsigned skipped_volume(const ShadingPoint& point) const;
  // Whether that exact surface faces away from the light at the point (its own shadow).
  bool faces_away_exactly(const ShadingPoint& point) const;
  glm::vec3 to_light(const glm::vec3& p) const {
    return light_.directional ? -light_.direction : light_.position - p;
  }

  bool zfail_ = false;
  std::vector<std::string> occluders_;
  Light light_;
  std::unique_ptr<EmbreeScene> volumes_;
  std::vector<Volume> volume_info_;  // by volume geometry ID
  std::vector<unsigned> volume_of_;  // by scene geometry ID: volume geometry ID or none
  uint64_t extra_primitives_ = 0;
  std::vector<std::string> warnings_;
};

}  // namespace mapray
