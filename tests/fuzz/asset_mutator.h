// Deterministic mutations of the asset files the corpus's scenes read (.vdb grids, EXR and PNG
// textures and environment maps, glTF meshes): input i of seed s takes a scene that names an
// asset, writes a mutated copy of that asset, and points the scene at the copy. Bytes are cut,
// flipped, overwritten and spliced; 32-bit fields get edge values (counts and sizes that claim
// too much); a glTF's JSON numbers get edge values and its embedded buffers NaN, infinite and
// zero floats, or it gets one structured edit (gltf_edits.h: second uv sets, tangents, normal
// textures, accessors that lie).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_random.h"
#include "tests/fuzz/scene_mutator.h"

namespace mapray::fuzz {

// One mutation of a file's bytes (cut, bits flipped, a run overwritten, a chunk spliced in, a
// 32-bit field near the start set to an edge value), described at the end of `label`.
std::string mutate_bytes(std::string bytes, Random& random, std::string& label);

struct AssetMutant {
  Mutant scene;             // the seed scene, naming `asset_path` instead of its asset
  std::string asset_path;   // the mutated copy (written by mutate)
  std::string asset_label;  // the asset it came from and the mutations made, for reports
};

class AssetMutator {
 public:
  // The assets under `corpus` that `seeds` name, their copies written to `folder`.
  AssetMutator(const std::string& corpus, const std::vector<SeedScene>& seeds,
               std::string folder);

  size_t asset_count() const { return assets_.size(); }
  // Input `index` of the run seeded by `seed`; none when no seed names an asset.
  std::optional<AssetMutant> mutate(uint64_t seed, uint64_t index) const;

 private:
  struct Asset {
    std::string file_name;  // as the scenes end their paths to it
    std::string extension;
    std::string bytes;
  };
  struct Use {
    size_t seed = 0;
    size_t asset = 0;
  };

  std::vector<SeedScene> seeds_;
  std::vector<Asset> assets_;
  std::vector<Use> uses_;
  std::string folder_;
};

}  // namespace mapray::fuzz
