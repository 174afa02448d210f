// Where Embree's subdivision patches meet; see embree_patch_seams.h.
#include "renderer/shapes/embree_patch_seams.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace mapray {

namespace {

// How close to a patch's border a grid point is on it: far below the spacing of Embree's points
// (1/2048 of a sub-patch at level 4096), far above the bits two patches disagree by.
constexpr float kOnBorder = 1e-4f;

bool near(float x, float target) { return std::fabs(x - target) < kOnBorder; }

// Sub-patch i's (0,0) in a face of other than 4 corners.
float origin_u(int i) { return 2.0f * float(i & 3) + 0.5f; }
float origin_v(int i) { return 2.0f * float((i >> 2) & 3) + 0.5f; }

// The segments Embree puts along an edge of `level` in a face of `size` corners.
int edge_segments(int size, float level) {
  return size == 4 ? std::max(1, int(level)) : 2 * std::max(1, int(0.5f * level));
}

uint64_t edge_key(int a, int b) {
  return (uint64_t(uint32_t(std::min(a, b))) << 32) | uint32_t(std::max(a, b));
}

}  // namespace

PatchSeams::PatchSeams(const PolygonMesh& cage, const std::vector<float>& levels) {
  std::vector<unsigned> face_of;  // per corner
  for (size_t f = 0, first = 0; f < cage.face_sizes.size(); ++f) {
    first_corner_.push_back(first);
    first += size_t(cage.face_sizes[f]);
    face_of.resize(first, unsigned(f));
  }
  first_corner_.push_back(face_of.size());
  const auto vertex = [&](size_t corner) { return cage.face_vertices[corner]; };
  const auto next = [&](size_t corner) {
    const unsigned f = face_of[corner];
    return corner + 1 == first_corner_[f + 1] ? first_corner_[f] : corner + 1;
  };
  // Corners in order: the first that meets an edge or a vertex is the lowest face's.
  std::vector<std::pair<uint64_t, size_t>> edges;  // (edge, corner), sorted
  std::vector<size_t> vertex_first(cage.positions.size(), std::numeric_limits<size_t>::max());
  for (size_t c = 0; c < face_of.size(); ++c) {
    edges.emplace_back(edge_key(vertex(c), vertex(next(c))), c);
    size_t& first = vertex_first[size_t(vertex(c))];
    first = std::min(first, c);
  }
  std::sort(edges.begin(), edges.end());
  edge_owner_.resize(face_of.size());
  vertex_owner_.resize(face_of.size());
  seam_segments_.resize(face_of.size());
  for (size_t c = 0; c < face_of.size(); ++c) {
    const uint64_t key = edge_key(vertex(c), vertex(next(c)));
    const size_t owner =
        std::lower_bound(edges.begin(), edges.end(), std::pair(key, size_t(0)))->second;
    const unsigned face = face_of[owner];
    edge_owner_[c] = {face, int(owner - first_corner_[face]), vertex(owner) != vertex(c),
                      edge_segments(cage.face_sizes[face], levels[owner])};
    const size_t corner = vertex_first[size_t(vertex(c))];
    vertex_owner_[c] = {face_of[corner], int(corner - first_corner_[face_of[corner]])};
    seam_segments_[c] = std::max(1, int(0.5f * levels[c]));
  }
}

PatchPoint PatchSeams::corner_point(unsigned face, int corner) const {
  const CornerOwner& owner = vertex_owner_[first_corner_[face] + size_t(corner)];
  const size_t size = first_corner_[owner.face + 1] - first_corner_[owner.face];
  if (size != 4) return shared(owner.face, origin_u(owner.corner), origin_v(owner.corner));
  static const float kU[4] = {0, 1, 1, 0}, kV[4] = {0, 0, 1, 1};
  return shared(owner.face, kU[owner.corner], kV[owner.corner]);
}

