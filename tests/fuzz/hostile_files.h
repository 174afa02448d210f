// The hostile assets the fuzz driver lets mutations name, made fresh in a folder of its own.
#pragma once

#include <string>

#include "tests/fuzz/scene_mutator.h"

namespace mapray::fuzz {

// Makes them in `folder` (the driver's FINDINGS/assets; emptied first): a FIFO, a link to
// /dev/zero, a folder, a missing file, a corrupt and a truncated copy of `png` (a real PNG), an
// EXR with NaN, infinite, negative and huge texels, glTF files claiming more than they hold or
// naming a FIFO or a folder as their buffer, and the hostile grids of hostile_grids.h.
HostileFiles make_hostile_files(const std::string& folder, const std::string& png);

}  // namespace mapray::fuzz
