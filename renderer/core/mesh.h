// An indexed triangle mesh in plain arrays, as handed to Embree and to shading.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

namespace mapray {

struct TriangleMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // per vertex, or empty (flat shading)
  std::vector<glm::vec2> uvs;      // per vertex, or empty (uv = 0)
  // Per vertex, or empty: a second uv set laying out a light map (glTF's TEXCOORD_1).
  std::vector<glm::vec2> lightmap_uvs;
  // Per vertex, or empty: the direction of increasing u (xyz, perpendicular to the normal) and,
  // in w (+1 or -1), the side of the bitangent B = w cross(N, T), which points up the image,
  // towards decreasing v (glTF's TANGENT: a normal map's +y is up, and v = 0 is the image's
  // top row). Normal maps are read in this frame.
  std::vector<glm::vec4> tangents;
  std::vector<glm::uvec3> triangles;

  size_t memory_bytes() const {
    return positions.size() * sizeof(glm::vec3) + normals.size() * sizeof(glm::vec3) +
           (uvs.size() + lightmap_uvs.size()) * sizeof(glm::vec2) +
           tangents.size() * sizeof(glm::vec4) + triangles.size() * sizeof(glm::uvec3);
  }
  // Applies a world-from-object matrix to positions, (inverse-transpose) normals and tangents
  // (w turns under a mirror).
  void transform(const glm::mat4& world_from_object);
};

// Tangents for a mesh with normals and uv that has none (a glTF file without TANGENT): per
// vertex, the u directions of its triangles summed (each weighted by its triangle's uv area),
// made perpendicular to the vertex normal, with w turning the bitangent against the summed v
// direction. A vertex whose
// triangles have no uv extent gets any tangent perpendicular to its normal.
void generate_tangents(TriangleMesh& mesh);

// A closed, welded, outward-wound unit sphere (a 2-manifold): an icosahedron whose faces are
// split in four `level` times, scaled so that its facets straddle the true sphere; every
// point of it lies within `tolerance` of radius 1 (level 5: 20480 triangles, 1.4e-4). For
// techniques that need triangles where the scene has an analytic sphere (extruded or
// projected shadows).
struct UnitSphereMesh {
  TriangleMesh mesh;
  float tolerance = 0.0f;
};
UnitSphereMesh unit_sphere_mesh(int level);

// What shadow techniques use for an analytic sphere: level kShadowSphereLevel, built once.
inline constexpr int kShadowSphereLevel = 5;
const UnitSphereMesh& shadow_unit_sphere();
// That sphere at `center` with `radius`, in world space.
TriangleMesh shadow_sphere(const glm::vec3& center, float radius);

}  // namespace mapray
