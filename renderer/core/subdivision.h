// Uniform subdivision surfaces through OpenSubdiv (Far): a polygon control cage refined `level`
// times by Catmull-Clark (any faces in, quads out) or Loop (triangles in and out), with every
// refined vertex also projected onto the limit surface. The start of displacement mapping: the
// refined mesh is what a displacement map moves, the limit points and the level are what it is
// measured against.
//
// Method: Far::TopologyRefinerFactory builds the cage's topology (interior edges smooth,
// boundary corners kept sharp; uv as a face-varying channel), TopologyRefiner::RefineUniform
// splits every face `level` times, PrimvarRefiner::Interpolate (and InterpolateFaceVarying)
// carries the positions (and uvs) down the levels, and PrimvarRefiner::Limit (and
// LimitFaceVarying) evaluates the limit surface, its tangents and its uv at the last level's
// vertices.
// Known failure modes: uniform refinement multiplies the faces by 4 per level whether or not
// the surface curves there (adaptive refinement is not done here), and the refined vertices
// lie inside the cage's convex hull, so a coarse level shrinks the object (a cube's corners
// move in by a quarter of its size at the limit).
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/core/mesh.h"

namespace mapray {

// Faces of any number of vertices (three or more), listed one after another, counter-clockwise
// seen from outside.
struct PolygonMesh {
  std::vector<glm::vec3> positions;
  std::vector<int> face_sizes;     // vertices of each face
  std::vector<int> face_vertices;  // face 0's vertex indices, then face 1's, ...
  // Optional texture coordinates per face corner (face-varying: a vertex on a uv seam has one
  // value on each side): face_uvs[i] indexes uvs for the corner face_vertices[i]. Both empty:
  // no uv.
  std::vector<glm::vec2> uvs;
  std::vector<int> face_uvs;
  // Vertices kept as sharp corners (infinitely sharp), besides the boundary's own corners of
  // one face: where a boundary turns, so that a flat cage's outline stays as it is.
  std::vector<int> corners;
  // Edges kept as infinitely sharp creases, as vertex pairs: where the cage folds (a box's
  // edges, a cylinder's rims), so that the limit surface keeps the fold.
  std::vector<std::pair<int, int>> creases;

  size_t face_count() const { return face_sizes.size(); }
  size_t memory_bytes() const {
    return positions.size() * sizeof(glm::vec3) +
           (face_sizes.size() + face_vertices.size() + face_uvs.size()) * sizeof(int) +
           uvs.size() * sizeof(glm::vec2);
  }
};

enum class SubdivisionScheme { kCatmullClark, kLoop };

// Where two cage faces meet at a sharper angle than this, their edge is a crease (what
// displacement maps use, renderer/shapes/displaced_mesh.h): a box stays a box and a cylinder
// keeps its rims, while a sphere's cage (faces 6 degrees apart) rounds off.
inline constexpr float kDefaultCreaseAngle = 0.5235988f;  // 30 degrees

// The deepest level accepted: a cube at level 10 is already 6.3 M quads.
inline constexpr int kMaxSubdivisionLevel = 10;

struct SubdivisionResult {
  PolygonMesh mesh;  // the cage refined `level` times (uv too, if any)
  // Each vertex of `mesh` moved onto the limit surface by OpenSubdiv's limit masks, which
  // next to a dart (a crease that ends at a vertex) miss it by 1-2% of the refined faces' size
  // (measured on a box; the refined vertices converge to limit_surface.h's limit there).
  std::vector<glm::vec3> limit_positions;
  // The limit surface's unit normal there (from its two limit tangents; on a crease or at a
  // corner the mean of the faces around it), on the side the faces wind counter-clockwise
  // around; zero where it vanishes.
  std::vector<glm::vec3> limit_normals;
  std::vector<glm::vec2> limit_uvs;  // each of mesh.uvs at the limit
};

// Refines `cage` uniformly. uv is interpolated like the positions (smooth, corners of the uv
// boundary kept), so that on a flat cage it stays an affine function of the position. Throws
// std::invalid_argument for a level outside 0..kMaxSubdivisionLevel, a face of fewer than
// three vertices, vertex or uv indices out of range, or a face that is not a triangle under
// Loop.
SubdivisionResult subdivide_uniform(const PolygonMesh& cage, SubdivisionScheme scheme, int level);

// A Catmull-Clark cage of quads alone with the same limit surface: the cage itself when it is
// all quads, else the cage refined once (each face of n corners n quads), its creases and
// corners carried down and uv refined as subdivide_uniform does. What the limit surface
// evaluator (limit_surface.h) takes under Catmull-Clark. Throws std::invalid_argument as
// subdivide_uniform does.
PolygonMesh catmull_clark_quads(const PolygonMesh& cage);

// The mesh's faces split into triangles (fans from each face's first vertex), as Embree takes
// them; no normals or uvs.
TriangleMesh triangulate(const PolygonMesh& mesh);
// The same fans over any per-corner indices (face_vertices, or face_uvs).
std::vector<glm::uvec3> fan_triangles(const std::vector<int>& face_sizes,
                                      const std::vector<int>& corners);

// The axis-aligned box [lower, upper] as six quads (a closed cage: 8 vertices, 12 edges).
PolygonMesh box_cage(const glm::vec3& lower, const glm::vec3& upper);

}  // namespace mapray
