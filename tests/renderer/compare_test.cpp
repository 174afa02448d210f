// compare and sweep end to end: a scene with only exact techniques compares to itself with
// zero error, every promised output is written, a reference that really differs gives
// nonzero error, and report.json / sweep.csv carry the numbers that were computed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderer/commands/compare.h"
#include "renderer/commands/sweep.h"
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

TEST(Compare, ExactSceneComparesToItselfWithZeroError) {
  auto dir = test::temp_dir("compare");
  auto scene = test::write_file(dir / "exact.toml", kExactScene);
  CompareOptions options;
  options.out_dir = (dir / "out").string();
  options.render = test::quiet();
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

// A reference at 8 spp against the approximation at 2 spp: different pixel samples and
// rect-light strata, so the images differ (the panel's soft shadow, the sphere's edges). The
// numbers in report.json must be the ones returned.
TEST(Compare, HigherReferenceSppDiffersAndReportMatchesResult) {
  auto dir = test::temp_dir("compare-spp");
  auto scene = test::write_file(dir / "exact.toml", kExactScene);
  CompareOptions options;
  options.out_dir = (dir / "out").string();
  options.reference_spp = 8;
  options.render = test::quiet();
  CompareResult result = run_compare(scene.string(), {}, options);
  const ImageMetrics& m = result.comparison.image;
  EXPECT_GT(m.rmse, 0.0);
  EXPECT_TRUE(std::isfinite(m.rmse));
  EXPECT_TRUE(std::isfinite(m.psnr_db));
  // psnr = 10 log10(1 / mse), peak 1.
  EXPECT_NEAR(m.psnr_db, -20.0 * std::log10(m.rmse), 1e-9 * std::abs(m.psnr_db));
  EXPECT_LT(m.ssim, 1.0);
  EXPECT_GT(m.ssim, 0.0);

  nlohmann::json report = nlohmann::json::parse(std::ifstream(result.report_json_path));
  // JSON numbers round-trip doubles exactly (nlohmann prints 17 significant digits).
  ASSERT_TRUE(report["metrics"]["psnr_db"].is_number()) << report["metrics"];
  EXPECT_EQ(report["metrics"]["rmse"].get<double>(), m.rmse);
  EXPECT_EQ(report["metrics"]["psnr_db"].get<double>(), m.psnr_db);
  EXPECT_EQ(report["metrics"]["ssim"].get<double>(), m.ssim);
  EXPECT_EQ(report["spp"]["approx"].get<int>(), 2);
  EXPECT_EQ(report["spp"]["reference"].get<int>(), 8);
  EXPECT_EQ(report["time_s"]["approx"].get<double>(), result.approx_s);
  EXPECT_EQ(report["time_s"]["reference"].get<double>(), result.reference_s);
  EXPECT_EQ(report["time_s"]["approx_build"].get<double>(), result.approx_build_s);
  EXPECT_EQ(report["time_s"]["reference_build"].get<double>(), result.reference_build_s);
  ASSERT_EQ(result.comparison.lights.size(), 2u);
  for (const auto& [light, v] : result.comparison.lights) {
    const auto& vis = report["lights"][light]["visibility"];
    EXPECT_EQ(vis["mismatch_fraction"].get<double>(), v.mismatch_fraction) << light;
    EXPECT_EQ(vis["false_shadow_fraction"].get<double>(), v.false_shadow_fraction) << light;
    EXPECT_EQ(vis["false_lit_fraction"].get<double>(), v.false_lit_fraction) << light;
    EXPECT_EQ(vis["rmse"].get<double>(), v.visibility_rmse) << light;
    EXPECT_EQ(vis["shading_pixels"].get<long long>(), v.shading_pixels) << light;
    // A mismatch is either a false shadow or a false lit pixel.
    EXPECT_DOUBLE_EQ(v.mismatch_fraction, v.false_shadow_fraction + v.false_lit_fraction) << light;
  }
}

// Splits one CSV line on commas (no field here is quoted).
std::vector<std::string> split_csv(const std::string& row) {
  std::vector<std::string> fields;
  size_t start = 0;
  for (size_t comma; (comma = row.find(',', start)) != std::string::npos; start = comma + 1)
    fields.push_back(row.substr(start, comma - start));
  fields.push_back(row.substr(start));
  return fields;
}

// The reference is the base scene (spp 2, already exact), so the spp = 2 configuration is the
// reference itself (rmse exactly 0) and spp = 1 is not (fewer pixel samples and rect strata).
TEST(Sweep, OnlyTheConfigurationEqualToTheReferenceHasZeroError) {
  auto dir = test::temp_dir("sweep");
  auto scene = test::write_file(dir / "exact.toml", kExactScene);
  SweepOptions options;
  options.out_dir = (dir / "out").string();
  options.render = test::quiet();
  std::vector<Vary> varies = {parse_vary("render.spp=1,2")};
  SweepResult result = run_sweep(scene.string(), {}, varies, options);
  EXPECT_EQ(result.configurations, 2);
  std::ifstream csv(result.csv_path);
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("render.spp,time_s,memory_bytes,rmse,psnr_db,ssim", 0), 0u) << header;
  std::map<std::string, double> rmse_by_spp;
  while (std::getline(csv, row)) {
    // Columns: spp, time_s, memory_bytes, rmse, ...
    std::vector<std::string> fields = split_csv(row);
    ASSERT_GE(fields.size(), 4u) << row;
    EXPECT_TRUE(rmse_by_spp.emplace(fields[0], std::stod(fields[3])).second) << row;
  }
  ASSERT_EQ(rmse_by_spp.size(), 2u);
  ASSERT_TRUE(rmse_by_spp.count("1") && rmse_by_spp.count("2"));
  EXPECT_EQ(rmse_by_spp["2"], 0.0);
  EXPECT_GT(rmse_by_spp["1"], 0.0);
  EXPECT_TRUE(std::filesystem::exists(result.plot_path));
}

