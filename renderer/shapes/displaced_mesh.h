// Displacement mapping (the lecture's "use the texture map to displace the geometry"): an
// object's triangle mesh is taken as a subdivision control cage, refined uniformly `level`
// times by OpenSubdiv (renderer/core/subdivision.h), every refined vertex moved onto the limit
// surface and then along the limit normal by scale * h(uv), with h a height texture read at
// the vertex's limit uv (a point lookup: the refinement, not a filter, decides the detail).
// The result is handed to Embree as an ordinary mesh; its shading normals are the displaced
// faces' normals averaged at each vertex (area-weighted), so that the refined surface shades
// smoothly and its silhouette is the displaced one. A mesh with tangents (a glTF file's, for
// its normal map) gets the displaced surface's own, generated from its uv (mesh.h).
//
// The cage: vertices at the same position are welded into one, uv stays per face corner, so a
// uv seam does not split the surface; a triangle whose corners weld together (no area) is
// left out. Every edge must be shared by at most two faces with opposite windings (a
// 2-manifold, possibly with boundary); anything else is refused.
// A vertex with several uv values (on a uv seam: a sphere's poles, a cylinder's rims) moves
// by the mean of their heights, so the seam stays closed.
// Known failure modes: uniform refinement spends triangles where the surface is flat as well;
// the limit surface of a coarse cage is smaller than the cage (a plane's is the same plane);
// across a uv seam a height that does not match itself is averaged (a ridge or step along the
// seam instead of a crack); and a height large against the surface's curvature or detail folds
// the surface over itself (reported as a warning with the number of folded triangles).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "renderer/core/camera.h"
#include "renderer/core/mesh.h"
#include "renderer/core/subdivision.h"
#include "renderer/shapes/adaptive_tessellation.h"
#include "textures/texture.h"

namespace mapray {

// The most triangles a displaced object may have (displace() refuses more).
inline constexpr size_t kMaxDisplacedTriangles = size_t(1) << 26;

struct DisplacementMap {
  DisplacementMap(std::shared_ptr<const Texture> height_texture, float height_scale, int levels,
                  SubdivisionScheme rules = SubdivisionScheme::kLoop,
                  float crease = kDefaultCreaseAngle)
      : height(std::move(height_texture)),
        scale(height_scale),
        level(levels),
        scheme(rules),
        crease_angle(crease) {}

  std::shared_ptr<const Texture> height;
  float scale = 1.0f;  // world units per unit of height
  int level = 4;
  SubdivisionScheme scheme = SubdivisionScheme::kLoop;
  // Cage edges whose faces meet at more than this (radians) stay sharp creases.
  float crease_angle = kDefaultCreaseAngle;
  // Above zero: instead of `level`, adaptive refinement until every displaced edge projects
  // to at most this many pixels (renderer/shapes/adaptive_tessellation.h).
  float max_edge_pixels = 0.0f;
  float flat_stretch = 1.0f;  // AdaptiveRule::flat_stretch
  // Adaptive refinement stops here (the triangles), or, with coarsen_to_fit, raises
  // max_edge_pixels until it fits (a reference's cap).
  size_t max_triangles = kMaxDisplacedTriangles;
  bool coarsen_to_fit = false;
  bool keep_undisplaced = false;  // also return the refined surface without the heights
  bool pair_quads = false;        // welded_cage's: quads where the mesh's indices pair up
  // A second height added to the first (a bump map's, in a reference), or null.
  std::shared_ptr<const Texture> bump_height;
  float bump_scale = 0.0f;
  // The mesh's world space to its object's, for heights read at object-space points (solid
  // textures).
  glm::mat4 object_from_world{1.0f};
};

struct DisplacedMesh {
  TriangleMesh mesh;
  TriangleMesh undisplaced;  // with DisplacementMap::keep_undisplaced: the same at zero height
  size_t cage_faces = 0;
  size_t folded_triangles = 0;   // whose displaced normal turned against the limit surface's
  double refine_s = 0.0;         // OpenSubdiv: topology, refinement, limit evaluation
  double displace_s = 0.0;       // heights, moved vertices, normals
  float max_edge_pixels = 0.0f;  // adaptive: the E it met (above the map's if coarsened)
};

// What is wrong with a cage or its heights, as a sentence without the object's name.
class DisplacementError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The reference's refinement: adaptive with every displaced edge in view within
// kSubPixelEdge pixels (adaptive_tessellation.h: out of view 8 times that, and edges a step or
// a steep slope stretches longer; coarser, with a warning, where it would pass
// kMaxSubPixelTriangles).
inline constexpr float kSubPixelEdge = 0.25f;
inline constexpr size_t kMaxSubPixelTriangles = size_t(1) << 23;

// How many triangles `level` makes of a triangle cage, and of one face of `face_size` corners.
double refined_triangles(size_t cage_triangles, SubdivisionScheme scheme, int level);
double refined_face_triangles(int face_size, SubdivisionScheme scheme, int level);

// The mesh (world space, with uvs) welded into a polygon cage with face-varying uv, its
// turning boundary vertices corners and its edges sharper than crease_angle creases. With
// pair_quads, two triangles in a row whose indices pair up ((a, b, c) then (b, a, d): a quad
// split along its diagonal, as exporters write quads) become one quad. Throws
// DisplacementError for a mesh without uv or one that is not a 2-manifold.
PolygonMesh welded_cage(const TriangleMesh& mesh, float crease_angle = kDefaultCreaseAngle,
                        bool pair_quads = false);
// Whether any two triangles in a row of the mesh pair up into a quad (welded_cage).
bool pairs_into_quads(const TriangleMesh& mesh);

// The displaced surface of the mesh; `camera` measures edges for map.max_edge_pixels. Throws
// DisplacementError as welded_cage does, for a height that is not finite, for a refinement
// beyond kMaxDisplacedTriangles.
DisplacedMesh displace(const TriangleMesh& mesh, const DisplacementMap& map,
                       const Camera* camera = nullptr);

}  // namespace mapray
