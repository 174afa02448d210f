#include "renderer/pipeline/texture_bake.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "renderer/core/errors.h"
#include "renderer/core/stopwatch.h"
#include "renderer/core/warnings.h"
#include "renderer/scene/toml_reader.h"

namespace mapray {

namespace {

// At least the longest a unit vector can become under the matrix's linear part: its
// Frobenius norm, a bound of the spectral norm.
float largest_scale(const glm::mat4& m) {
  const glm::mat3 l(m);
  return std::sqrt(glm::dot(l[0], l[0]) + glm::dot(l[1], l[1]) + glm::dot(l[2], l[2]));
}

// The shortest its columns get: for a rotation and a scale, how much a unit vector shrinks at
// most (what a footprint's finest extent in texture units needs).
float smallest_scale(const glm::mat4& m) {
  return std::min(
      {glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2]))});
}

struct BakeSurfaces {
  // Each surface's triangles (a tessellation made once) and its map to texture space.
  std::vector<std::pair<std::shared_ptr<const TriangleMesh>, glm::mat4>> placed;
  float margin = 0.0f;    // how far the true surfaces may stray from the triangles
  double area = 0.0;      // the triangles', in texture space
  float farthest = 0.0f;  // the largest coordinate of their corners, in texture space
};

BakeSurfaces bake_surfaces(const std::string& name, const SolidBakeDesc& desc,
                           const std::vector<const Shape*>& users,
                           const BakedSolidTexture& texture) {
  BakeSurfaces out;
  for (const Shape* shape : users) {
    if (!std::isfinite(shape->tessellation_error())) {
      throw SceneError(desc.loc, "texture '" + name + "' cannot be baked for object '" +
                                     shape->object() +
                                     "': its surface is made inside Embree (method = "
                                     "\"embree_subdiv\"); drop 'bake' or use method = "
                                     "\"opensubdiv\"");
    }
    const glm::mat4 to_texture =
        texture.exact().placement().texture_from_space *
        (texture.uses_object_point() ? shape->object_from_world() : glm::mat4(1.0f));
    out.margin = std::max(out.margin, shape->tessellation_error() * largest_scale(to_texture));
    std::shared_ptr<const TriangleMesh> mesh = shape->triangles();
    out.area += triangle_area(*mesh, to_texture);
    for (const glm::vec3& v : mesh->positions) {
      const glm::vec3 p(to_texture * glm::vec4(v, 1.0f));
      out.farthest = std::max({out.farthest, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    }
    out.placed.emplace_back(std::move(mesh), to_texture);
  }
  return out;
}

// The band's bytes at the texture's voxel size s: its area times its thickness in voxels (the
// tolerance on both sides and the voxels a lookup reads), 4 bytes a voxel, twice over for the
// leaves it fills partly; and the surface samples as sample_triangles counts them, 12 bytes
// each, twice over while their vector grows.
double estimated_bytes(const BakeSurfaces& surfaces, const BakedSolidTexture& texture) {
  const double s = texture.voxel_size();
  const double thickness =
      2.0 * texture.tolerance(surfaces.margin) / s + VdbGrid::stencil_width(texture.sampling());
  double samples = 0.0;
  for (const auto& [mesh, to_texture] : surfaces.placed)
    samples += triangle_sample_count(*mesh, to_texture, texture.sample_spacing());
  return surfaces.area / (s * s) * thickness * 4.0 * 2.0 + samples * 24.0;
}

// One voxel per pixel where the camera sees the surfaces finest (0 when it sees none).
float finest_footprint(const BakeSurfaces& surfaces, const Camera& camera) {
  float finest = INFINITY;
  const CameraFrame& eye = camera.frame();
  for (const auto& [triangles, to_texture] : surfaces.placed) {
    const TriangleMesh& mesh = *triangles;
    float longest = 0.0f;
    for (const glm::uvec3& t : mesh.triangles)
      for (int k = 0; k < 3; ++k)
        longest =
            std::max(longest, glm::distance(mesh.positions[t[k]], mesh.positions[t[(k + 1) % 3]]));
    std::vector<glm::vec3> points;
    sample_triangles(mesh, glm::mat4(1.0f), std::max(longest / 32.0f, 1e-6f), points);
    const float scale = smallest_scale(to_texture);
    for (const glm::vec3& p : points) {
      const float depth = glm::dot(p - eye.position, eye.forward);
      if (depth <= 0.0f || !camera.may_see_segment(p, p, 0.0f)) continue;
      finest = std::min(finest, camera.pixel_size_at(depth) * scale);
    }
  }
  return std::isfinite(finest) ? finest : 0.0f;
}

// A baked grid's lookups against the exact function's, timed on one thread at (up to
// 100 000 of) the surface points the band was made from: the best of 5 runs each, the two
// alternating (noise only slows a run down).
void time_lookups(const BakedSolidTexture& texture, const std::vector<glm::vec3>& points,
                  GridFigures& figures) {
  const size_t step = std::max<size_t>(1, points.size() / 100000);
  auto rate = [&](auto&& lookup) {
    const auto start = std::chrono::steady_clock::now();
    float sum = 0.0f;
    size_t n = 0;
    for (size_t i = 0; i < points.size(); i += step, ++n) sum += lookup(points[i]);
    const double s = seconds_since(start);
    volatile float keep = sum;  // the loop is not optimised away
    (void)keep;
    return s > 0.0 ? double(n) / s : 0.0;
  };
  for (int run = 0; run < 5; ++run) {
    figures.lookups_per_s =
        std::max(figures.lookups_per_s, rate([&](const glm::vec3& p) {  // as a lookup reads it
                   bool inside = false;
                   const float value = texture.grid()->sample(p, texture.sampling(), &inside);
                   return inside ? value : -value;
                 }));
    figures.exact_per_s =
        std::max(figures.exact_per_s,
                 rate([&](const glm::vec3& p) { return texture.exact().value_at(p, 0.0f); }));
  }
}

}  // namespace

GridFigures grid_figures(const VdbGrid& grid) {
  GridFigures figures;
  figures.voxel_size = grid.voxel_size();
  figures.active_voxels = grid.active_voxel_count();
  figures.leaf_nodes = grid.leaf_count();
  figures.dense_bytes = grid.dense_bytes();
  return figures;
}

GridFigures bake_texture(const std::string& name, const SolidBakeDesc& desc,
                         const std::vector<const Shape*>& users, const Camera& camera,
                         BakedSolidTexture& texture, MemoryLedger* ledger) {
  const BakeSurfaces surfaces = bake_surfaces(name, desc, users, texture);
  const double gib = double(uint64_t(1) << 30), cap = double(kMaxBakeBytes);
  double s = desc.voxel_size;
  if (s == 0.0 && !surfaces.placed.empty()) {  // "auto"
    s = finest_footprint(surfaces, camera);
    if (s == 0.0) {
      throw SceneError(desc.loc, "texture '" + name +
                                     "': voxel_size \"auto\" found no surface of it in view; "
                                     "give a voxel size");
    }
    texture.set_voxel_size(float(s));
    const double bytes = estimated_bytes(surfaces, texture);
    if (bytes > cap) {
      const double fit = s * std::sqrt(bytes / cap) * 1.05;
      report_warning("texture '" + name + "': voxel_size \"auto\" would be " + exact_decimal(s) +
                     " (" + exact_decimal(std::round(bytes / gib * 10.0) / 10.0) +
                     " GiB); coarsened to " + exact_decimal(fit) + " to fit " +
                     exact_decimal(cap / gib) + " GiB");
      s = fit;
    }
  }
  if (s == 0.0) s = 1.0;  // "auto" with no surface to bake: an empty grid
  texture.set_voxel_size(float(s));
  if (!(surfaces.farthest / s < 0.5 * double(VdbGrid::kMaxIndex))) {
    throw SceneError(
        desc.loc, "texture '" + name + "': its surfaces reach " + exact_decimal(surfaces.farthest) +
                      " texture units from its origin, more voxels of " + exact_decimal(s) +
                      " than a grid can address (2^30 on each "
                      "axis); raise 'voxel_size' or move the texture's origin");
  }
  const double bytes = estimated_bytes(surfaces, texture);
  if (bytes > cap * 1.1) {
    throw SceneError(
        desc.loc, "texture '" + name + "': a bake at voxel_size " + exact_decimal(s) +
                      " would hold about " + exact_decimal(std::round(bytes / gib * 10.0) / 10.0) +
                      " GiB for its surfaces' area " + exact_decimal(surfaces.area) +
                      ", more than " + exact_decimal(cap / gib) + " GiB: raise 'voxel_size'");
  }
  if (ledger) {
    ledger->charge(desc.loc, "the bake of texture '" + name + "' at voxel_size " + exact_decimal(s),
                   static_cast<uint64_t>(bytes), "raise its 'voxel_size'");
  }
  std::vector<glm::vec3> points;
  for (const auto& [mesh, to_texture] : surfaces.placed)
    sample_triangles(*mesh, to_texture, texture.sample_spacing(), points);
  texture.bake(points, surfaces.margin);
  GridFigures figures = grid_figures(*texture.grid());
  time_lookups(texture, points, figures);
  return figures;
}

}  // namespace mapray