// A displacement's refinement figures are sweep columns of their own: the triangles each
// level made (2 * 4^level of the plane's 2).
TEST(Sweep, DisplacementColumnsCarryTheRefinement) {
  auto dir = test::temp_dir("sweep-displacement");
  auto scene = test::write_file(dir / "d.toml", R"(format = 1
[render]
resolution = [24, 16]
[camera]
position = [0, 2, 3]
[textures.h]
type = "sine"
[materials.m]
type = "diffuse"
[objects.p]
type = "plane"
material = "m"
displacement = { texture = "h", scale = 0.01, level = 1 }
)");
  SweepOptions options;
  options.out_dir = (dir / "out").string();
  options.render = test::quiet();
  const SweepResult result =
      run_sweep(scene.string(), {}, {parse_vary("objects.p.displacement.level=1,3")}, options);
  std::ifstream csv(result.csv_path);
  std::string header, row;
  std::getline(csv, header);
  const std::vector<std::string> columns = split_csv(header);
  const auto column =
      std::find(columns.begin(), columns.end(), "objects.p.displacement.refinement.triangles");
  ASSERT_NE(column, columns.end()) << header;
  std::vector<double> triangles;
  while (std::getline(csv, row))
    triangles.push_back(std::stod(split_csv(row).at(size_t(column - columns.begin()))));
  EXPECT_EQ(triangles, (std::vector<double>{2.0 * 4.0, 2.0 * 64.0}));
}

