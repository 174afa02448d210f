// Opening input files safely: only regular files are read (a FIFO blocks its reader, a device
// such as /dev/zero never ends), and whole-file reads are bounded.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mapray {

// Why `path` cannot be read as an input file ("no such file", "it is a directory", "it is not
// a regular file (a FIFO)"), or nullopt when it is a regular file or a link to one.
std::optional<std::string> not_a_regular_file(const std::string& path);

// The whole of the regular file `path`, refusing one larger than max_bytes. Throws IoError.
std::vector<unsigned char> read_regular_file(const std::string& path, uint64_t max_bytes);

}  // namespace mapray
