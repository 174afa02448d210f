// Embree's own Catmull-Clark subdivision surfaces with a displacement callback
// (`displacement.method = "embree_subdiv"`): the peer a user would pick instead of OpenSubdiv
// refinement (displaced_mesh.h), measured in the same sweep against the same reference.
//
// Method: the welded cage (displaced_mesh.h's welded_cage: creases and corners included) goes
// to Embree as RTC_GEOMETRY_TYPE_SUBDIVISION with infinitely sharp edge and vertex creases,
// corners pinned (RTC_SUBDIVISION_MODE_PIN_CORNERS), its face-varying uv as a second topology,
// and a tessellation level per face edge (the quads along it: 2^level for `level`, the edge's
// undisplaced length in pixels over E for `max_edge_pixels`, as adaptive_tessellation.h
// measures it). Embree tessellates while it builds the BVH and calls back to displace each
// point by the height at the uv it interpolates there, along the cage's vertex normals
// subdivided as the positions are (a vertex attribute on the vertex topology). Not along the
// limit normal Embree passes: its irregular patches disagree on it along shared edges, and a
// closed shell displaced along it cracks (a sphere's pole fan, most of all). A point on a
// patch's border is evaluated at the one (face, u, v) every patch sharing it uses
// (embree_patch_seams.h): Embree's own evaluations from each side differ in their last bits.
// Hits: the point and the normal are Embree's, the tessellated triangle's (flat across it, as
// Embree's own tutorials shade; the exact displaced normal by central differences of the
// displaced limit surface costs eight interpolations a hit).
// Known failure modes: Embree subdivides by Catmull-Clark only (a triangle cage becomes three
// quads a face first, as under scheme = "catmull-clark"); its levels see the undisplaced
// edges, so a height that stretches an edge is not refined further; texture footprints
// (duv_dx, duv_dy) are not filled, so textures on it are read at their finest level;
// triangles() is the undisplaced cage, for the techniques that extrude or project a surface;
// a height that is not finite displaces nothing (Embree's callback cannot report an error).
#pragma once

#include <embree3/rtcore.h>

#include <cmath>
#include <memory>
#include <vector>

#include "renderer/core/camera.h"
#include "renderer/core/shape.h"
#include "renderer/core/subdivision.h"
#include "renderer/shapes/embree_patch_seams.h"
#include "textures/texture.h"

namespace mapray {

struct EmbreeDisplacement {
  std::shared_ptr<const Texture> height;
  float scale = 1.0f;
  std::shared_ptr<const Texture> bump_height;  // a bump map's, added in a reference
  float bump_scale = 0.0f;
};

class EmbreeSubdivisionShape final : public Shape {
 public:
  // `cage`: welded triangles with uv (welded_cage); `levels`: one per face corner, the level
  // of the edge from that corner to the next.
  EmbreeSubdivisionShape(std::string object, const glm::mat4& world_from_object, PolygonMesh cage,
                         std::vector<float> levels, EmbreeDisplacement displacement);

  unsigned add_to(EmbreeScene& scene) const override;
  void fill(std::span<const TracedRay> rays, HitFields fields,
            std::span<SurfaceHit> hits) const override;
  std::shared_ptr<const TriangleMesh> triangles() const override { return cage_triangles_; }
  bool tessellated() const override { return true; }
  // triangles() is the cage, and the displaced surface is made inside Embree: no bound.
  float tessellation_error() const override { return INFINITY; }
  size_t memory_bytes() const override;

  // The displacement (world units) at a texture uv and the limit surface's world point there.
  float height_at(glm::vec2 uv, const glm::vec3& position) const;
  const PatchSeams& seams() const { return seams_; }

 private:
  void fill_one(const TracedRay& traced, HitFields fields, SurfaceHit& hit) const;

  PolygonMesh cage_;
  std::vector<float> levels_;
  EmbreeDisplacement displacement_;
  std::shared_ptr<const TriangleMesh> cage_triangles_;
  PatchSeams seams_;
  mutable RTCGeometry geometry_ = nullptr;  // the scene's, once added (for rtcInterpolate)
};

// The level of each face corner's edge: 2^level quads along every edge.
std::vector<float> uniform_edge_levels(const PolygonMesh& cage, int level);
// The level of each face corner's edge for edges of at most E pixels (measured undisplaced,
// on the film in view and 8 times coarser out of view), within Embree's 1..4096.
std::vector<float> screen_edge_levels(const PolygonMesh& cage, const Camera& camera,
                                      float max_edge_pixels);
// About how many triangles Embree tessellates the cage into at those levels: a quad is split
// by its edges' levels (about 2 level^2 triangles), another face of n corners into n quads
// first, each split by half its edges' levels (n/2 level^2).
double estimated_triangles(const PolygonMesh& cage, const std::vector<float>& levels);

}  // namespace mapray
