// The files commands read beside a scene, mutated for the fuzz driver: a frames file
// (`mapray render --frames`) and the parts `mapray merge` reads (bytes mutated, descriptions
// forged: forged_parts.h). Input i of seed s is always the same files, as the scene
// mutations are.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mapray::fuzz {

enum class CommandOutcome { kRejected, kAccepted, kFinding };

class CommandInputs {
 public:
  // `corpus`'s lightmap/quake-room.toml and lightmap/torch-swing.frames are the frames' seeds;
  // two band parts, a part of another job and two sample-range parts are rendered from
  // shadows/bias.toml into `folder` (a few hundred milliseconds), where the mutants are
  // written too.
  CommandInputs(const std::string& corpus, std::string folder);

  // Input `index`: a mutated frames file read and each of its first frames' scenes loaded, or
  // mutated parts merged. `label` receives what was done; `finding` what went wrong.
  CommandOutcome run(uint64_t seed, uint64_t index, std::string& label,
                     std::string& finding) const;

 private:
  CommandOutcome run_frames(uint64_t seed, uint64_t index, std::string& label) const;
  CommandOutcome run_merge(uint64_t seed, uint64_t index, std::string& label,
                           std::string& finding) const;

  std::string corpus_, folder_;
  std::string frames_text_;
  // band 0/2, band 1/2, band 0/2 of another job, samples 0:16 and 16:32 (of 32)
  std::vector<std::string> parts_;
};

}  // namespace mapray::fuzz
