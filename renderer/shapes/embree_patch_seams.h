// Where Embree's subdivision patches meet, one evaluation for every patch that shares the point.
//
// Embree tessellates each patch of a subdivision surface on its own and evaluates the points
// on a shared edge once from each side, from different control points: the two results can
// differ in their last bits, and a ray through the sliver between them passes through a closed
// surface (even undisplaced, at 13-51 of 501² pixel centres on a sphere's pole, a cylinder's
// caps or a box's top). The displacement callback may move any point it is given, so it moves
// each point on a patch boundary to the one value all its patches compute: the limit surface
// (and its uv and displacement direction) evaluated at a single (face, u, v) chosen for it.
//
// Embree's coordinates: a quad face is its own patch, (0,0) (1,0) (1,1) (0,1) at its corners; a
// face of n other than 4 corners is n sub-patches, sub-patch i at
// (2 (i mod 4) + 0.5, 2 (i div 4) + 0.5) plus its own (s, r) in [0,1]², whose (0,0) is the face's
// corner i, (1,0) the middle of edge i (to corner i+1), (1,1) the face's centre and (0,1) the
// middle of edge i-1. Along an edge of level L, Embree puts int(L) segments (a quad's edge) or
// int(L/2) on each half (another face's): the points are k / M of the way, and rounding to the
// nearest k names the same point from both sides.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "renderer/core/subdivision.h"

namespace mapray {

struct PatchPoint {
  unsigned face = 0;
  float u = 0.0f, v = 0.0f;
  bool shared = false;  // on a patch's border: to be evaluated here by every patch
};

class PatchSeams {
 public:
  // `levels`: one per face corner, the level Embree is given for the edge to the next corner.
  PatchSeams(const PolygonMesh& cage, const std::vector<float>& levels);

  // The (face, u, v) every patch holding Embree's grid point (face, u, v) evaluates it at: the
  // point's cage vertex, cage edge or (inside a face of other than 4 corners) sub-patch seam
  // named from one face chosen for it; the point itself inside a patch.
  PatchPoint canonical(unsigned face, float u, float v) const;

  size_t memory_bytes() const;

 private:
  // The chosen face's side of a corner's edge: its face, its edge there, whether it runs the
  // other way, and the segments Embree puts along it.
  struct EdgeOwner {
    unsigned face = 0;
    int edge = 0;
    bool reversed = false;
    int segments = 1;
  };
  struct CornerOwner {
    unsigned face = 0;
    int corner = 0;
  };

  static PatchPoint shared(unsigned face, float u, float v);
  PatchPoint corner_point(unsigned face, int corner) const;
  PatchPoint edge_point(size_t corner, float t) const;  // t from the corner to the next
  PatchPoint seam_point(unsigned face, int seam, float w) const;
  PatchPoint canonical_in_quad(unsigned face, float u, float v) const;
  PatchPoint canonical_in_polygon(unsigned face, float u, float v) const;

  std::vector<size_t> first_corner_;  // per face, and the corner count at the end
  std::vector<EdgeOwner> edge_owner_;      // per face corner: its edge's
  std::vector<CornerOwner> vertex_owner_;  // per face corner: its vertex's
  // Per face corner: the segments Embree puts along the seam from its edge's middle to the
  // face's centre (half the edge's level, in a face of other than 4 corners).
  std::vector<int> seam_segments_;
};

}  // namespace mapray
