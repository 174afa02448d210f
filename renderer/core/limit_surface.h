// The limit surface of a subdivision cage, evaluated at any point of any face: what adaptive
// tessellation (renderer/shapes/adaptive_tessellation.h) samples, where uniform refinement
// (subdivision.h) only gets the limit at its refined vertices.
//
// Method: OpenSubdiv's feature-adaptive refinement (TopologyRefiner::RefineAdaptive, up to
// kIsolationLevel levels around extraordinary vertices, creases and corners) and its patch
// table (Far::PatchTableFactory, Gregory end caps, smooth face-varying patches for uv);
// Far::PatchMap finds the patch under a face's (u, v) and the patch's basis weights combine
// its control points.
// Face parameters: a triangle's (u, v) runs from its first vertex (0, 0) to its second
// (1, 0) and third (0, 1); a quad's from its first (0, 0) over (1, 0), (1, 1) to (0, 1).
// Known failure modes: next to an extraordinary vertex the Gregory end caps approximate the
// limit (to within a small fraction of the refined faces' size at kIsolationLevel); only
// faces the scheme keeps whole (triangles under Loop, quads under Catmull-Clark) can be
// evaluated.
#pragma once

#include <memory>

#include <glm/glm.hpp>

#include "renderer/core/subdivision.h"

namespace mapray {

struct LimitPoint {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f};  // unit, on the side the face winds counter-clockwise around
  glm::vec2 uv{0.0f};      // the face-varying uv there (zero for a cage without uv)
};

class LimitSurface {
 public:
  static constexpr int kIsolationLevel = 6;

  // Throws std::invalid_argument for a cage subdivide_uniform refuses, and for a face the
  // scheme splits (any but triangles under Loop, quads under Catmull-Clark).
  LimitSurface(const PolygonMesh& cage, SubdivisionScheme scheme);
  ~LimitSurface();
  LimitSurface(const LimitSurface&) = delete;
  LimitSurface& operator=(const LimitSurface&) = delete;

  // The limit surface at face `face`, parameters (u, v). A normal that vanishes there (a
  // degenerate face) is the cage face's own.
  LimitPoint evaluate(int face, glm::vec2 param) const;
  // The uv alone (another face's side of a uv seam).
  glm::vec2 uv(int face, glm::vec2 param) const;

 private:
  struct Patches;
  std::unique_ptr<Patches> patches_;
};

}  // namespace mapray
