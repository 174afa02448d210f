// Runs a program and captures what it prints (sweep's plotting, Slurm's sbatch).
#pragma once

#include <string>
#include <vector>

namespace mapray {

struct ProcessOutcome {
  bool started = false;
  int exit_code = -1;  // 128 + the signal when one ended it
  std::string output;  // stdout and stderr, interleaved
};

// Runs args[0] (searched on PATH when it has no '/') without a shell, so paths need no
// quoting, and captures its output so the library itself prints nothing.
ProcessOutcome run_process(const std::vector<std::string>& args);

}  // namespace mapray
