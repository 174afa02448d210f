// Warnings found while building (an open mesh under shadow volumes, occluders around a
// projective light), collected here so that only the command line prints them: once each, in
// the order first seen, after the command. Thread-safe.
#pragma once

#include <string>
#include <vector>

namespace mapray {

void report_warning(const std::string& message);

// The warnings reported since the last call, without repeats.
std::vector<std::string> take_warnings();

}  // namespace mapray