PatchPoint PatchSeams::edge_point(size_t corner, float t) const {
  const EdgeOwner& owner = edge_owner_[corner];
  const int segments = owner.segments;
  int k = std::clamp(int(std::lround(t * float(segments))), 0, segments);
  if (owner.reversed) k = segments - k;
  const int size = int(first_corner_[owner.face + 1] - first_corner_[owner.face]);
  if (k == 0) return corner_point(owner.face, owner.edge);
  if (k == segments) return corner_point(owner.face, (owner.edge + 1) % size);
  const float along = float(k) / float(segments), back = float(segments - k) / float(segments);
  if (size == 4) {
    switch (owner.edge) {
      case 0: return shared(owner.face, along, 0.0f);
      case 1: return shared(owner.face, 1.0f, along);
      case 2: return shared(owner.face, back, 1.0f);
      default: return shared(owner.face, 0.0f, back);
    }
  }
  // The first half is sub-patch `edge`'s bottom (r = 0), the second the next one's left (s = 0).
  if (2 * k <= segments)
    return shared(owner.face, origin_u(owner.edge) + 2.0f * along, origin_v(owner.edge));
  const int second = (owner.edge + 1) % size;
  return shared(owner.face, origin_u(second), origin_v(second) + 2.0f * back);
}

PatchPoint PatchSeams::seam_point(unsigned face, int seam, float w) const {
  // Sub-patch `seam`'s right side (s = 1): from the middle of edge `seam` to the centre.
  const int segments = seam_segments_[first_corner_[face] + size_t(seam)];
  const int k = std::clamp(int(std::lround(w * float(segments))), 0, segments);
  if (k == 0) return edge_point(first_corner_[face] + size_t(seam), 0.5f);
  if (k == segments) return shared(face, origin_u(0) + 1.0f, origin_v(0) + 1.0f);
  return shared(face, origin_u(seam) + 1.0f, origin_v(seam) + float(k) / float(segments));
}

PatchPoint PatchSeams::canonical_in_quad(unsigned face, float u, float v) const {
  const bool u0 = near(u, 0.0f), u1 = near(u, 1.0f), v0 = near(v, 0.0f), v1 = near(v, 1.0f);
  if (v0 && (u0 || u1)) return corner_point(face, u0 ? 0 : 1);
  if (v1 && (u0 || u1)) return corner_point(face, u1 ? 2 : 3);
  const size_t first = first_corner_[face];
  if (v0) return edge_point(first, u);
  if (u1) return edge_point(first + 1, v);
  if (v1) return edge_point(first + 2, 1.0f - u);
  if (u0) return edge_point(first + 3, 1.0f - v);
  return {face, u, v};
}

PatchPoint PatchSeams::canonical_in_polygon(unsigned face, float u, float v) const {
  const int size = int(first_corner_[face + 1] - first_corner_[face]);
  const int column = int(std::lround((u - 1.0f) / 2.0f)), row = int(std::lround((v - 1.0f) / 2.0f));
  const int i = column + 4 * row;
  if (column < 0 || column > 3 || row < 0 || i >= size) return {face, u, v};
  const float s = u - origin_u(i), r = v - origin_v(i);
  const bool s0 = near(s, 0.0f), s1 = near(s, 1.0f), r0 = near(r, 0.0f), r1 = near(r, 1.0f);
  const size_t first = first_corner_[face];
  const int before = (i + size - 1) % size;
  if (s0 && r0) return corner_point(face, i);
  if (s1 && r1) return shared(face, origin_u(0) + 1.0f, origin_v(0) + 1.0f);
  if (r0) return edge_point(first + size_t(i), 0.5f * s);
  if (s0) return edge_point(first + size_t(before), 1.0f - 0.5f * r);
  if (s1) return seam_point(face, i, r);
  if (r1) return seam_point(face, before, s);
  return {face, u, v};
}

PatchPoint PatchSeams::canonical(unsigned face, float u, float v) const {
  if (face + 1 >= first_corner_.size()) return {face, u, v};
  return first_corner_[face + 1] - first_corner_[face] == 4 ? canonical_in_quad(face, u, v)
                                                            : canonical_in_polygon(face, u, v);
}

PatchPoint PatchSeams::shared(unsigned face, float u, float v) { return {face, u, v, true}; }

size_t PatchSeams::memory_bytes() const {
  return first_corner_.size() * sizeof(size_t) + edge_owner_.size() * sizeof(EdgeOwner) +
         vertex_owner_.size() * sizeof(CornerOwner) + seam_segments_.size() * sizeof(int);
}

}  // namespace mapray
