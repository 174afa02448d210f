// Adaptive tessellation of a displaced subdivision surface (`max_edge_pixels`): each face of
// a cage of triangles (Loop) or quads (Catmull-Clark, subdivision.h's catmull_clark_quads) is
// cut into as many triangles as its displaced edges need to project to at most E pixels, so
// that near, steep or bumpy parts get small triangles and distant ones large; uniform
// refinement (subdivision.h) splits every face alike.
//
// Method:
// - Units: the cage split uniformly at `unit level` (each unit edge at most kUnitEdgePixels
//   pixels), so that rates can change within a large face: a triangle's lattice into
//   triangles, a quad's into cells of two triangles each (cut along one diagonal).
// - Edge rates: every unit edge gets its own rate m (segments). The limit surface
//   (limit_surface.h) is evaluated at m - 1 points, displaced, and the segments measured on
//   the film (Camera::projected_pixels: a segment seen at a grazing angle is short); m is
//   raised until the longest spans at most E. The first estimate is the chord.
// - Flat parts (AdaptiveRule::flat_stretch above 1): a segment may be up to flat_stretch E
//   long where the surface at its middle stays within kFlatDeviation E of it (measured face
//   on, so a bump towards the camera counts): samples per feature decide the error there more
//   than pixels do.
// - Quad cells: the diagonal that cuts a cell in two takes the largest rate of the cell's
//   sides and is not measured (the quad's edges are held to E, not its triangulation's, whose
//   diagonals are about 1.4 times as long, as in uniform refinement's triangulated quads).
// - Inner rates: a unit's rate n is its edges' largest, raised until its inner lattice's
//   edges are within flat_stretch E. A unit whose edges all have rate n is the regular
//   lattice (uniform refinement's topology); otherwise its inner lattice (the points at least
//   one step from every edge) is stitched to each edge's m + 1 points by a zip along the
//   strip between them.
// - No cracks: points on an edge are computed once and shared by the units on both sides.
// - Out of view (a segment wholly beyond one side of the film widened by an eighth of its
//   width, or behind the eye): segments may span kOutOfViewCoarsening times E, measured at
//   their distance as if seen face on (Camera::segment_pixels). That is what shadow and
//   mirror rays need of nearby geometry the camera does not see, at less precision.
// - Limits: no edge finer than uniform refinement at `max_level`, and no segment split once
//   the undisplaced surface under it spans E or less (a step in the height keeps a segment
//   long however finely it is split).
//
// Known failure modes:
// - Detail finer than the first estimate's samples can be missed (rates rise only where the
//   samples show it), and a unit of rate 3 or less has no inner lattice to measure.
// - The zip's crossing edges can reach about 1.5 E (up to twice, measured) where an edge's
//   rate is much coarser than its unit's; the edges a step or a steep slope stretches stay
//   longer than E.
// - A long, thin cage face (a fan's spoke) is refined to its long edges' rate in every
//   direction.
// - At a uv seam the rate is measured with one side's heights, and a seam point gets one
//   vertex per face around it.
// - A shadow or mirror image of a part out of view is rendered with coarser triangles, and a
//   surface the camera sees at a grazing angle may need more than the film does for the light.
#pragma once

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/core/camera.h"
#include "renderer/core/limit_surface.h"
#include "renderer/core/subdivision.h"

namespace mapray {

// Points on a limit surface and the triangles over them: what displacement moves (uniform
// refinement gives the same form). A point on a uv seam has one vertex per side.
struct LimitTessellation {
  std::vector<glm::vec3> positions;   // per point, on the limit surface
  std::vector<glm::vec3> normals;     // per point, unit (the mean of the faces' on an edge)
  std::vector<glm::vec2> uvs;         // per vertex
  std::vector<int> point_of;          // per vertex: its point
  std::vector<glm::uvec3> triangles;  // over vertices, counter-clockwise as the cage's faces
  int unit_level = 0;
};

inline constexpr float kUnitEdgePixels = 32.0f;
inline constexpr float kOutOfViewCoarsening = 8.0f;
// A segment is in view unless it lies beyond one side of the film widened by this share of
// its width.
inline constexpr float kOutOfViewMargin = 0.125f;
inline constexpr size_t kMaxTessellationUnits = size_t(1) << 18;

// Where the displaced surface stays within this share of E of a segment (at its middle, on
// the film), the segment may be longer than E (up to AdaptiveRule::flat_stretch times).
inline constexpr float kFlatDeviation = 0.1f;

struct AdaptiveRule {
  float max_edge_pixels = 1.0f;  // E
  // Flat parts: segments up to this many times E where the surface stays within
  // kFlatDeviation E of them. 1: every segment within E (a reference's rule).
  float flat_stretch = 1.0f;
  int max_level = kMaxSubdivisionLevel;
  size_t max_triangles = size_t(1) << 26;
};

// The displacement (world units, along the normal) at a uv and the limit surface's point there.
using HeightAt = std::function<float(glm::vec2 uv, const glm::vec3& position)>;

// The unit level of a cage: the least at which every edge, split 2^level times, spans at most
// kUnitEdgePixels, within max_level and kMaxTessellationUnits units.
int unit_level(const PolygonMesh& cage, const Camera& camera, int max_level);

// What tessellate_adaptive throws for a result beyond rule.max_triangles: how many it counted
// (at least; the count stops at the first check that fails).
class TooManyTriangles : public std::length_error {
 public:
  TooManyTriangles(const std::string& what, double count)
      : std::length_error(what), triangles(count) {}
  double triangles;
};

// Tessellates the cage that `surface` was made of. Throws TooManyTriangles when the result
// would have more than rule.max_triangles triangles, std::invalid_argument for a face that is
// neither a triangle nor a quad or a rule out of range.
LimitTessellation tessellate_adaptive(const PolygonMesh& cage, const LimitSurface& surface,
                                      const HeightAt& height, const Camera& camera,
                                      const AdaptiveRule& rule);

}  // namespace mapray
