// compare and sweep end to end: a scene with only exact techniques compares to itself with
// zero error, and every promised output is written.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "renderer/compare.h"
#include "renderer/sweep.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

constexpr char kExactScene[] = R"(
format = 1
[render]
resolution = [48, 32]
spp = 2
[camera]
position = [0, 2, 5]
look_at = [0, 0.5, 0]
fov = 45
[materials.grey]
type = "diffuse"
albedo = [0.6, 0.6, 0.6]
[lights.key]
type = "point"
position = [1, 4, 2]
intensity = 30
shadow = { method = "ray" }
[lights.panel]
type = "rect"
position = [-2, 3, 0]
look_at = [0, 0, 0]
size = [1, 1]
radiance = 5
samples = 4
[objects.floor]
type = "plane"
material = "grey"
size = [8, 8]
[objects.ball]
type = "sphere"
material = "grey"
radius = 0.5
transform = { translate = [0, 0.5, 0] }
)";

RenderOptions quiet() {
  RenderOptions options;
  options.progress = false;
  return options;
}

TEST(Compare, ExactSceneComparesToItselfWithZeroError) {
  auto dir = test::temp_dir("compare");
  auto scene = test::write_file(dir / "exact.toml", kExactScene);
  CompareOptions options;
  options.out_dir = (dir / "out").string();
  options.render = quiet();
  CompareResult result = run_compare(scene.string(), {}, options);
  EXPECT_EQ(result.comparison.image.rmse, 0.0);
  EXPECT_EQ(result.comparison.image.ssim, 1.0);

  for (const char* name :
       {"approx.exr", "reference.exr", "error.png", "report.json", "report.html"})
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / name)) << name;

  nlohmann::json report = nlohmann::json::parse(std::ifstream(dir / "out" / "report.json"));
  EXPECT_EQ(report["metrics"]["rmse"].get<double>(), 0.0);
  EXPECT_EQ(report["metrics"]["ssim"].get<double>(), 1.0);
  for (const char* light : {"key", "panel"}) {
    const auto& vis = report["lights"][light]["visibility"];
    EXPECT_EQ(vis["mismatch_fraction"].get<double>(), 0.0) << light;
    EXPECT_EQ(vis["false_shadow_fraction"].get<double>(), 0.0) << light;
    EXPECT_EQ(vis["false_lit_fraction"].get<double>(), 0.0) << light;
    EXPECT_GT(vis["shading_pixels"].get<double>(), 0.0) << light;
  }
  EXPECT_GT(report["time_s"]["approx"].get<double>(), 0.0);
  EXPECT_GT(report["time_s"]["reference"].get<double>(), 0.0);
  EXPECT_GT(report["memory_bytes"]["approx"]["bvh"].get<double>(), 0.0);
}

TEST(Sweep, ExactConfigurationsHaveZeroError) {
  auto dir = test::temp_dir("sweep");
  auto scene = test::write_file(dir / "exact.toml", kExactScene);
  SweepOptions options;
  options.out_dir = (dir / "out").string();
  options.render = quiet();
  std::vector<Vary> varies = {parse_vary("lights.key.shadow.method=ray"),
                              parse_vary("render.max_depth=1,4")};
  SweepResult result = run_sweep(scene.string(), {}, varies, options);
  EXPECT_EQ(result.configurations, 2);
  std::ifstream csv(result.csv_path);
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("lights.key.shadow.method,render.max_depth,time_s,memory_bytes,rmse", 0),
            0u)
      << header;
  int rows = 0;
  while (std::getline(csv, row)) {
    ++rows;
    // Columns: method, depth, time_s, memory_bytes, rmse, ...
    std::vector<std::string> fields;
    size_t start = 0;
    for (size_t comma; (comma = row.find(',', start)) != std::string::npos; start = comma + 1)
      fields.push_back(row.substr(start, comma - start));
    fields.push_back(row.substr(start));
    ASSERT_GE(fields.size(), 5u);
    EXPECT_EQ(std::stod(fields[4]), 0.0) << row;
  }
  EXPECT_EQ(rows, 2);
  EXPECT_TRUE(std::filesystem::exists(result.plot_path));
}

}  // namespace
}  // namespace mapray
