// VdbGrid: a baked field sampled back, its sparsity and its memory.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <stdexcept>

#include "textures/solid/vdb_grid.h"

namespace mapray {
namespace {

float linear(const glm::vec3& p) {
  return p.x + 2.0f * p.y + 3.0f * p.z;
}

// Voxels -8..8 on each axis at 0.25 world units: the box [-2, 2]^3, |f| <= 12 there.
const VoxelBox kBox{glm::ivec3(-8), glm::ivec3(8)};
constexpr float kVoxel = 0.25f;

TEST(VdbGrid, StoresEveryVoxelOfTheBox) {
  const VdbGrid grid = VdbGrid::from_field(kBox, kVoxel, linear);
  EXPECT_EQ(grid.active_voxel_count(), 17u * 17u * 17u);  // f = 0 at the origin is stored too
  EXPECT_EQ(grid.voxel_size(), kVoxel);
  // A voxel holds the field at its centre, (i, j, k) * voxel size, exactly.
  EXPECT_EQ(grid.voxel({3, -2, 5}), linear(glm::vec3(3, -2, 5) * kVoxel));
  EXPECT_EQ(grid.voxel({9, 0, 0}), 0.0f);  // outside the box: the background
}

TEST(VdbGrid, TrilinearSamplingReproducesALinearField) {
  const VdbGrid grid = VdbGrid::from_field(kBox, kVoxel, linear);
  // Trilinear interpolation is exact for a linear field; what remains is float rounding of the
  // stored values and of the weights: a few ulps of the largest |f| in the box (12).
  const float tolerance = 8.0f * FLT_EPSILON * 12.0f;
  int checked = 0;
  for (float x = -1.9f; x <= 1.9f; x += 0.37f) {
    for (float y = -1.9f; y <= 1.9f; y += 0.41f) {
      for (float z = -1.9f; z <= 1.9f; z += 0.43f) {
        const glm::vec3 p(x, y, z);  // off the voxel centres, inside the box by > 1 voxel
        ASSERT_NEAR(grid.sample(p), linear(p), tolerance) << x << " " << y << " " << z;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 11 * 10 * 9);
}

TEST(VdbGrid, SamplesBlendWithTheBackgroundOutsideTheBox) {
  const VdbGrid grid = VdbGrid::from_field(
      kBox, kVoxel, [](const glm::vec3&) { return 1.0f; },
      /*background=*/0.0f);
  EXPECT_EQ(grid.background(), 0.0f);
  EXPECT_FLOAT_EQ(grid.sample({0.1f, 0.2f, 0.3f}), 1.0f);
  EXPECT_EQ(grid.sample({5.0f, 0.0f, 0.0f}), 0.0f);  // beyond the box
  // Half way between the last voxel centre (x = 2) and the next (2.25, background): 1/2.
  EXPECT_FLOAT_EQ(grid.sample({2.125f, 0.0f, 0.0f}), 0.5f);
}

TEST(VdbGrid, MemoryGrowsWithTheFilledVoxels) {
  const VdbGrid small = VdbGrid::from_field(kBox, kVoxel, linear);
  const VdbGrid large = VdbGrid::from_field({glm::ivec3(-32), glm::ivec3(31)}, kVoxel, linear);
  // A leaf stores 8^3 floats however few of them are filled. Voxels -8..8 touch the leaves at
  // -8, 0 and 8 on each axis (27 leaves); -32..31 fills 8 per axis (512 leaves).
  constexpr uint64_t kLeafBytes = 8 * 8 * 8 * sizeof(float);
  EXPECT_GE(small.memory_bytes(), 27 * kLeafBytes);
  EXPECT_GE(large.memory_bytes(), 512 * kLeafBytes);
  EXPECT_GT(large.memory_bytes(), small.memory_bytes());
}

TEST(VdbGrid, RejectsAVoxelSizeThatIsNotPositive) {
  EXPECT_THROW(VdbGrid::from_field(kBox, 0.0f, linear), std::invalid_argument);
  EXPECT_THROW(VdbGrid::from_field(kBox, -1.0f, linear), std::invalid_argument);
  EXPECT_THROW(VdbGrid::from_field(kBox, NAN, linear), std::invalid_argument);
}

TEST(VdbGrid, AnEmptyBoxHoldsOnlyTheBackground) {
  const VdbGrid grid = VdbGrid::from_field(VoxelBox{}, kVoxel, linear, 7.0f);
  EXPECT_EQ(grid.active_voxel_count(), 0u);
  EXPECT_EQ(grid.sample({0.3f, 0.0f, 0.0f}), 7.0f);
}

}  // namespace
}  // namespace mapray
