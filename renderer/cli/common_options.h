// What the subcommands share: the options every one takes, and the paths they write.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "renderer/analysis/metrics.h"
#include "renderer/pipeline/render.h"
#include "renderer/scene/overrides.h"

// Where `mapray bench` and `report homework` find their default scenes: the source tree's
// scenes/ (set by CMake), so the default does not depend on the folder the command is run from.
#ifndef MAPRAY_SCENES_DIR
#define MAPRAY_SCENES_DIR "scenes"
#endif

namespace mapray::cli {

// Options every subcommand takes.
struct CommonOptions {
  std::vector<std::string> sets;
  int threads = 0;
  bool quiet = false;
  bool progress = false;
  std::string max_memory;  // empty: default_memory_budget()

  void add_to(CLI::App& command);
  std::vector<Override> overrides() const;
  RenderOptions render_options(const std::string& label) const;
};

// What compare and sweep measure against: the reference's spp, a region, one approximation.
struct ReferenceOptions {
  std::optional<int> reference_spp;
  std::string region;
  std::optional<std::string> only;

  void add_to(CLI::App& command);
  std::optional<PixelRegion> pixel_region() const;
};

std::string megabytes(uint64_t bytes);
// Whether two paths name the same file (through "..", "." and links to folders).
bool same_file_path(const std::string& a, const std::string& b);
// The folder an output goes in, made with its parents when missing. Throws IoError.
void create_parent_folder(const std::string& output);
std::string absolute_path(const std::string& path);
// Adds `words` to the end of a command line.
void append(std::vector<std::string>& command, const std::vector<std::string>& words);

}  // namespace mapray::cli
