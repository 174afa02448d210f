// VdbGrid: a baked field sampled back, its sparsity and its memory.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

#include <openvdb/openvdb.h>

#include "tests/test_util.h"
#include "textures/solid/vdb_grid.h"

namespace mapray {
namespace {

namespace fs = std::filesystem;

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
  // Beyond the voxel indices an int32 holds, and at NaN: the background, outside.
  for (const glm::vec3 p : {glm::vec3(1e12f, 0.0f, 0.0f), glm::vec3(0.0f, NAN, 0.0f)}) {
    for (auto sampling : {VdbGrid::Sampling::kPoint, VdbGrid::Sampling::kQuadratic}) {
      bool inside = true;
      EXPECT_EQ(grid.sample(p, sampling, &inside), 0.0f);
      EXPECT_FALSE(inside);
    }
  }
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

// Points on the unit sphere, about `spacing` apart in latitude and longitude.
std::vector<glm::vec3> sphere_points(float spacing) {
  std::vector<glm::vec3> points;
  const int rows = int(std::ceil(3.1416f / spacing));
  for (int j = 0; j <= rows; ++j) {
    const float theta = 3.14159265f * float(j) / float(rows);
    const int around = std::max(1, int(std::ceil(6.2832f * std::sin(theta) / spacing)));
    for (int i = 0; i < around; ++i) {
      const float phi = 6.28318531f * float(i) / float(around);
      points.emplace_back(std::sin(theta) * std::cos(phi), std::cos(theta),
                          std::sin(theta) * std::sin(phi));
    }
  }
  return points;
}

float wavy(const glm::vec3& p) {
  return std::sin(3.0f * p.x) * std::cos(2.0f * p.y) + 0.5f * std::sin(4.0f * p.z);
}

// The band around points half a voxel apart holds, for every point of the surface between
// them, every voxel a lookup of its kind reads, each with the field at its centre; it holds
// far fewer voxels than the box around the sphere, and a lookup off the surface reads voxels it
// does not hold.
TEST(VdbGrid, NarrowBandHoldsWhatLookupsOnTheSurfaceRead) {
  const float s = 0.02f;
  const std::vector<glm::vec3> probes = sphere_points(0.013f);  // other points, finer
  const uint64_t box = 101ull * 101ull * 101ull;                // voxels -50..50 on each axis
  for (auto sampling :
       {VdbGrid::Sampling::kPoint, VdbGrid::Sampling::kTrilinear, VdbGrid::Sampling::kQuadratic}) {
    // A point of the unit sphere lies within one lattice spacing of a lattice point.
    const VdbGrid band =
        VdbGrid::narrow_band(sphere_points(0.5f * s), s, sampling, 0.5f * s, wavy, 9.0f);
    size_t missing = 0;
    for (const glm::vec3& p : probes) {
      bool inside = false;
      band.sample(p, sampling, &inside);
      missing += !inside;
    }
    EXPECT_EQ(missing, 0u) << int(sampling);
    bool inside = true;
    band.sample(glm::vec3(0.9f, 0.0f, 0.0f), sampling, &inside);  // 5 voxels inside the sphere
    EXPECT_FALSE(inside) << int(sampling);
    // A shell as thick as the tolerance on both sides and the lookup's stencil, 2 to 4
    // voxels along the normal: 4 pi 50^2 voxels of surface times that, times 1.5 for the
    // voxels a surface crosses obliquely (the mean of |n.x| + |n.y| + |n.z| over a sphere).
    const double shell = 4.0 * 3.14159265 * 2500.0 * 1.5 * (1.0 + VdbGrid::stencil_width(sampling));
    EXPECT_LT(double(band.active_voxel_count()), shell) << int(sampling);
    EXPECT_LT(band.active_voxel_count(), box / 5);
  }
  const VdbGrid band = VdbGrid::narrow_band(sphere_points(0.5f * s), s,
                                            VdbGrid::Sampling::kTrilinear, 0.5f * s, wavy, 9.0f);
  EXPECT_EQ(band.voxel({50, 0, 0}), wavy(glm::vec3(50, 0, 0) * s));  // on the surface: stored
  EXPECT_EQ(band.voxel({0, 0, 0}), 9.0f);                              // the centre: background
  EXPECT_LT(band.memory_bytes(), band.dense_bytes());
  EXPECT_GT(band.leaf_count(), 0u);
}

// Trilinear interpolation of a wavy field errs as the square of the voxel size: the slope
// of log error against log size over four sizes is about 2.
TEST(VdbGrid, TrilinearErrorFallsAsTheSquareOfTheVoxelSize) {
  const std::vector<glm::vec3> probes = sphere_points(0.021f);
  std::vector<double> log_size, log_error;
  for (float s : {0.2f, 0.1f, 0.05f, 0.025f}) {
    const VdbGrid band = VdbGrid::narrow_band(sphere_points(0.5f * s), s,
                                              VdbGrid::Sampling::kTrilinear, 0.5f * s, wavy);
    double squared = 0.0;
    for (const glm::vec3& p : probes) {
      const double e = band.sample(p, VdbGrid::Sampling::kTrilinear) - wavy(p);
      squared += e * e;
    }
    log_size.push_back(std::log(double(s)));
    log_error.push_back(0.5 * std::log(squared / double(probes.size())));
  }
  const double mean_x = (log_size[0] + log_size[1] + log_size[2] + log_size[3]) / 4.0;
  const double mean_y = (log_error[0] + log_error[1] + log_error[2] + log_error[3]) / 4.0;
  double sxy = 0.0, sxx = 0.0;
  for (size_t i = 0; i < 4; ++i) {
    sxy += (log_size[i] - mean_x) * (log_error[i] - mean_y);
    sxx += (log_size[i] - mean_x) * (log_size[i] - mean_x);
  }
  const double slope = sxy / sxx;
  EXPECT_GT(slope, 1.8);
  EXPECT_LT(slope, 2.2);
}

// Written and read back, a grid samples to the same bits with every sampler, and keeps its
// metadata.
TEST(VdbGrid, FileRoundTripIsExact) {
  const VdbGrid band = VdbGrid::narrow_band(sphere_points(0.02f), 0.04f,
                                            VdbGrid::Sampling::kQuadratic, 0.02f, wavy, 0.5f);
  const std::string path = (test::temp_dir("vdb-round-trip") / "band.vdb").string();
  band.write(path, "band", {{"mapray.texture", "band"}});
  const VdbGrid read = VdbGrid::read(path, "band");
  EXPECT_EQ(read.active_voxel_count(), band.active_voxel_count());
  EXPECT_EQ(read.metadata("mapray.texture"), "band");
  EXPECT_FLOAT_EQ(read.voxel_size(), 0.04f);
  for (const glm::vec3& p : sphere_points(0.05f)) {
    for (auto sampling :
         {VdbGrid::Sampling::kPoint, VdbGrid::Sampling::kTrilinear, VdbGrid::Sampling::kQuadratic})
      ASSERT_EQ(read.sample(p, sampling), band.sample(p, sampling));
  }
}

// assets/smoke_ball.vdb, written by pyopenvdb (tools/make_vdb_asset.py): its float grid reads
// back as the script computed it and its vector grid as RGB; a grid of another type, a missing
// grid and a missing file are refused with what is wrong.
TEST(VdbGrid, ReadsAFileAnotherToolWrote) {
  const std::string path = (test::source_dir() / "scenes/assets/smoke_ball.vdb").string();
  const VdbGrid density = VdbGrid::read(path, "density");
  EXPECT_FLOAT_EQ(density.voxel_size(), 1.0f / 16.0f);
  auto expected = [](int i, int j, int k) {
    const double x = i / 16.0, y = j / 16.0, z = k / 16.0;
    return float(0.5 + 0.5 * std::sin(4.0 * x) * std::cos(3.0 * y) * std::sin(5.0 * z));
  };
  EXPECT_NEAR(density.voxel({8, 4, 2}), expected(8, 4, 2), 1e-6f);
  EXPECT_NEAR(density.voxel({-3, 7, -9}), expected(-3, 7, -9), 1e-6f);
  EXPECT_EQ(density.voxel({20, 20, 20}), 0.0f);  // outside the ball: the background
  auto message = [&](const std::string& file, const std::string& grid, bool about_grid) {
    try {
      VdbGrid::read(file, grid);
    } catch (const VdbFileError& e) {
      EXPECT_EQ(e.about_grid, about_grid) << e.what();
      return std::string(e.what());
    }
    ADD_FAILURE() << "read " << grid << " of " << file;
    return std::string();
  };
  const VdbGrid velocity = VdbGrid::read(path, "velocity");  // (-y, x, 0), as RGB
  EXPECT_TRUE(velocity.is_vector());
  const glm::vec3 rgb = velocity.sample_rgb(glm::vec3(8, 4, 2) / 16.0f, VdbGrid::Sampling::kPoint);
  EXPECT_NEAR(rgb.x, -4.0f / 16.0f, 1e-6f);
  EXPECT_NEAR(rgb.y, 8.0f / 16.0f, 1e-6f);
  EXPECT_EQ(rgb.z, 0.0f);
  EXPECT_NE(message(path, "mask", true).find("holds bool values"), std::string::npos);
  EXPECT_NE(message(path, "smoke", true).find("(its grids: 'density', 'mask', 'velocity')"),
            std::string::npos);
  EXPECT_NE(message(path + ".missing", "density", false).find("cannot read"), std::string::npos);
}

// A file's grid is sized from its metadata before it is read (the render's memory estimate):
// the bytes it holds once read, and the same errors as reading it.
TEST(VdbGrid, SizesAFilesGridWithoutReadingIt) {
  const std::string path = (test::source_dir() / "scenes/assets/smoke_ball.vdb").string();
  EXPECT_EQ(VdbGrid::file_grid_bytes(path, "density"),
            VdbGrid::read(path, "density").memory_bytes());
  EXPECT_EQ(VdbGrid::file_grid_bytes(path, "velocity"),
            VdbGrid::read(path, "velocity").memory_bytes());
  EXPECT_THROW(VdbGrid::file_grid_bytes(path, "smoke"), VdbFileError);
  EXPECT_THROW(VdbGrid::file_grid_bytes(path + ".missing", "density"), VdbFileError);
}

// The bytes of assets/smoke_ball.vdb (pyopenvdb's), to damage.
std::string smoke_ball_bytes() {
  std::ifstream in(test::source_dir() / "scenes/assets/smoke_ball.vdb", std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A grid file of (-y, x, 0) vectors over a ball of radius 6 voxels, as another tool writes it.
std::string vector_grid_file() {
  openvdb::initialize();
  auto grid = openvdb::Vec3SGrid::create();
  grid->setName("velocity");
  grid->setTransform(openvdb::math::Transform::createLinearTransform(1.0 / 16.0));
  auto accessor = grid->getAccessor();
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j)
      for (int k = -6; k <= 6; ++k)
        if (i * i + j * j + k * k <= 36)
          accessor.setValue(openvdb::Coord(i, j, k), openvdb::Vec3s(-j / 16.0f, i / 16.0f, 0.0f));
  const fs::path path = test::temp_dir("vdb-vector") / "velocity.vdb";
  openvdb::io::File file(path.string());
  file.write({grid});
  file.close();
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A file cut short anywhere is refused as unreadable (VdbFileError) at once, never with another
// exception: OpenVDB read on past the end of a cut file with sizes it never read, taking 13 s
// to fail at most lengths and ending in std::bad_alloc at some.
TEST(VdbGrid, AFileCutShortAnywhereIsRefusedAsUnreadable) {
  const std::string bytes = vector_grid_file();
  const fs::path cut = test::temp_dir("vdb-cut") / "cut.vdb";
  // Every length through the header, metadata and descriptors, then every 61st.
  for (size_t length = 0; length < bytes.size(); length += length < 400 ? 1 : 61) {
    test::write_file(cut, bytes.substr(0, length));
    SCOPED_TRACE(std::to_string(length) + " of " + std::to_string(bytes.size()) + " bytes");
    for (int reading = 0; reading < 2; ++reading) {
      try {
        if (reading)
          VdbGrid::read(cut.string(), "velocity");
        else
          VdbGrid::file_grid_bytes(cut.string(), "velocity");
      } catch (const VdbFileError& e) {
        EXPECT_NE(std::string(e.what()).find(cut.string()), std::string::npos) << e.what();
      } catch (const std::exception& e) {
        ADD_FAILURE() << (reading ? "read: " : "file_grid_bytes: ") << typeid(e).name() << ": "
                      << e.what();
      }
    }
  }
}

// A file whose grid data claim a buffer larger than memory (two bytes of its data set to 0xff,
// as the asset fuzzer found) is refused as damaged; it ended in std::bad_alloc.
TEST(VdbGrid, AGridThatClaimsTooMuchIsRefusedAsDamaged) {
  std::string bytes = smoke_ball_bytes();
  ASSERT_GT(bytes.size(), 71229u);
  bytes[71227] = bytes[71228] = '\xff';
  const fs::path path = test::temp_dir("vdb-claims") / "claims.vdb";
  test::write_file(path, bytes);
  try {
    VdbGrid::read(path.string(), "density");
    FAIL() << "a damaged grid was read";
  } catch (const VdbFileError& e) {
    EXPECT_NE(std::string(e.what()).find("is damaged"), std::string::npos) << e.what();
  }
}

// A grid whose metadata count is 2^32 - 1 (four bytes set to 0xff, as the asset fuzzer found)
// is refused before OpenVDB reads it; it took 6 GB and 12 s to fail.
TEST(VdbGrid, AHeaderThatClaimsMoreThanTheFileIsRefused) {
  std::string bytes = smoke_ball_bytes();
  ASSERT_GT(bytes.size(), 132u);
  const uint32_t huge = 0xffffffffu;
  std::memcpy(&bytes[128], &huge, sizeof huge);
  const fs::path path = test::temp_dir("vdb-header") / "header.vdb";
  test::write_file(path, bytes);
  for (int reading = 0; reading < 2; ++reading) {
    try {
      if (reading)
        VdbGrid::read(path.string(), "density");
      else
        VdbGrid::file_grid_bytes(path.string(), "density");
      FAIL() << "a grid claiming 2^32 - 1 metadata entries was read";
    } catch (const VdbFileError& e) {
      EXPECT_NE(std::string(e.what()).find("is cut short or damaged: a negative metadata count"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace mapray
