// The `mapray` command: render, compare, sweep, merge, bench, bake, report. Each subcommand is
// its own file (command.h); this one parses the command line, runs the one given and turns
// its typed errors into messages and exit codes.
// Exit codes: 0 success, 1 runtime failure, 2 usage or scene error.
#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "renderer/cli/command.h"
#include "renderer/core/errors.h"
#include "renderer/core/temporary_file.h"
#include "renderer/core/text.h"
#include "renderer/core/warnings.h"
#include "renderer/scene/toml_reader.h"

namespace {

using namespace mapray;

// Prints the warnings the command's builds reported (scene problems that make a technique
// wrong somewhere), whether it succeeded or not.
struct WarningPrinter {
  ~WarningPrinter() {
    for (const std::string& warning : take_warnings())
      std::fprintf(stderr, "warning: %s\n", printable(warning).c_str());
  }
};

std::vector<std::unique_ptr<cli::Command>> add_commands(CLI::App& app) {
  std::vector<std::unique_ptr<cli::Command>> commands;
  commands.push_back(cli::add_render_command(app));
  commands.push_back(cli::add_compare_command(app));
  commands.push_back(cli::add_sweep_command(app));
  commands.push_back(cli::add_merge_command(app));
  commands.push_back(cli::add_bench_command(app));
  commands.push_back(cli::add_bake_command(app));
  CLI::App* report = app.add_subcommand("report", "Measured reports over sets of scenes");
  report->require_subcommand(1);
  commands.push_back(cli::add_homework_command(*report));
  return commands;
}

// Runs the parsed command; typed errors become messages and exit codes.
int run_command(cli::Command& command) {
  try {
    return command.run();
  } catch (const SceneError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "mapray: error: %s\n", e.what());
    return 2;
  } catch (const IoError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mapray: error: %s\n", e.what());
    return 1;
  }
}

// CLI11 answers an unknown first word with only "A subcommand is required"; name it instead.
bool is_unknown_command(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return false;
  std::vector<std::string> names;
  for (const CLI::App* command : app.get_subcommands({})) names.push_back(command->get_name());
  const std::string word = argv[1];
  if (std::find(names.begin(), names.end(), word) != names.end()) return false;
  std::fprintf(stderr, "mapray: error: unknown command '%s'; the commands are %s%s\n",
               printable(word).c_str(), join(names, ", ").c_str(),
               did_you_mean(word, names).c_str());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  // Films of tens of megabytes are made and dropped again and again (a sweep, its merge): kept
  // in the heap rather than mapped and unmapped each time, they fault their pages in once.
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  CLI::App app{"mapray: texture-mapping approximations rendered beside their ground truth"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "mapray 0.1");
  // A command line CLI11 refuses (a value of the wrong form, a rule of needs or excludes) is
  // reported as every other usage error is.
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "mapray: error: " + std::string(e.what()) + " (see --help)\n";
  });
  const std::vector<std::unique_ptr<cli::Command>> commands = add_commands(app);
  if (is_unknown_command(app, argc, argv)) return 2;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  install_interrupt_cleanup();
  const WarningPrinter warning_printer;
  for (const auto& command : commands)
    if (command->chosen()) return run_command(*command);
  return 0;
}
