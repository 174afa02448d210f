// What the uniform refinement (subdivision.h) and the limit surface evaluator (limit_surface.h)
// share: the check of a control cage and its OpenSubdiv topology (smooth interior, sharp
// boundary corners and creases as the cage lists them, uv as a face-varying channel). Only
// these files include OpenSubdiv.
#pragma once

#include <memory>
#include <vector>

#include <opensubdiv/far/topologyRefiner.h>
#include <glm/glm.hpp>

#include "renderer/core/subdivision.h"

namespace mapray {

// The values PrimvarRefiner and PatchTable combine with weights: a position (or tangent), a uv.
template <typename Vec>
struct Primvar {
  Vec p{0.0f};
  void Clear(void* = nullptr) { p = Vec(0.0f); }
  void AddWithWeight(const Primvar& source, float weight) { p += weight * source.p; }
};

// Every level's values of one primvar, level after level from the cage's: `interpolate(l,
// source, destination)` fills level l from level l - 1. Returns the last level's first value.
template <typename Value, typename Count, typename Interpolate>
Value* refine_levels(std::vector<Value>& values, int level, Count&& count_at,
                     Interpolate&& interpolate) {
  Value* source = values.data();
  for (int l = 1; l <= level; ++l) {
    Value* destination = source + count_at(l - 1);
    interpolate(l, source, destination);
    source = destination;
  }
  return source;
}

// Throws std::invalid_argument (the message starting with `caller`) for a face of fewer than
// three vertices, vertex or uv indices out of range, or a face that is not a triangle under
// Loop.
void check_cage(const PolygonMesh& cage, SubdivisionScheme scheme, const char* caller);

// The cage's topology, unrefined. Throws std::invalid_argument when OpenSubdiv rejects it.
std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> cage_refiner(const PolygonMesh& cage,
                                                               SubdivisionScheme scheme);

}  // namespace mapray
