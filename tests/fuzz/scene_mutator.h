// Deterministic mutations of scene files for the fuzz driver: input number i of a run with
// seed s is a pure function of (s, i, corpus), so any finding is replayed by its number.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mapray::fuzz {

struct SeedScene {
  std::string path;  // relative assets resolve against its folder
  std::string text;
};

// Files the mutations may name: hostile assets the driver makes before the run (a FIFO, a
// link to /dev/zero, a folder, a corrupt PNG, a glTF claiming more than it holds...).
struct HostileFiles {
  std::vector<std::string> paths;
};

struct Mutant {
  size_t seed_index = 0;  // which seed scene it came from
  std::string text;
};

class SceneMutator {
 public:
  SceneMutator(std::vector<SeedScene> seeds, HostileFiles files);

  const std::vector<SeedScene>& seeds() const { return seeds_; }
  // Input `index` of the run seeded by `seed`: a seed scene with one to four mutations.
  Mutant mutate(uint64_t seed, uint64_t index) const;

 private:
  std::vector<SeedScene> seeds_;
  std::vector<std::string> keys_;     // every `key` written left of '=' in the seeds
  std::vector<std::string> strings_;  // option names, file names and hostile paths
};

}  // namespace mapray::fuzz
