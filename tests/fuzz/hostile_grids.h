// Hostile .vdb files for the fuzz driver: well-formed files whose grids a scene should refuse
// or survive, named as the corpus's grids are ("density", "velocity").
#pragma once

#include <string>
#include <vector>

namespace mapray::fuzz {

// Writes them into `folder` and returns their paths: a vector grid named "density" (a vector
// where a float is expected) and a float one named "velocity", NaN and infinite voxels, voxels
// 2^28 voxels out (a huge bounding box) and at negative coordinates only, and grids with a
// non-uniform, a rotated and a near-singular (1e-30) transform.
std::vector<std::string> make_hostile_grids(const std::string& folder);

}  // namespace mapray::fuzz
