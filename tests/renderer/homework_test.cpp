// `mapray report homework`: the measured table behaves as the lecture says each method does,
// and docs/shadows.md's copy of it is exactly what the command writes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/test_util.h"

namespace mapray {
namespace {

using test::read_file;

// The text with every number replaced by '#', and the numbers ("10,762" reads as 10762).
std::pair<std::string, std::vector<double>> split_numbers(const std::string& text) {
  std::string shape;
  std::vector<double> numbers;
  for (size_t i = 0; i < text.size();) {
    if (!std::isdigit(static_cast<unsigned char>(text[i]))) {
      shape += text[i++];
      continue;
    }
    std::string digits;
    while (i < text.size() &&
           (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.' ||
            (text[i] == ',' && i + 1 < text.size() &&
             std::isdigit(static_cast<unsigned char>(text[i + 1]))))) {
      if (text[i] != ',') digits += text[i];
      ++i;
    }
    numbers.push_back(std::stod(digits));
    shape += '#';
  }
  return {shape, numbers};
}

TEST(Homework, TableIsMeasuredAndMatchesTheReadme) {
  const auto dir = test::temp_dir("homework");
  const auto source = test::source_dir();
  const std::string command = std::string(MAPRAY_EXE) + " report homework --quiet --scenes " +
                              (source / "scenes/shadows/homework").string() + " -o " +
                              (dir / "out").string() + " 2>/dev/null";
  ASSERT_EQ(test::run_command(command), 0);
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "out" / "homework.json"));

  auto reproduced = [&](const char* method, const char* scene) {
    return j.at(method).at(scene).at("reproduced").get<double>();
  };
  // Self-shadowing: the block's own shadow.
  EXPECT_GT(j["map"]["self_shadow"]["ray_shadowed"].get<int>(), 500);
  EXPECT_EQ(reproduced("planar", "self_shadow"), 0.0);
  EXPECT_EQ(reproduced("projective", "self_shadow"), 0.0);
  EXPECT_GT(reproduced("map", "self_shadow"), 0.99);
  EXPECT_GT(reproduced("volume", "self_shadow"), 0.99);
  // Curved receivers: the dome.
  EXPECT_GT(j["map"]["curved_receiver"]["ray_shadowed"].get<int>(), 500);
  EXPECT_EQ(reproduced("planar", "curved_receiver"), 0.0);
  EXPECT_GT(reproduced("projective", "curved_receiver"), 0.95);
  EXPECT_GT(reproduced("map", "curved_receiver"), 0.95);
  EXPECT_GT(reproduced("volume", "curved_receiver"), 0.99);
  // Rendered from the light; extra primitives.
  auto stat = [&](const char* method, const char* key) {
    return j.at(method).at("curved_receiver").at(key).get<uint64_t>();
  };
  EXPECT_EQ(stat("planar", "light_view_rays"), 0u);
  EXPECT_EQ(stat("volume", "light_view_rays"), 0u);
  EXPECT_EQ(stat("projective", "light_view_rays"), 2048u * 2048u);
  EXPECT_EQ(stat("map", "light_view_rays"), 6u * 2048u * 2048u);  // a point light's cube
  EXPECT_GT(stat("planar", "extra_primitives"), 12u);
  EXPECT_GT(stat("volume", "extra_primitives"), 12u);
  EXPECT_EQ(stat("map", "extra_primitives"), 0u);
  EXPECT_EQ(stat("projective", "extra_primitives"), 0u);
  // Resolution artifacts: image methods improve with resolution; geometric ones have none.
  for (const char* method : {"map", "projective"}) {
    EXPECT_GT(j[method]["resolution_low"]["mismatch"].get<double>(),
              2.0 * j[method]["resolution_high"]["mismatch"].get<double>())
        << method;
  }
  for (const char* method : {"planar", "volume"})
    EXPECT_LT(j[method]["resolution_low"]["mismatch"].get<double>(), 1e-3) << method;

  const std::string table = read_file(dir / "out" / "homework.md");
  const std::string readme = read_file(source / "docs" / "shadows.md");
  const std::string begin = "<!-- homework table: begin -->\n",
                    end = "<!-- homework table: end -->";
  const size_t a = readme.find(begin), b = readme.find(end);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  // Same table; the measured shares may differ by a few edge points between CPUs (Embree's
  // kernels differ per instruction set), so numbers match to 2% or 0.01 (percentage points).
  const auto [readme_shape, readme_numbers] =
      split_numbers(readme.substr(a + begin.size(), b - a - begin.size()));
  const auto [shape, numbers] = split_numbers(table);
  const std::string stale =
      "docs/shadows.md's homework table is stale: paste " +
      (dir / "out" / "homework.md").string();
  ASSERT_EQ(readme_shape, shape) << stale;
  ASSERT_EQ(readme_numbers.size(), numbers.size()) << stale;
  for (size_t i = 0; i < numbers.size(); ++i)
    EXPECT_NEAR(readme_numbers[i], numbers[i], std::max(0.02 * numbers[i], 0.01)) << stale;
}

}  // namespace
}  // namespace mapray
