// `type = "cylinder"`: an analytic circular cylinder around the object's y axis, centred at the
// origin; keys `radius`, `height` and `capped` (default true: flat discs close both ends; false:
// an open tube, whose inside shows). The transform's scale must be uniform. Intersected exactly
// (an Embree user geometry), with exact normals and their change across the footprint, like
// the sphere. The lecture's bump and displacement examples are a sphere and a cylinder.
//
// uv: on the side, u around the axis from the object's +x towards +z (a seam at u = 0) and v
// along it from the bottom (0) to the top (1); on a cap, u and v are the object's x and z
// mapped from [-radius, radius] to [0, 1].
// Techniques that need triangles get a 192-segment tessellation whose facets straddle the true
// surface (within 0.007% of the radius); open tubes are open meshes (shadow volumes warn).
#pragma once

#include <memory>

#include "renderer/core/shape.h"
#include "renderer/shapes/shape_desc.h"

namespace mapray {

// Rows of the displacement cage's side: quads about as tall as they are wide (64 around),
// at most 4096.
int cylinder_cage_rows(float radius, float height);

struct CylinderDesc final : ShapeDesc {
  float radius = 1.0f;
  float height = 2.0f;
  bool capped = true;

  void build(const ObjectDesc& object, ShapeSink& sink) const override;
  uint64_t estimated_cage_triangles() const override;
  static std::shared_ptr<const ShapeDesc> read(ShapeReading& reading);
};

class CylinderShape final : public Shape, private AnalyticSurface {
 public:
  // world_radius and world_height: the object's, times the (uniform) scale.
  CylinderShape(std::string object, const glm::mat4& world_from_object, float world_radius,
                float world_height, bool capped);

  unsigned add_to(EmbreeScene& scene) const override;
  void fill(std::span<const TracedRay> rays, HitFields fields,
            std::span<SurfaceHit> hits) const override;
  std::shared_ptr<const TriangleMesh> triangles() const override;
  bool tessellated() const override { return true; }
  float tessellation_error() const override;
  // 64 quads around by rows of about their width, and fans over the caps, with the hits' uv
  // (vertices on the surface).
  std::shared_ptr<const TriangleMesh> uv_cage() const override;
  // Closed (capped) cylinders are convex; open tubes see their own inside.
  bool knows_self_shadowing() const override { return capped_; }
  bool faces_away(const glm::vec3& p, const glm::vec3& d) const override;
  size_t memory_bytes() const override { return 0; }

  static constexpr int kSegments = 192;

 private:
  // AnalyticSurface
  void bounds(glm::vec3& lower, glm::vec3& upper) const override;
  int crossings(const Ray& ray, Crossing* out) const noexcept override;

  glm::vec3 local(const glm::vec3& v) const;  // in (e1, axis, e2) coordinates
  // The outward normal of the part nearest to p, a point on the surface.
  glm::vec3 outward_normal(const glm::vec3& p) const;
  void fill_one(const TracedRay& traced, HitFields fields, SurfaceHit& hit) const;

  glm::vec3 center_, axis_, e1_, e2_;  // e1, axis, e2: the object's x, y, z in the world
  float radius_, half_height_;
  bool capped_;
};

}  // namespace mapray
