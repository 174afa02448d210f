// Every option of a command that can go to Slurm reaches its tasks (its array or merge script, and
// task 0 runs with it) or is refused with --slurm: none is dropped on the way. The options are read
// from the command's --help, so a new one fails here until it is given a sample value below.
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/test_util.h"

namespace mapray {
namespace {

// The options `command --help` lists (long names).
std::vector<std::string> help_options(const std::string& command, const std::string& folder) {
  const std::string help = (std::filesystem::path(folder) / "help.txt").string();
  EXPECT_EQ(test::run_mapray(command + " --help > " + help), 0);
  std::vector<std::string> names;
  static const std::regex option(R"(^\s+(?:-\w,)?(--[\w-]+))");
  std::istringstream lines(test::read_file(help));
  for (std::string line; std::getline(lines, line);) {
    std::smatch match;
    if (std::regex_search(line, match, option)) names.push_back(match[1]);
  }
  return names;
}

// The options the submission itself takes (Slurm's, its own output) and the ones it makes
// each task's own: not passed as given.
const std::set<std::string> kSubmissions = {"--help",          "--slurm",  "--dry-run",
                                            "--partition",     "--time",   "--cpus-per-task",
                                            "--quiet",         "--progress", "--output",
                                            "--tiles",         "--units-per-task"};

// A value each option may take here ("" for a flag).
const std::map<std::string, std::string> kSamples = {
    {"--spp", "2"},
    {"--lod-png", "lod.png"},
    {"--frames", "frames.txt"},
    {"--rebake", "full"},
    {"--frame-reference", ""},
    {"--tile", "0/2"},
    {"--samples", "0:16"},
    {"--max-memory", "1G"},
    {"--set", "render.spp=2"},
    {"--threads", "3"},  // not the tasks' --cpus-per-task
    {"--reference-spp", "2"},
    {"--region", "0,0,8,8"},
    {"--only", "lights.key.shadow"},
    {"--reference-tile", "0/2"},
    {"--merge", ""},
    {"--error-sources", ""},
    {"--vary", "lights.key.shadow.resolution=256,512"},
    {"--reference-row", ""},
    {"--repeats", "2"},
    {"--unit", "1"},
};

struct SlurmCommand {
  const char* name;
  std::string arguments;          // besides -o and the option under test
  const char* output;             // -o
  std::set<std::string> refused;  // the options that cannot go to a task
  std::map<std::string, std::string> samples = {};  // its own, in place of kSamples'
};

// shadows/bias.toml at 16x32 (two bands), so that a task renders in a moment.
std::string small_scene() {
  return (test::source_dir() / "scenes/shadows/bias.toml").string() +
         " --set render.resolution=[16,32]";
}

void expect_every_option_reaches_or_is_refused(const SlurmCommand& c) {
  const std::filesystem::path dir = test::temp_dir(std::string("slurm-options-") + c.name);
  for (const std::string& option : help_options(c.name, dir.string())) {
    if (kSubmissions.count(option)) continue;
    const auto own = c.samples.find(option);
    const auto shared = kSamples.find(option);
    ASSERT_TRUE(own != c.samples.end() || shared != kSamples.end())
        << c.name << " " << option << ": no sample value here; give it one";
    const std::string value = own != c.samples.end() ? own->second : shared->second;
    const std::filesystem::path out = dir / option.substr(2);
    const std::string given = option + (value.empty() ? "" : " " + value);
    const std::string log = (dir / "log.txt").string();
    const int status = test::run_mapray(std::string(c.name) + " " + c.arguments + " -o " +
                                        (out / c.output).string() + " --slurm --dry-run -q " +
                                        given + " > " + log + " 2>&1");
    if (c.refused.count(option)) {
      EXPECT_EQ(status, 2) << c.name << " " << given << " is not refused with --slurm: "
                           << test::read_file(log);
      continue;
    }
    ASSERT_EQ(status, 0) << c.name << " " << given << ": " << test::read_file(log);
    const std::filesystem::path slurm =
        std::string(c.name) == "render" ? out / "frame.parts" / "slurm" : out / c.output / "slurm";
    const std::string scripts =
        test::read_file(slurm / "array.sh") + test::read_file(slurm / "merge.sh");
    const std::string passed = "'" + option + "'" + (value.empty() ? "" : " '" + value + "'");
    EXPECT_NE(scripts.find(passed), std::string::npos)
        << c.name << " " << given << " reaches no task:\n" << scripts;
    // And the task runs with it (task 0, here, with no Slurm to requeue it).
    EXPECT_EQ(test::run_command("cd " + dir.string() +
                                " && SLURM_ARRAY_TASK_ID=0 SLURM_RESTART_COUNT=9 bash " +
                                (slurm / "array.sh").string() + " > " + log + " 2>&1"),
              0)
        << c.name << " " << given << ": its task fails: " << test::read_file(log);
  }
}

TEST(SlurmOptions, EveryRenderOptionReachesItsTasksOrIsRefused) {
  const std::string scene = small_scene();
  expect_every_option_reaches_or_is_refused(
      {"render",
       scene + " --tiles 2",
       "frame.exr",
       {"--lod-png", "--frames", "--rebake", "--frame-reference", "--tile", "--samples"}});
}

TEST(SlurmOptions, EveryCompareOptionReachesItsTasksOrIsRefused) {
  const std::string scene = small_scene();
  expect_every_option_reaches_or_is_refused(
      {"compare", scene + " --tiles 2", "out", {"--reference-tile", "--merge"}});
}

TEST(SlurmOptions, EverySweepOptionReachesItsTasksOrIsRefused) {
  const std::string scene = small_scene();
  const std::string vary = " --vary lights.key.shadow.constant_bias=0,0.01";
  // Its --merge takes a folder (compare's is a flag).
  expect_every_option_reaches_or_is_refused(
      {"sweep", scene + vary, "out", {"--unit", "--merge"}, {{"--merge", "merged"}}});
}

}  // namespace
}  // namespace mapray
