// `mapray sweep --unit K` and `sweep --merge DIR`: a sweep run unit by unit merges to the
// one-process sweep.csv (less the time column); parts of another sweep, and missing units,
// are refused. And the Slurm scripts `--slurm --dry-run` writes.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/test_util.h"

namespace mapray {
namespace {

using test::read_file;

namespace fs = std::filesystem;

bool ends_with(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

// A column measured in time (each unit is timed where it ran): time_s, a build's or lookups'
// seconds, and the rates and ratios made of them.
bool is_time_column(const std::string& name) {
  return ends_with(name, "_s") || ends_with(name, "_ns_per_query") || ends_with(name, "speedup");
}

// The CSV without its time columns.
std::string without_times(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  std::vector<bool> timed;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream row(line);
    for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
    if (timed.empty())
      for (const std::string& name : fields) timed.push_back(is_time_column(name));
    for (size_t i = 0; i < fields.size(); ++i)
      if (i >= timed.size() || !timed[i]) out += fields[i] + ",";
    out += "\n";
  }
  return out;
}

const std::string kBias = (test::source_dir() / "scenes/shadows/bias.toml").string();
const std::string kSweep =
    " --reference-spp 1 --set render.resolution=[64,48] --threads 2 -q"
    " --vary lights.key.shadow.constant_bias=0,0.01,0.1"
    " --vary lights.key.shadow.resolution=256,512 --reference-row";
constexpr int kUnits = 1 + 3 * 2;

int sweep(const std::string& args, const fs::path& log) {
  return test::run_mapray("sweep " + kBias + " " + args + " > " + log.string() + " 2>&1");
}

TEST(SweepParts, UnitsMergeToTheOneProcessSweep) {
  const fs::path dir = test::temp_dir("sweep-parts");
  ASSERT_EQ(sweep(kSweep + " -o " + (dir / "one").string(), dir / "one.log"), 0)
      << read_file(dir / "one.log");
  const fs::path units = dir / "units";
  // Units 4..6 in one process, then the others in reverse order: a unit needs no other.
  ASSERT_EQ(sweep(kSweep + " -o " + units.string() + " --unit 4:7", dir / "unit.log"), 0)
      << read_file(dir / "unit.log");
  for (int unit = 3; unit >= 0; --unit) {
    ASSERT_EQ(sweep(kSweep + " -o " + units.string() + " --unit " + std::to_string(unit),
                    dir / "unit.log"),
              0)
        << read_file(dir / "unit.log");
  }
  EXPECT_FALSE(fs::exists(units / "sweep.csv"));
  ASSERT_EQ(test::run_mapray("sweep --merge " + units.string() + " -q"), 0);
  const std::string one = read_file(dir / "one" / "sweep.csv");
  const std::string merged = read_file(units / "sweep.csv");
  ASSERT_FALSE(one.empty());
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 1 + 6 + 1);
  EXPECT_EQ(without_times(one), without_times(merged));
  EXPECT_NE(without_times(one).find(",rmse,"), std::string::npos);
  EXPECT_EQ(without_times(one).find("time_s"), std::string::npos);
  EXPECT_TRUE(fs::exists(units / "sweep.png"));
}

TEST(SweepParts, MergeRefusesMissingUnitsAndOtherSweeps) {
  const fs::path dir = test::temp_dir("sweep-parts-refused");
  const fs::path units = dir / "units";
  for (int unit : {0, 1, 2, 4, 5, 6})
    ASSERT_EQ(sweep(kSweep + " -o " + units.string() + " --unit " + std::to_string(unit),
                    dir / "unit.log"),
              0);
  const std::string merge =
      "sweep --merge " + units.string() + " > " + (dir / "merge.log").string() + " 2>&1";
  EXPECT_EQ(test::run_mapray(merge), 2);
  EXPECT_NE(read_file(dir / "merge.log").find("units 3 of 6 are missing"), std::string::npos)
      << read_file(dir / "merge.log");
  EXPECT_FALSE(fs::exists(units / "sweep.csv"));
  // Unit 3 of a sweep with other values is a part of another job.
  ASSERT_EQ(sweep(" --reference-spp 1 --set render.resolution=[64,48] --threads 2 -q"
                  " --vary lights.key.shadow.constant_bias=0,0.02,0.1"
                  " --vary lights.key.shadow.resolution=256,512 --reference-row -o " +
                      units.string() + " --unit 3",
                  dir / "unit.log"),
            0);
  EXPECT_EQ(test::run_mapray(merge), 2);
  EXPECT_NE(read_file(dir / "merge.log").find("different jobs"), std::string::npos)
      << read_file(dir / "merge.log");
  EXPECT_FALSE(fs::exists(units / "sweep.csv"));
  EXPECT_EQ(sweep(kSweep + " -o " + units.string() + " --unit 7", dir / "unit.log"), 2);
}

TEST(SlurmScripts, DryRunWritesTheArrayAndTheMergeAndSubmitsNothing) {
  const fs::path dir = test::temp_dir("slurm-dry-run");
  const fs::path out = dir / "frame.exr";
  const std::string showcase = (test::source_dir() / "scenes/showcase.toml").string();
  ASSERT_EQ(test::run_mapray("render " + showcase + " --slurm --dry-run --tiles 4 -o " +
                             out.string() + " --partition gpu --time 0:30:00 --cpus-per-task 2" +
                             " --set render.spp=2 -q"),
            0);
  const std::string array = read_file(dir / "frame.parts/slurm/array.sh");
  const std::string merge = read_file(dir / "frame.parts/slurm/merge.sh");
  for (const char* line : {"#SBATCH --array=0-3\n", "#SBATCH --partition='gpu'\n",
                           "#SBATCH --time='0:30:00'\n", "#SBATCH --cpus-per-task=2\n",
                           "#SBATCH --requeue\n", "'--tile' \"${SLURM_ARRAY_TASK_ID}\"'/4'",
                           "'--threads' '2'", "'--set' 'render.spp=2'", "scontrol requeue"})
    EXPECT_NE(array.find(line), std::string::npos) << line << "\n" << array;
  EXPECT_NE(merge.find("'merge' '" + (dir / "frame.parts").string() + "'"), std::string::npos)
      << merge;
  EXPECT_FALSE(fs::exists(out));

  ASSERT_EQ(sweep(kSweep + " -o " + (dir / "sweep").string() + " --slurm --dry-run", dir / "log"),
            0)
      << read_file(dir / "log");
  const std::string sweep_array = read_file(dir / "sweep/slurm/array.sh");
  EXPECT_NE(sweep_array.find("#SBATCH --array=0-6\n"), std::string::npos) << sweep_array;
  EXPECT_NE(sweep_array.find("'--unit' \"${first}\"':'\"${end}\""), std::string::npos);
  // Three units a task: tasks 0..2, the last running unit 6 alone.
  ASSERT_EQ(
      sweep(kSweep + " -o " + (dir / "packed").string() + " --slurm --dry-run --units-per-task 3",
            dir / "log"),
      0)
      << read_file(dir / "log");
  const std::string packed = read_file(dir / "packed/slurm/array.sh");
  EXPECT_NE(packed.find("#SBATCH --array=0-2\n"), std::string::npos) << packed;
  EXPECT_NE(packed.find("end=$((first + 3 < 7 ? first + 3 : 7))"), std::string::npos) << packed;
  EXPECT_NE(read_file(dir / "sweep/slurm/merge.sh").find("'--merge'"), std::string::npos);

  // Slurm's options need --slurm; a bad configuration is found before anything is written.
  EXPECT_EQ(test::run_mapray("render " + showcase + " --dry-run -o " + out.string() +
                             " 2> /dev/null"),
            2);
  EXPECT_EQ(sweep(" --vary lights.nope.shadow.resolution=1,2 -o " + (dir / "bad").string() +
                      " --slurm --dry-run",
                  dir / "log"),
            2);
  EXPECT_FALSE(fs::exists(dir / "bad"));
}

}  // namespace
}  // namespace mapray
