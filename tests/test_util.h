// Small helpers shared by the test suites.
#pragma once

#include <filesystem>
#include <string>

namespace mapray::test {

// A fresh empty folder under the system temp folder, unique per call.
std::filesystem::path temp_dir(const std::string& tag);

// Writes text to a file (creating folders) and returns its path.
std::filesystem::path write_file(const std::filesystem::path& path, const std::string& text);

// Runs a shell command; returns its exit code (or -1 if it did not exit normally).
int run_command(const std::string& command);

// The repository root (tests find scenes/ and tools/ through it).
std::filesystem::path source_dir();

}  // namespace mapray::test
