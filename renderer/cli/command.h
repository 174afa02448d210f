// A subcommand of `mapray`: it adds its options to the command line, which CLI11 fills while
// it parses; run() then does the work. One file a subcommand (render_command.cpp, ...).
#pragma once

#include <memory>

#include <CLI/CLI.hpp>

namespace mapray::cli {

class Command {
 public:
  virtual ~Command() = default;
  // Whether this subcommand was the one given.
  virtual bool chosen() const = 0;
  // Throws the typed errors of renderer/core/errors.h; main turns them into exit codes.
  virtual int run() = 0;
};

std::unique_ptr<Command> add_render_command(CLI::App& app);
std::unique_ptr<Command> add_compare_command(CLI::App& app);
std::unique_ptr<Command> add_sweep_command(CLI::App& app);
std::unique_ptr<Command> add_merge_command(CLI::App& app);
std::unique_ptr<Command> add_bench_command(CLI::App& app);
std::unique_ptr<Command> add_bake_command(CLI::App& app);
// `mapray report homework`, under `report`.
std::unique_ptr<Command> add_homework_command(CLI::App& report);

}  // namespace mapray::cli
