// Small helpers shared by the test suites.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "renderer/core/mesh.h"

namespace mapray::test {

// A fresh empty folder under the system temp folder, unique per call.
std::filesystem::path temp_dir(const std::string& tag);

// Writes text to a file (creating folders) and returns its path.
std::filesystem::path write_file(const std::filesystem::path& path, const std::string& text);

// A file's whole text ("" when it cannot be read).
std::string read_file(const std::filesystem::path& path);

// Runs a shell command; returns its exit code (or -1 if it did not exit normally).
int run_command(const std::string& command);

// The repository root (tests find scenes/ and tools/ through it).
std::filesystem::path source_dir();

// How many edges of the mesh, its vertices compared by position (exactly), are not shared by
// exactly two triangles: 0 for a closed surface without cracks or T-junctions.
size_t open_edges(const TriangleMesh& mesh);

}  // namespace mapray::test
