// A scalar field stored in a sparse OpenVDB float grid: the storage a solid texture is baked
// into, and sampled from, when evaluating its procedure at every hit would cost too much.
//
// Method: voxel (i, j, k) holds the field's value at its centre, the world point
// (i, j, k) * voxel_size. Lookups interpolate trilinearly between the eight voxel centres
// around the point (OpenVDB's BoxSampler), so any field that is linear in x, y and z is
// reproduced exactly, up to float rounding, wherever those eight voxels were filled.
// Known failure modes: detail finer than two voxels is lost (a bake is a low-pass filter), and
// within one voxel of the filled box's faces the lookup blends with the background value.
//
// OpenVDB's headers cost about half a minute of compile time per translation unit, and its
// library 50 ms of every process's start: both stay in the VDB module (vdb_grid_impl.h), and
// this header names no OpenVDB type.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace mapray {

class VdbGridImpl;  // vdb_grid_impl.h

// Voxel indices from `lower` to `upper`, both included.
struct VoxelBox {
  glm::ivec3 lower{0};
  glm::ivec3 upper{-1};

  bool empty() const { return glm::any(glm::lessThan(upper, lower)); }
  uint64_t voxel_count() const {
    if (empty()) return 0;
    const glm::i64vec3 size = glm::i64vec3(upper) - glm::i64vec3(lower) + int64_t(1);
    return uint64_t(size.x * size.y * size.z);
  }
};

// A .vdb file that cannot be read or written as asked, as a sentence naming the file. Thrown
// by the VDB module and caught in mapray: its type is visible across the module's boundary.
class [[gnu::visibility("default")]] VdbFileError : public std::runtime_error {
 public:
  VdbFileError(const std::string& what, bool about_grid)
      : std::runtime_error(what), about_grid(about_grid) {}
  bool about_grid;  // the file reads, but not the grid asked for
};

class VdbGrid {
 public:
  // How a lookup reads the voxels around a point: the nearest voxel's value (OpenVDB's
  // PointSampler), the trilinear blend of the 8 around it (BoxSampler), or the quadratic
  // B-spline through the 27 around the nearest (QuadraticSampler).
  enum class Sampling { kPoint, kTrilinear, kQuadratic };
  // Voxel coordinates are int32: lookups at index points this far from the origin read the
  // background, and bands are not made there.
  static constexpr int kMaxIndex = 1 << 30;
  // How many voxels a lookup of each kind reads along each axis: 1, 2 or 3.
  static int stencil_width(Sampling sampling) {
    return sampling == Sampling::kPoint ? 1 : sampling == Sampling::kTrilinear ? 2 : 3;
  }

  // Fills every voxel of `box` with `field(centre)`, the centre in world units. Every filled
  // voxel is stored and active, even where its value equals the background; every other point
  // holds `background`. Throws std::invalid_argument for a voxel size that is not positive and
  // finite.
  static VdbGrid from_field(const VoxelBox& box, float voxel_size,
                            const std::function<float(const glm::vec3&)>& field,
                            float background = 0.0f);

  // A narrow band: every voxel that a lookup of `sampling` reads at any point within
  // `tolerance` (per axis, in world units) of one of `points`, filled with `field(centre)` in
  // parallel (the field must be safe to call from many threads). No other voxel is stored.
  // Throws std::invalid_argument as from_field does, and for a point kMaxIndex voxels or more
  // from the origin.
  static VdbGrid narrow_band(const std::vector<glm::vec3>& points, float voxel_size,
                             Sampling sampling, float tolerance,
                             const std::function<float(const glm::vec3&)>& field,
                             float background = 0.0f);

  // The float or vec3s grid `name` of a .vdb file, with the file's own transform (voxel size
  // and placement). Throws VdbFileError for a file that cannot be read, one without that grid
  // (naming the grids it has) and a grid of another type (naming it).
  static VdbGrid read(const std::string& path, const std::string& name);
  // The bytes read() would hold for that grid, from the file's metadata (the grid is not
  // loaded). Throws VdbFileError as read() does.
  static uint64_t file_grid_bytes(const std::string& path, const std::string& name);
  // Writes the grid as `name`, with string metadata, to a temporary file renamed to `path`
  // (no partial file). Throws VdbFileError.
  void write(const std::string& path, const std::string& name,
             const std::vector<std::pair<std::string, std::string>>& metadata) const;
  // The string metadata at `key`, or "".
  std::string metadata(const std::string& key) const;

  VdbGrid(VdbGrid&&) noexcept;
  VdbGrid& operator=(VdbGrid&&) noexcept;
  ~VdbGrid();

  // The trilinear interpolation of the voxel values around the world point `p`. Safe to call
  // from many threads at once.
  float sample(const glm::vec3& p) const;
  // The lookup of `sampling` at p (a vector grid's luminance, Rec. 709). With `inside`, also
  // whether every voxel it read is active (a lookup that reads any other blends in the
  // background).
  float sample(const glm::vec3& p, Sampling sampling, bool* inside = nullptr) const;
  // A vector grid's value (x, y, z as r, g, b), a float grid's as grey.
  glm::vec3 sample_rgb(const glm::vec3& p, Sampling sampling, bool* inside = nullptr) const;
  // Whether it is a vector grid (read from a file; bakes are float).
  bool is_vector() const;
  // The value stored at voxel (i, j, k), or the background.
  float voxel(const glm::ivec3& ijk) const;

  float voxel_size() const;
  float background() const;
  uint64_t active_voxel_count() const;
  uint64_t leaf_count() const;
  // The bytes a dense grid over the same bounding box would hold: every leaf of the box,
  // and this grid's tree above its leaves (a dense tree's may be larger).
  uint64_t dense_bytes() const;
  // Bytes held by the grid's tree (OpenVDB's own count: nodes, tiles and voxel buffers).
  uint64_t memory_bytes() const;

 private:
  explicit VdbGrid(std::unique_ptr<VdbGridImpl> impl);
  std::unique_ptr<VdbGridImpl> impl_;  // made by the VDB module
};

}  // namespace mapray
