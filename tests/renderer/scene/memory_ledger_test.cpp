// The memory budget while a scene builds: a ledger refuses the charge that would pass it and
// names what it holds; two baked textures that each fit the budget are refused together, and
// a light map is charged on top of a bake.
#include "renderer/scene/memory_ledger.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "renderer/pipeline/build.h"
#include "renderer/pipeline/memory_budget.h"
#include "renderer/pipeline/scene_loader.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

TEST(MemoryLedger, RefusesTheChargeThatPassesTheBudgetAndNamesWhatItHolds) {
  MemoryLedger ledger(1000, 400, "the film");
  ledger.charge(FileLoc{"s.toml", 3, 1}, "the bake of texture 'a'", 500, "raise it");
  EXPECT_EQ(ledger.total_bytes(), 900u);
  const SceneError e = test::thrown_scene_error(
      [&] {
        ledger.charge(FileLoc{"s.toml", 9, 1}, "the bake of texture 'b'", 200, "raise its size");
      },
      "a charge past the budget was taken");
  const std::string message = e.what();
  EXPECT_EQ(e.loc().line, 9);
  EXPECT_NE(message.find("the bake of texture 'b'"), std::string::npos) << message;
  EXPECT_NE(message.find("the estimate of the film"), std::string::npos) << message;
  EXPECT_NE(message.find("the bake of texture 'a'"), std::string::npos) << message;
  EXPECT_NE(message.find("raise its size or raise --max-memory"), std::string::npos) << message;
  EXPECT_EQ(ledger.total_bytes(), 900u);  // the refused charge is not held
  ASSERT_EQ(ledger.charges().size(), 1u);
}

TEST(MemoryLedger, WithoutABudgetRecordsEveryCharge) {
  MemoryLedger ledger;
  ledger.charge(FileLoc{}, "a", uint64_t(1) << 40, "");
  ledger.charge(FileLoc{}, "b", uint64_t(1) << 40, "");
  EXPECT_EQ(ledger.charges().size(), 2u);
}

// Two marble spheres, each with its own texture (baked to the same voxel size where `baked`
// says so), and `extra` appended.
std::string spheres(bool bake_a, bool bake_b, const std::string& extra = "") {
  std::string text = R"(format = 1
[render]
resolution = [32, 24]
[camera]
position = [0, 0, 6]
look_at = [0, 0, 0]
[lights.key]
type = "point"
position = [0, 3, 4]
intensity = 20
)";
  for (const char* name : {"a", "b"}) {
    const std::string n = name;
    const bool baked = n == "a" ? bake_a : bake_b;
    text += "[textures." + n + "]\ntype = \"marble\"\n";
    if (baked) text += "bake = { voxel_size = 0.02 }\n";
    text += "[materials." + n + "]\ntype = \"diffuse\"\nalbedo = \"" + n + "\"\n";
    text += "[objects." + n + "]\ntype = \"sphere\"\nmaterial = \"" + n + "\"\n";
    text += std::string("transform = { translate = [") + (n == "a" ? "-1.2" : "1.2") +
            ", 0, 0] }\n";
  }
  return text + extra;
}

// What building `desc` charges, with no budget.
std::vector<MemoryLedger::Charge> charges_of(const SceneDesc& desc) {
  MemoryLedger unbudgeted;
  build_scene(desc, 1, nullptr, &unbudgeted);
  return unbudgeted.charges();
}

// Builds `desc` under `budget`, charging as render_scene does.
void build_under(const SceneDesc& desc, uint64_t budget) {
  MemoryLedger ledger = budget_ledger(desc, budget);
  build_scene(desc, 1, nullptr, &ledger);
}

TEST(MemoryLedger, TwoBakesThatEachFitAreRefusedTogether) {
  const SceneDesc both = load_scene_from_string(spheres(true, true), "two.toml");
  const std::vector<MemoryLedger::Charge> charges = charges_of(both);
  ASSERT_EQ(charges.size(), 2u);
  const uint64_t larger = std::max(charges[0].bytes, charges[1].bytes);
  const uint64_t smaller = std::min(charges[0].bytes, charges[1].bytes);
  // Each band is a few MiB; the same sphere and voxel size give near the same size.
  ASSERT_GT(smaller, uint64_t(1) << 20);
  ASSERT_GT(smaller, larger * 3 / 4);
  const uint64_t estimate = estimate_render_memory(both).total_bytes();
  const uint64_t budget = estimate + larger * 3 / 2;  // one bake fits, two do not

  for (const bool a_alone : {true, false}) {  // each alone fits
    const SceneDesc one = load_scene_from_string(spheres(a_alone, !a_alone), "one.toml");
    EXPECT_NO_THROW(build_under(one, budget)) << a_alone;
  }
  const SceneError e = test::thrown_scene_error(
      [&] { build_under(both, budget); }, "two bakes past the budget were built");
  const std::string message = e.what();
  EXPECT_NE(message.find("more than the memory budget"), std::string::npos) << message;
  EXPECT_NE(message.find("raise its 'voxel_size'"), std::string::npos) << message;
  EXPECT_NE(message.find("the bake of texture '"), std::string::npos) << message;
}

TEST(MemoryLedger, ALightMapIsChargedOnTopOfTheBakes) {
  const std::string floor = R"([materials.grey]
type = "diffuse"
albedo = [0.5, 0.5, 0.5]
[objects.floor]
type = "plane"
material = "grey"
size = [8, 8]
transform = { translate = [0, -1, 0] }
lightmap = { luxel_size = 0.01 }
)";
  const SceneDesc desc = load_scene_from_string(spheres(true, true, floor), "lit.toml");
  const std::vector<MemoryLedger::Charge> charges = charges_of(desc);
  ASSERT_EQ(charges.size(), 3u);
  EXPECT_EQ(charges[2].what, "the light map of object 'floor'");
  // 800 x 800 luxels and one light's irradiance: several MiB.
  EXPECT_GT(charges[2].bytes, uint64_t(800 * 800 * 12));
  const uint64_t bakes = charges[0].bytes + charges[1].bytes;
  const uint64_t budget = estimate_render_memory(desc).total_bytes() + bakes + charges[2].bytes / 2;
  const SceneError e = test::thrown_scene_error(
      [&] { build_under(desc, budget); }, "a light map past the budget was built");
  const std::string message = e.what();
  EXPECT_NE(message.find("the light map of object 'floor'"), std::string::npos) << message;
  EXPECT_NE(message.find("'luxel_size'"), std::string::npos) << message;
}

}  // namespace
}  // namespace mapray
