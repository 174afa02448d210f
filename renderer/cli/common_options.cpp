#include "renderer/cli/common_options.h"

#include <cstdio>
#include <filesystem>

#include "renderer/cli/option_forms.h"
#include "renderer/core/progress.h"
#include "renderer/core/text.h"
#include "renderer/pipeline/memory_budget.h"
#include "renderer/scene/scene_desc.h"

namespace mapray::cli {

void CommonOptions::add_to(CLI::App& command) {
  command
      .add_option("--max-memory", max_memory,
                  "Refuse a render estimated to hold more memory (e.g. 8G, 512M; default: "
                  "half of the physical memory)")
      ->type_name("SIZE")
      ->check(byte_size_form());
  command.add_option("--set", sets, "Override a scene value: PATH=VALUE (TOML), repeatable")
      ->type_name("PATH=VALUE");
  command.add_option("--threads", threads, "Worker threads (0: all cores)")
      ->check(CLI::Range(0, 1024));
  command.add_flag("--quiet,-q", quiet, "No progress bar and no summary line");
  command.add_flag("--progress", progress,
                   "Show the progress bar even when stderr is not a terminal");
}

std::vector<Override> CommonOptions::overrides() const {
  std::vector<Override> out;
  for (const auto& s : sets) out.push_back(parse_override(s));
  return out;
}

RenderOptions CommonOptions::render_options(const std::string& label) const {
  RenderOptions options;
  options.threads = threads;
  options.progress = !quiet && (progress || stderr_is_terminal());
  options.progress_label = label;
  options.max_memory_bytes =
      max_memory.empty() ? default_memory_budget() : parse_byte_size(max_memory);
  return options;
}

std::optional<PixelRegion> ReferenceOptions::pixel_region() const {
  if (region.empty()) return std::nullopt;
  return region_of(region);
}

void ReferenceOptions::add_to(CLI::App& command) {
  command.add_option("--reference-spp", reference_spp, "Samples per pixel of the reference")
      ->check(CLI::Range(1, kMaxSpp));
  command.add_option("--region", region, "Measure metrics over pixels X0,Y0,X1,Y1 only")
      ->check(region_form());
  command.add_option("--only", only,
                     "Swap only this approximation for its reference (e.g. lights.spot.shadow)");
}

std::string megabytes(uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  return text;
}

bool same_file_path(const std::string& a, const std::string& b) {
  const auto resolved = [](const std::string& path) {
    std::error_code error;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, error);
    return error ? std::filesystem::absolute(path).lexically_normal() : canonical;
  };
  return resolved(a) == resolved(b);
}

void create_parent_folder(const std::string& output) {
  const std::filesystem::path parent = std::filesystem::path(output).parent_path();
  if (!parent.empty()) create_output_folder(parent.string());
}

std::string absolute_path(const std::string& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

void append(std::vector<std::string>& command, const std::vector<std::string>& words) {
  command.insert(command.end(), words.begin(), words.end());
}

}  // namespace mapray::cli
