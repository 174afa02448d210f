// The command-line rules CLI11 states (a value's form, an option that needs or excludes
// another): each is refused while the command line is parsed, so with a scene that does not
// exist the message is the rule's, not the missing file's; exit 2, nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/test_util.h"

namespace mapray {
namespace {

struct Refusal {
  std::string arguments;  // after "COMMAND absent.toml -o OUT"; with a leading "!", no -o
  std::string message;
};

// `command` with a scene that is not there and -o OUT, then `arguments`.
void expect_refused(const std::string& command, const std::vector<Refusal>& refusals) {
  const std::filesystem::path dir = test::temp_dir("cli-rules-" + command);
  const std::string out = (dir / (command == "render" ? "out.exr" : "out")).string();
  const std::string err = (dir / "err.txt").string();
  for (const Refusal& r : refusals) {
    const std::string line = command + " " + (dir / "absent.toml").string() + " " +
                             (r.arguments.rfind("!", 0) == 0 ? r.arguments.substr(1)
                                                              : "-o " + out + " " + r.arguments);
    EXPECT_EQ(test::run_mapray(line + " 2> " + err), 2) << line;
    const std::string message = test::read_file(err);
    EXPECT_EQ(message.rfind("mapray: error: " + r.message, 0), 0u) << line << ": " << message;
    EXPECT_EQ(message.find("absent.toml"), std::string::npos) << line << ": " << message;
    EXPECT_FALSE(std::filesystem::exists(out)) << line;
  }
}

TEST(CliRules, RenderRefusesWhileParsing) {
  expect_refused("render",
                 {{"--tile x", "--tile: x: expected I/N with 0 <= I < N"},
                  {"--tile 3/3", "--tile: 3/3: expected I/N"},
                  {"--tile 1/2x", "--tile: 1/2x: expected I/N"},
                  {"--samples 5", "--samples: 5: expected A:B with 0 <= A < B"},
                  {"--samples 16:8", "--samples: 16:8: expected A:B"},
                  {"--lod-png lod.jpg", "--lod-png: lod.jpg: the file must end in .png"},
                  {"--max-memory lots", "--max-memory: lots: expected a size such as 8G"},
                  {"--rebake full", "--rebake requires --frames"},
                  {"--frame-reference", "--frame-reference requires --frames"},
                  {"!--frames f.txt", "--frames requires --output"},
                  {"--frames f.txt --lod-png l.png", "--lod-png excludes --frames"},
                  {"--frames f.txt --tile 0/2", "--frames excludes --tile"},
                  {"--tiles 2", "--tiles requires --slurm"},
                  {"--dry-run", "--dry-run requires --slurm"},
                  {"--partition p", "--partition requires --slurm"},
                  {"--time 1:00", "--time requires --slurm"},
                  {"--cpus-per-task 2", "--cpus-per-task requires --slurm"},
                  {"--slurm", "--slurm requires --tiles"},
                  {"!--slurm --tiles 2", "--slurm requires --output"},
                  {"--slurm --tiles 2 --samples 0:16", "--samples excludes --slurm"},
                  {"--tile 0/2 --lod-png l.png", "--lod-png excludes --tile"}});
}

TEST(CliRules, CompareAndSweepRefuseWhileParsing) {
  expect_refused("compare",
                 {{"--reference-tile 2/2", "--reference-tile: 2/2: expected I/N"},
                  {"--region 0,0,8", "--region: 0,0,8: expected X0,Y0,X1,Y1"},
                  {"--region 4,0,4,8", "--region: 4,0,4,8: expected X0,Y0,X1,Y1"},
                  {"--merge --reference-tile 0/2", "--reference-tile excludes --merge"},
                  {"--tiles 2", "--tiles requires --slurm"},
                  {"--slurm --merge", "--merge excludes --slurm"}});
  expect_refused("sweep", {{"--unit x", "--unit: x: expected K or A:B"},
                           {"--unit 3:2", "--unit: 3:2: expected K or A:B"},
                           {"--units-per-task 2", "--units-per-task requires --slurm"},
                           {"--slurm --unit 1", "--unit excludes --slurm"},
                           {"--merge d", "scene excludes --merge"}});
}

}  // namespace
}  // namespace mapray
