#include "tests/fuzz/hostile_grids.h"

#include <openvdb/openvdb.h>

#include <cmath>
#include <filesystem>
#include <limits>

namespace mapray::fuzz {

namespace {

namespace fs = std::filesystem;

template <typename GridT>
typename GridT::Ptr ball(const std::string& name, const typename GridT::ValueType& value,
                         int offset = 0) {
  auto grid = GridT::create();
  grid->setName(name);
  grid->setTransform(openvdb::math::Transform::createLinearTransform(1.0 / 16.0));
  auto accessor = grid->getAccessor();
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j)
      for (int k = -4; k <= 4; ++k)
        if (i * i + j * j + k * k <= 16) accessor.setValue(openvdb::Coord(i + offset, j, k), value);
  return grid;
}

std::string write(const fs::path& path, const openvdb::GridPtrVec& grids) {
  openvdb::io::File file(path.string());
  file.write(grids);
  file.close();
  return path.string();
}

}  // namespace

std::vector<std::string> make_hostile_grids(const std::string& folder) {
  openvdb::initialize();
  const fs::path dir(folder);
  fs::create_directories(dir);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<std::string> paths;
  paths.push_back(write(dir / "swapped-types.vdb",
                        {ball<openvdb::Vec3SGrid>("density", openvdb::Vec3s(0.5f)),
                         ball<openvdb::FloatGrid>("velocity", 0.5f)}));
  paths.push_back(write(dir / "nan-voxels.vdb", {ball<openvdb::FloatGrid>("density", nan),
                                                 ball<openvdb::Vec3SGrid>(
                                                     "velocity", openvdb::Vec3s(inf, nan, 1))}));
  paths.push_back(write(dir / "far-voxels.vdb", {ball<openvdb::FloatGrid>("density", 1.0f, 1 << 28),
                                                 ball<openvdb::FloatGrid>("velocity", 1.0f,
                                                                          -(1 << 28))}));
  // Transforms OpenVDB itself may refuse to make: those it refuses are left out.
  try {
    auto stretched = ball<openvdb::FloatGrid>("density", 0.5f);
    openvdb::math::Mat4d scale = openvdb::math::Mat4d::identity();
    scale.preScale(openvdb::Vec3d(1.0, 1e6, 1e-6));
    stretched->setTransform(openvdb::math::Transform::createLinearTransform(scale));
    auto rotated = ball<openvdb::FloatGrid>("velocity", 0.5f);
    rotated->transform().preRotate(0.7, openvdb::math::Y_AXIS);
    paths.push_back(write(dir / "transforms.vdb", {stretched, rotated}));
  } catch (const openvdb::Exception&) {
  }
  try {
    auto tiny = ball<openvdb::FloatGrid>("density", 0.5f);
    tiny->setTransform(openvdb::math::Transform::createLinearTransform(1e-30));
    paths.push_back(write(dir / "tiny-voxels.vdb", {tiny}));
  } catch (const openvdb::Exception&) {
  }
  return paths;
}

}  // namespace mapray::fuzz