// Per light, report.json carries the technique's own figures: build time, memory, generated
// primitives, warnings, and its lookups against exact rays on the same points.
TEST(Compare, ReportCarriesTechniqueFiguresAndWarnings) {
  auto dir = test::temp_dir("compare-technique");
  auto scene = test::write_file(dir / "exact.toml", kExactScene);
  CompareOptions options;
  options.out_dir = (dir / "out").string();
  options.render = test::quiet();
  // Shadow volumes over an open floor: a warning naming it.
  run_compare(scene.string(), {{"lights.key.shadow.method", "\"volume\""}}, options);
  nlohmann::json report = nlohmann::json::parse(std::ifstream(dir / "out" / "report.json"));
  const auto& technique = report["approximations"]["lights.key.shadow"]["figures"];
  EXPECT_GT(technique["extra_primitives"].get<uint64_t>(), 0u);
  EXPECT_GT(technique["memory_bytes"].get<uint64_t>(), 0u);
  EXPECT_GT(technique["build_s"].get<double>(), 0.0);
  ASSERT_EQ(technique["warnings"].size(), 1u);
  EXPECT_NE(technique["warnings"][0].get<std::string>().find("'floor'"), std::string::npos);
  const auto& lookups = technique["lookups"];
  EXPECT_GT(lookups["queries"].get<uint64_t>(), 500u);
  EXPECT_GT(lookups["technique_ns_per_query"].get<double>(), 0.0);
  EXPECT_GT(lookups["ray_ns_per_query"].get<double>(), 0.0);
  EXPECT_EQ(lookups["traced_fraction"].get<double>(), 0.0);
  EXPECT_LE(lookups["mismatch_fraction"].get<double>(), 0.01);

  // A hybrid reports the share of queries it traced.
  run_compare(scene.string(), {{"lights.key.shadow.method", "\"hybrid\""}}, options);
  report = nlohmann::json::parse(std::ifstream(dir / "out" / "report.json"));
  const double traced =
      report["approximations"]["lights.key.shadow"]["figures"]["lookups"]["traced_fraction"];
  EXPECT_GT(traced, 0.0);
  EXPECT_LT(traced, 0.5);
}

// --only swaps one approximation and keeps everything else, samples included: a spot light's
// exact rays over a box-filtered checker floor at 4 spp compare with zero error when only the
// shadow is swapped, while the full reference (point-sampled board, 256 spp) differs by the
// filter and the pixel noise. With a shadow map, --only measures the map alone.
constexpr char kSpotOverChecker[] = R"(
format = 1
[render]
resolution = [48, 32]
spp = 4
[camera]
position = [0, 3, 5]
look_at = [0, 0, 0]
fov = 45
[textures.board]
type = "checkerboard"
uv_scale = [16, 16]
[materials.floor]
type = "diffuse"
albedo = "board"
[materials.grey]
type = "diffuse"
albedo = [0.6, 0.6, 0.6]
[lights.spot]
type = "spot"
position = [1, 4, 1]
look_at = [0, 0, 0]
intensity = 40
shadow = { method = "ray", resolution = 256 }
[objects.floor]
type = "plane"
material = "floor"
size = [8, 8]
[objects.ball]
type = "sphere"
material = "grey"
radius = 0.5
transform = { translate = [0, 0.5, 0] }
)";

TEST(Compare, OnlySwapsTheNamedApproximationOnTheSameSamples) {
  auto dir = test::temp_dir("compare-only");
  auto scene = test::write_file(dir / "spot.toml", kSpotOverChecker);
  CompareOptions options;
  options.out_dir = (dir / "out").string();
  options.render = test::quiet();
  const double full = run_compare(scene.string(), {}, options).comparison.image.rmse;
  EXPECT_GT(full, 0.0);  // the filter and the pixel noise
  options.only = "lights.spot.shadow";
  EXPECT_EQ(run_compare(scene.string(), {}, options).comparison.image.rmse, 0.0);

  const std::vector<Override> map = {{"lights.spot.shadow.method", "map"}};
  const CompareResult only_map = run_compare(scene.string(), map, options);
  EXPECT_GT(only_map.comparison.image.rmse, 0.0);
  nlohmann::json report = nlohmann::json::parse(std::ifstream(dir / "out" / "report.json"));
  EXPECT_EQ(report["only"], "lights.spot.shadow");
  EXPECT_EQ(report["spp"]["reference"].get<int>(), 4);
  EXPECT_TRUE(report["approximations"]["lights.spot.shadow"]["swapped"].get<bool>());
  EXPECT_FALSE(report["approximations"]["textures.board"]["swapped"].get<bool>());
  EXPECT_EQ(report["approximations"]["lights.spot.shadow"]["setting"], "method = \"map\"");
  EXPECT_EQ(report["approximations"]["lights.spot.shadow"]["reference"], "method = \"ray\"");
  // The map's worst regions, cropped from both films and the error image.
  ASSERT_FALSE(report["worst_regions"].empty());
  for (const char* crop : {"crop_1_approx.png", "crop_1_reference.png", "crop_1_error.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / crop)) << crop;

  options.only = "lights.spot.shadw";
  try {
    run_compare(scene.string(), {}, options);
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'lights.spot.shadow'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace mapray
