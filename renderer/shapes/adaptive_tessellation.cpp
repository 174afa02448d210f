// Adaptive tessellation of a displaced limit surface; see adaptive_tessellation.h.
#include "renderer/shapes/adaptive_tessellation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

namespace mapray {

namespace {

// How many times a rate is raised before it is kept (each step aims at E from the last
// measurement, so two or three are usual).
constexpr int kMaxRateSteps = 6;

// No segment is split once the undisplaced surface under it spans less than this share of E:
// where the height steps (a brick's edge), the displaced segment stays long however fine the
// split, and a unit's rate is one for all of it, so following the step would refine whole
// units far below the pixels (measured: 13 to 19 M triangles for the brick pair's reference at
// a quarter of E).
constexpr float kFinestSpacing = 1.0f;

// A point of the tessellation while it is built.
struct Sample {
  glm::vec3 position{0.0f};  // on the limit surface
  glm::vec3 normal{0.0f};    // the face's that made it
  glm::vec2 uv{0.0f};        // the same face's
  int face = 0;
  bool shared = false;  // on a cage edge or vertex: its normal is the mean over its faces
  bool seam = false;    // on a uv seam: one vertex per face
  glm::vec3 normal_sum{0.0f};
  int vertex = -1;  // its vertex, when it has one for all faces
};

struct ParamPoint {
  int point;
  glm::vec2 param;  // in the face being emitted
};

struct UnitEdge {
  std::pair<int, int> ends;  // point ids, the lower first
  int face = 0;              // the face that made it, whose parameters `from` and `to` are
  glm::vec2 from{0.0f};      // at ends.first
  glm::vec2 to{0.0f};        // at ends.second
  bool on_cage = false;      // lies on a cage edge (its points shared by two faces)
  bool seam = false;         // ... on a uv seam
  bool diagonal = false;     // cuts a quad's cell in two: takes the cell's sides' rate
  int rate = 1;
  std::vector<int> inner;  // the points between its ends, from the lower point id's end
};

// A face of the cage refined unit_level times, the domain of one inner rate.
struct Unit {
  int face = 0;
  std::array<int, 3> corner{};          // point ids, counter-clockwise
  std::array<glm::vec2, 3> param{};     // the corners' face parameters
  std::array<glm::ivec2, 3> lattice{};  // the corners' lattice coordinates in the face
  std::array<int, 3> edge{};            // unit edge k runs from corner k to corner k + 1
  int diagonal = -1;                    // which edge cuts a quad's cell, if one does
  int rate = 1;
  std::vector<int> inner;  // the inner lattice's points, (rate + 1)^2 slots, -1 if none
  int& inner_at(int a, int b) { return inner[size_t(a * (rate + 1) + b)]; }
};

class Tessellator {
 public:
  Tessellator(const PolygonMesh& cage, const LimitSurface& surface, const HeightAt& height,
              const Camera& camera, const AdaptiveRule& rule, int level)
      : cage_(cage),
        surface_(surface),
        height_(height),
        camera_(camera),
        rule_(rule),
        grid_(1 << level),
        max_rate_(1 << std::max(rule.max_level - level, 0)),
        view_margin_(kOutOfViewMargin * float(camera.width())) {
    out_.unit_level = level;
    size_t first = 0;
    for (int size : cage.face_sizes) {
      face_first_.push_back(first);
      first += size_t(size);
    }
  }

  LimitTessellation run() {
    find_seams();
    make_units();
    for (UnitEdge& edge : edges_) edge.rate = chord_rate(edge);
    check_count(false);  // before the costly sampling, by the chords alone
    for (UnitEdge& edge : edges_)
      if (!edge.diagonal) rate_edge(edge);
    rate_diagonals();
    check_count(false);
    for (Unit& unit : units_) rate_unit(unit);
    check_count(true);
    for (Unit& unit : units_) emit(unit);
    finish_normals();
    return std::move(out_);
  }

 private:
  const PolygonMesh& cage_;
  const LimitSurface& surface_;
  const HeightAt& height_;
  const Camera& camera_;
  const AdaptiveRule& rule_;
  const int grid_;                  // unit edges per cage edge
  const int max_rate_;              // segments per unit edge at rule.max_level
  const float view_margin_;         // pixels
  std::vector<size_t> face_first_;  // each face's first corner in the cage's lists
  std::vector<bool> seam_vertex_;
  std::set<std::pair<int, int>> seam_edges_;  // undirected, lower vertex first
  std::map<std::tuple<int, int, int>, int> grid_points_;
  std::vector<Sample> samples_;
  std::vector<Unit> units_;
  std::map<std::pair<int, int>, int> edge_index_;  // unit edge (lower, higher point) -> edges_
  std::vector<UnitEdge> edges_;
  std::map<std::pair<int, int>, int> face_vertex_;  // (shared point, face) -> vertex
  LimitTessellation out_;

  int face_size(int face) const { return cage_.face_sizes[size_t(face)]; }
  int cage_vertex(int face, int k) const {
    return cage_.face_vertices[face_first_[size_t(face)] + size_t(k)];
  }
  int cage_uv(int face, int k) const {
    return cage_.face_uvs[face_first_[size_t(face)] + size_t(k)];
  }

  // Cage vertices with several uv values, and cage edges whose two faces give one of its ends
  // different uv values.
  void find_seams() {
    seam_vertex_.assign(cage_.positions.size(), false);
    if (cage_.face_uvs.empty()) return;
    std::vector<int> uv_of(cage_.positions.size(), -1);
    std::map<std::pair<int, int>, std::pair<int, int>> edge_uvs;  // directed edge -> end uvs
    for (int f = 0; f < int(cage_.face_count()); ++f) {
      const int size = face_size(f);
      for (int k = 0; k < size; ++k) {
        const int v = cage_vertex(f, k), w = cage_vertex(f, (k + 1) % size);
        const int t = cage_uv(f, k), s = cage_uv(f, (k + 1) % size);
        if (uv_of[size_t(v)] < 0) uv_of[size_t(v)] = t;
        if (uv_of[size_t(v)] != t) seam_vertex_[size_t(v)] = true;
        edge_uvs[{v, w}] = {t, s};
      }
    }
    for (const auto& [edge, uvs] : edge_uvs) {
      const auto twin = edge_uvs.find({edge.second, edge.first});
      if (twin == edge_uvs.end()) continue;
      if (twin->second.first != uvs.second || twin->second.second != uvs.first)
        seam_edges_.insert(std::minmax(edge.first, edge.second));
    }
  }

  // A displaced segment's length as the rule counts it: projected on the film in view, else
  // at its distance and divided by kOutOfViewCoarsening.
  float measure(const glm::vec3& a, const glm::vec3& b) const {
    if (camera_.may_see_segment(a, b, view_margin_)) return camera_.projected_pixels(a, b);
    return camera_.segment_pixels(a, b) / kOutOfViewCoarsening;
  }

  glm::vec3 displaced(const LimitPoint& p) const {
    return p.position + height_(p.uv, p.position) * p.normal;
  }
  glm::vec3 displaced(const Sample& s) const {
    return s.position + height_(s.uv, s.position) * s.normal;
  }

  // An edge's end as the edge's face displaces it: on a uv seam, with that face's uv (another
  // face's would put a step at the end that no rate can shorten).
  glm::vec3 displaced_end(int point, int face, glm::vec2 param) const {
    const Sample& s = samples_[size_t(point)];
    if (!s.seam || s.face == face) return displaced(s);
    return s.position + height_(surface_.uv(face, param), s.position) * s.normal;
  }

  int add_sample(const LimitPoint& p, int face, bool shared, bool seam) {
    Sample s;
    s.position = p.position;
    s.normal = p.normal;
    s.uv = p.uv;
    s.face = face;
    s.shared = shared;
    s.seam = seam;
    samples_.push_back(s);
    return int(samples_.size()) - 1;
  }
  int add_sample(int face, glm::vec2 param, bool shared, bool seam) {
    return add_sample(surface_.evaluate(face, param), face, shared, seam);
  }

  // Where lattice point (i, j) of face f lies: on its corner `corner`, or on its side `side`
  // (from its vertex k to k + 1) `along` steps from the side's start; -1 for neither.
  struct FaceSpot {
    int corner = -1, side = -1, along = 0;
  };
  FaceSpot locate(int f, int i, int j) const {
    const int n = grid_;
    if (face_size(f) == 3) {  // corners (0, 0), (n, 0), (0, n)
      if (j == 0) return {i == 0 ? 0 : i == n ? 1 : -1, 0, i};
      if (i + j == n) return {j == n ? 2 : -1, 1, j};
      if (i == 0) return {-1, 2, n - j};
      return {};
    }
    // A quad's corners (0, 0), (n, 0), (n, n), (0, n).
    if (j == 0) return {i == 0 ? 0 : i == n ? 1 : -1, 0, i};
    if (i == n) return {j == n ? 2 : -1, 1, j};
    if (j == n) return {i == 0 ? 3 : -1, 2, n - i};
    if (i == 0) return {-1, 3, n - j};
    return {};
  }

  // The point at lattice (i, j) of face f at the unit level (its parameters times grid_): a
  // cage vertex, a point on a cage edge (the same from both faces), or one inside the face.
  int grid_point(int f, int i, int j) {
    const int n = grid_;
    std::tuple<int, int, int> key{-1 - f, i, j};
    bool shared = true, seam = false;
    auto on_edge = [&](int a, int b, int s) {
      if (a > b) std::swap(a, b), s = n - s;
      key = {a, b, s};
      seam = seam_edges_.count({a, b}) > 0;
    };
    auto on_vertex = [&](int v) {
      key = {v, -1, 0};
      seam = seam_vertex_[size_t(v)];
    };
    const auto [corner, side, along] = locate(f, i, j);
    if (corner >= 0)
      on_vertex(cage_vertex(f, corner));
    else if (side >= 0)
      on_edge(cage_vertex(f, side), cage_vertex(f, (side + 1) % face_size(f)), along);
    else
      shared = false;
    const auto found = grid_points_.find(key);
    if (found != grid_points_.end()) return found->second;
    const int point = add_sample(f, glm::vec2(i, j) / float(n), shared, seam);
    grid_points_.emplace(key, point);
    return point;
  }

  // The side of face f (k: from its vertex k to k + 1) that two of its lattice points lie on,
  // or -1.
  int face_side(int f, glm::ivec2 a, glm::ivec2 b) const {
    const int n = grid_;
    if (a.y == 0 && b.y == 0) return 0;
    if (face_size(f) == 3) {
      if (a.x + a.y == n && b.x + b.y == n) return 1;
      if (a.x == 0 && b.x == 0) return 2;
      return -1;
    }
    if (a.x == n && b.x == n) return 1;
    if (a.y == n && b.y == n) return 2;
    if (a.x == 0 && b.x == 0) return 3;
    return -1;
  }

  void add_unit(int f, glm::ivec2 c0, glm::ivec2 c1, glm::ivec2 c2, int diagonal = -1) {
    Unit unit;
    unit.face = f;
    unit.lattice = {c0, c1, c2};
    unit.diagonal = diagonal;
    for (int k = 0; k < 3; ++k) {
      unit.corner[size_t(k)] = grid_point(f, unit.lattice[size_t(k)].x, unit.lattice[size_t(k)].y);
      unit.param[size_t(k)] = glm::vec2(unit.lattice[size_t(k)]) / float(grid_);
    }
    for (int k = 0; k < 3; ++k) unit.edge[size_t(k)] = unit_edge(unit, k);
    if (diagonal >= 0) edges_[size_t(unit.edge[size_t(diagonal)])].diagonal = true;
    units_.push_back(std::move(unit));
  }

  int unit_edge(const Unit& unit, int k) {
    const size_t a = size_t(k), b = size_t((k + 1) % 3);
    const bool forward = unit.corner[a] < unit.corner[b];
    const std::pair<int, int> ends = std::minmax(unit.corner[a], unit.corner[b]);
    const auto [found, added] = edge_index_.try_emplace(ends, int(edges_.size()));
    if (!added) return found->second;
    UnitEdge& edge = edges_.emplace_back();
    edge.ends = ends;
    edge.face = unit.face;
    edge.from = forward ? unit.param[a] : unit.param[b];
    edge.to = forward ? unit.param[b] : unit.param[a];
    const int side = face_side(unit.face, unit.lattice[a], unit.lattice[b]);
    if (side >= 0) {
      std::pair<int, int> cage_edge{cage_vertex(unit.face, side),
                                    cage_vertex(unit.face, (side + 1) % face_size(unit.face))};
      if (cage_edge.first > cage_edge.second) std::swap(cage_edge.first, cage_edge.second);
      edge.on_cage = true;
      edge.seam = seam_edges_.count(cage_edge) > 0;
    }
    return found->second;
  }

  // A triangle's lattice cut into triangles; a quad's into cells, each cut along the diagonal
  // from its (i, j) corner (unit edge 2 of the first triangle, 0 of the second).
  void make_units() {
    const int n = grid_;
    for (int f = 0; f < int(cage_.face_count()); ++f) {
      if (face_size(f) == 4) {
        for (int j = 0; j < n; ++j) {
          for (int i = 0; i < n; ++i) {
            add_unit(f, {i, j}, {i + 1, j}, {i + 1, j + 1}, 2);
            add_unit(f, {i, j}, {i + 1, j + 1}, {i, j + 1}, 0);
          }
        }
        continue;
      }
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i + j < n; ++i) {
          add_unit(f, {i, j}, {i + 1, j}, {i, j + 1});
          if (i + j + 2 <= n) add_unit(f, {i + 1, j}, {i + 1, j + 1}, {i, j + 1});
        }
      }
    }
  }

  // The rate that many times finer (`factor` from a measurement), or 0 when `rate` is kept.
  int raised_rate(int rate, float factor) const {
    if (!(factor > 1.0f) || rate >= max_rate_) return 0;
    const float wanted = std::ceil(float(rate) * std::min(factor, float(max_rate_)));
    return std::min(max_rate_, std::max(rate + 1, int(wanted)));
  }

  // How many times finer a segment from a to b must be split: by its length over E, unless
  // it is at most flat_stretch E long and the surface at its middle (`middle`, displaced)
  // stays within kFlatDeviation E of it, when it is kept; the deviation falls with the square
  // of the length.
  float split_factor(const glm::vec3& a, const glm::vec3& b, const glm::vec3& middle) const {
    const float e = rule_.max_edge_pixels;
    const float length = measure(a, b) / e;
    if (length <= 1.0f) return length;
    // Measured face on at its distance: a bump towards the camera counts in full.
    const glm::vec3 chord_middle = 0.5f * (a + b);
    float deviation = camera_.segment_pixels(middle, chord_middle);
    if (!camera_.may_see_segment(a, b, view_margin_)) deviation /= kOutOfViewCoarsening;
    deviation /= kFlatDeviation * e;
    if (deviation <= 1.0f && length <= rule_.flat_stretch) return 1.0f;
    return std::min(length, std::max(length / rule_.flat_stretch, std::sqrt(deviation)));
  }

  // The first estimate of an edge's rate: its displaced ends' chord in E.
  int chord_rate(const UnitEdge& edge) const {
    const glm::vec3 a = displaced_end(edge.ends.first, edge.face, edge.from);
    const glm::vec3 b = displaced_end(edge.ends.second, edge.face, edge.to);
    const float chord = measure(a, b) / (rule_.flat_stretch * rule_.max_edge_pixels);
    if (!(chord > 1.0f)) return 1;  // NaN too: a height that is not finite is refused later
    return std::clamp(int(std::ceil(std::min(chord, float(max_rate_)))), 1, max_rate_);
  }

  // The edge's points at `rate` (the rate - 1 between its ends, into `points`), and how many
  // times finer it must be split for its segments to meet the rule.
  float sample_edge(const UnitEdge& edge, int rate, std::vector<LimitPoint>& points) const {
    points.clear();
    const glm::vec3 b = displaced_end(edge.ends.second, edge.face, edge.to);
    glm::vec3 last = displaced_end(edge.ends.first, edge.face, edge.from);
    glm::vec3 last_limit = samples_[size_t(edge.ends.first)].position;
    float factor = 0.0f;
    for (int s = 1; s <= rate; ++s) {
      glm::vec3 next = b, next_limit = samples_[size_t(edge.ends.second)].position;
      if (s < rate) {
        points.push_back(
            surface_.evaluate(edge.face, glm::mix(edge.from, edge.to, float(s) / float(rate))));
        next = displaced(points.back());
        next_limit = points.back().position;
      }
      const glm::vec2 middle = glm::mix(edge.from, edge.to, (float(s) - 0.5f) / float(rate));
      const glm::vec3 halfway = rule_.flat_stretch > 1.0f
                                    ? displaced(surface_.evaluate(edge.face, middle))
                                    : 0.5f * (last + next);  // unused: every edge within E
      const float spacing = measure(last_limit, next_limit);
      factor = std::max(factor, std::min(split_factor(last, next, halfway),
                                         spacing / (kFinestSpacing * rule_.max_edge_pixels)));
      last = next;
      last_limit = next_limit;
    }
    return factor;
  }

  // Raises the edge's rate from its chord's until its displaced segments meet the rule, and
  // keeps the last sampling's points.
  void rate_edge(UnitEdge& edge) {
    std::vector<LimitPoint> points;
    for (int step = 0;; ++step) {
      const int raised = raised_rate(edge.rate, sample_edge(edge, edge.rate, points));
      if (raised == 0 || step == kMaxRateSteps) break;
      edge.rate = raised;
    }
    keep_points(edge, points);
  }

  void keep_points(UnitEdge& edge, const std::vector<LimitPoint>& points) {
    for (const LimitPoint& p : points)
      edge.inner.push_back(add_sample(p, edge.face, edge.on_cage, edge.seam));
  }

  // A quad cell's diagonal takes the largest rate of the cell's four sides: the quad's edges
  // are held to the rule, not its triangulation's (the diagonal is about 1.4 times as long,
  // as in uniform refinement's triangulated quads), so that a cell whose sides agree is whole.
  void rate_diagonals() {
    for (UnitEdge& edge : edges_)
      if (edge.diagonal) edge.rate = 1;
    for (const Unit& unit : units_) {
      if (unit.diagonal < 0) continue;
      UnitEdge& diagonal = edges_[size_t(unit.edge[size_t(unit.diagonal)])];
      for (int k = 0; k < 3; ++k)
        if (k != unit.diagonal)
          diagonal.rate = std::max(diagonal.rate, edges_[size_t(unit.edge[size_t(k)])].rate);
    }
    std::vector<LimitPoint> points;
    for (UnitEdge& edge : edges_) {
      if (!edge.diagonal) continue;
      sample_edge(edge, edge.rate, points);
      keep_points(edge, points);
    }
  }

  glm::vec2 lattice_param(const Unit& unit, int rate, int a, int b) const {
    const float n = float(rate);
    return unit.param[0] + (float(a) / n) * (unit.param[1] - unit.param[0]) +
           (float(b) / n) * (unit.param[2] - unit.param[0]);
  }

  int largest_edge_rate(const Unit& unit) const {
    int rate = 1;
    for (int e : unit.edge) rate = std::max(rate, edges_[size_t(e)].rate);
    return rate;
  }

  bool regular(const Unit& unit) const {
    for (int e : unit.edge)
      if (edges_[size_t(e)].rate != unit.rate) return false;
    return true;
  }

  // The unit's inner rate and its inner lattice (or its centroid, below rate 3).
  void rate_unit(Unit& unit) {
    unit.rate = largest_edge_rate(unit);
    for (int step = 0;; ++step) {
      const int n = unit.rate;
      const size_t first = samples_.size();
      unit.inner.assign(size_t((n + 1) * (n + 1)), -1);
      if (n < 3) {  // no inner lattice: the centroid alone (a fan) or nothing (whole)
        const int middle = add_sample(unit.face, centroid(unit), false, false);
        const int raised =
            rule_.flat_stretch > 1.0f ? raised_rate(n, centroid_split_factor(unit, middle)) : 0;
        if (raised == 0 || step == kMaxRateSteps) {
          if (regular(unit))
            samples_.resize(first);  // unused
          else
            unit.inner_at(0, 0) = middle;
          return;
        }
        samples_.resize(first);
        unit.rate = std::max(raised, 3);
        continue;
      }
      std::vector<glm::vec3> moved(unit.inner.size());
      for (int a = 1; a <= n - 2; ++a) {
        for (int b = 1; a + b <= n - 1; ++b) {
          unit.inner_at(a, b) = add_sample(unit.face, lattice_param(unit, n, a, b), false, false);
          moved[size_t(a * (n + 1) + b)] = displaced(samples_.back());
        }
      }
      const int raised = raised_rate(n, inner_split_factor(unit, moved));
      if (raised == 0 || step == kMaxRateSteps) return;
      samples_.resize(first);  // measured too coarse: sampled again at the raised rate
      unit.rate = raised;
    }
  }

  glm::vec2 centroid(const Unit& unit) const {
    return (unit.param[0] + unit.param[1] + unit.param[2]) / 3.0f;
  }

  // With flat parts allowed, a unit of rate 2 or less is kept only if the surface at its
  // centroid (sample `middle`) stays within kFlatDeviation E of its corners' plane there: the
  // edges' flatness does not see a bump inside.
  float centroid_split_factor(const Unit& unit, int middle) const {
    glm::vec3 corners(0.0f);
    for (size_t k = 0; k < 3; ++k)
      corners += displaced_end(unit.corner[k], unit.face, unit.param[k]) / 3.0f;
    const glm::vec3 at = displaced(samples_[size_t(middle)]);
    float deviation = camera_.segment_pixels(at, corners);
    if (!camera_.may_see_segment(at, corners, view_margin_)) deviation /= kOutOfViewCoarsening;
    return std::sqrt(deviation / (kFlatDeviation * rule_.max_edge_pixels));
  }

  // How many times finer the inner lattice must be: its longest displaced edge over
  // flat_stretch E, each edge no finer than kFinestSpacing allows.
  float inner_split_factor(const Unit& unit, const std::vector<glm::vec3>& moved) const {
    const int n = unit.rate;
    const float e = rule_.flat_stretch * rule_.max_edge_pixels;
    auto edge = [&](int a0, int b0, int a1, int b1) {
      const size_t i = size_t(a0 * (n + 1) + b0), j = size_t(a1 * (n + 1) + b1);
      const float displaced_length = measure(moved[i], moved[j]) / e;
      const float spacing = measure(samples_[size_t(unit.inner[i])].position,
                                    samples_[size_t(unit.inner[j])].position);
      return std::min(displaced_length, spacing / (kFinestSpacing * rule_.max_edge_pixels));
    };
    // Lattice edges along unit edge 0 (a), along edge 2 (b) and along edge 1; those along a
    // quad cell's diagonal are not held to the rule (rate_diagonals).
    const bool along[3] = {unit.diagonal != 0, unit.diagonal != 1, unit.diagonal != 2};
    float factor = 0.0f;
    for (int a = 1; a <= n - 2; ++a) {
      for (int b = 1; a + b <= n - 2; ++b) {
        if (along[0]) factor = std::max(factor, edge(a, b, a + 1, b));
        if (along[2]) factor = std::max(factor, edge(a, b, a, b + 1));
        if (along[1]) factor = std::max(factor, edge(a + 1, b, a, b + 1));
      }
    }
    return factor;
  }

  static size_t unit_triangles(int n, const std::array<int, 3>& m, bool regular) {
    if (regular) return size_t(n) * size_t(n);
    const size_t outer = size_t(m[0] + m[1] + m[2]);
    if (n < 3) return outer;
    return size_t(n - 3) * size_t(n - 3) + outer + 3 * size_t(n - 3);
  }

  // Refuses a tessellation beyond rule.max_triangles: before the inner lattices are sampled
  // (with inner rates at their edges' largest), and after.
  void check_count(bool inner_rated) const {
    double total = 0.0;
    for (const Unit& unit : units_) {
      std::array<int, 3> m{};
      for (int k = 0; k < 3; ++k) m[size_t(k)] = edges_[size_t(unit.edge[size_t(k)])].rate;
      const int n = inner_rated ? unit.rate : largest_edge_rate(unit);
      total += double(unit_triangles(n, m, inner_rated ? regular(unit) : true));
    }
    if (total <= double(rule_.max_triangles)) return;
    throw TooManyTriangles("max_edge_pixels " + std::to_string(rule_.max_edge_pixels) +
                               " would make " + std::to_string(static_cast<long long>(total)) +
                               " triangles, more than " + std::to_string(rule_.max_triangles),
                           total);
  }

  int new_vertex(int point, glm::vec2 uv) {
    out_.uvs.push_back(uv);
    out_.point_of.push_back(point);
    return int(out_.uvs.size()) - 1;
  }

  // The vertex of a point as face `face` sees it at `param`: a point on a cage edge or vertex
  // adds that face's normal to its mean, and on a uv seam gets a vertex with the face's uv.
  int vertex(const ParamPoint& at, int face) {
    Sample& s = samples_[size_t(at.point)];
    if (!s.shared) return s.vertex >= 0 ? s.vertex : (s.vertex = new_vertex(at.point, s.uv));
    const auto [found, first_here] = face_vertex_.try_emplace({at.point, face}, -1);
    if (!first_here) return found->second;
    LimitPoint here;
    here.normal = s.normal;
    here.uv = s.uv;
    if (face != s.face) here = surface_.evaluate(face, at.param);
    s.normal_sum += here.normal;
    if (s.seam) return found->second = new_vertex(at.point, here.uv);
    if (s.vertex < 0) s.vertex = new_vertex(at.point, s.uv);
    return found->second = s.vertex;
  }

  void triangle(int face, const ParamPoint& a, const ParamPoint& b, const ParamPoint& c) {
    out_.triangles.emplace_back(vertex(a, face), vertex(b, face), vertex(c, face));
  }

  // Unit edge k's points from corner k to corner k + 1 (both included).
  std::vector<ParamPoint> outer_chain(const Unit& unit, int k) const {
    const size_t a = size_t(k), b = size_t((k + 1) % 3);
    const UnitEdge& edge = edges_[size_t(unit.edge[a])];
    const bool forward = unit.corner[a] < unit.corner[b];
    const int m = edge.rate;
    std::vector<ParamPoint> chain{{unit.corner[a], unit.param[a]}};
    for (int s = 1; s < m; ++s) {
      const int point = edge.inner[size_t(forward ? s - 1 : m - 1 - s)];
      chain.push_back({point, glm::mix(unit.param[a], unit.param[b], float(s) / float(m))});
    }
    chain.push_back({unit.corner[b], unit.param[b]});
    return chain;
  }

  // The inner lattice's side along unit edge k, in the edge's direction.
  std::vector<ParamPoint> inner_side(Unit& unit, int k) {
    const int n = unit.rate;
    if (n < 3) return {{unit.inner_at(0, 0), centroid(unit)}};
    std::vector<ParamPoint> side;
    for (int s = 1; s <= n - 2; ++s) {
      const int a = k == 0 ? s : k == 1 ? n - 1 - s : 1;
      const int b = k == 0 ? 1 : k == 1 ? s : n - 1 - s;
      side.push_back({unit.inner_at(a, b), lattice_param(unit, n, a, b)});
    }
    return side;
  }

  // Triangles between an edge's points and the inner side along it, advancing along whichever
  // chain's next point comes first (the inner side's q-th point lies (q + 1.5) / n along).
  void zip(int face, const std::vector<ParamPoint>& outer, const std::vector<ParamPoint>& inner,
           int n) {
    const int m = int(outer.size()) - 1, last = int(inner.size()) - 1;
    int i = 0, q = 0;
    while (i < m || q < last) {
      const bool outer_next =
          q == last || (i < m && float(i + 1) / float(m) <= (float(q) + 2.5f) / float(n));
      if (outer_next) {
        triangle(face, outer[size_t(i)], outer[size_t(i + 1)], inner[size_t(q)]);
        ++i;
      } else {
        triangle(face, outer[size_t(i)], inner[size_t(q + 1)], inner[size_t(q)]);
        ++q;
      }
    }
  }

  void emit(Unit& unit) {
    const int n = unit.rate;
    const std::array<std::vector<ParamPoint>, 3> chains{outer_chain(unit, 0), outer_chain(unit, 1),
                                                        outer_chain(unit, 2)};
    const bool whole = regular(unit);
    auto at = [&](int a, int b) -> ParamPoint {
      if (whole && b == 0) return chains[0][size_t(a)];
      if (whole && a + b == n) return chains[1][size_t(b)];
      if (whole && a == 0) return chains[2][size_t(n - b)];
      return {unit.inner_at(a, b), lattice_param(unit, n, a, b)};
    };
    // The lattice triangles whose corners all have indices of at least `low` (a + b + c = n):
    // all of them when whole, the inner lattice's otherwise.
    const int low = whole ? 0 : 1;
    for (int a = low; a <= n; ++a) {
      for (int b = low; n - a - b - 1 >= low; ++b) {
        triangle(unit.face, at(a, b), at(a + 1, b), at(a, b + 1));
        if (n - a - b - 2 >= low) triangle(unit.face, at(a + 1, b), at(a + 1, b + 1), at(a, b + 1));
      }
    }
    if (whole) return;
    for (int k = 0; k < 3; ++k) zip(unit.face, chains[size_t(k)], inner_side(unit, k), n);
  }

  void finish_normals() {
    out_.positions.reserve(samples_.size());
    out_.normals.reserve(samples_.size());
    for (const Sample& s : samples_) {
      out_.positions.push_back(s.position);
      const float length = glm::length(s.normal_sum);
      out_.normals.push_back(s.shared && length > 0.0f ? s.normal_sum / length : s.normal);
    }
  }
};

}  // namespace

int unit_level(const PolygonMesh& cage, const Camera& camera, int max_level) {
  float pixels = 0.0f;
  size_t first = 0;
  double units = 0.0;  // at level 0: a triangle is one unit, a quad two
  for (int size : cage.face_sizes) {
    units += size == 4 ? 2.0 : 1.0;
    for (int k = 0; k < size; ++k) {
      pixels = std::max(
          pixels, camera.segment_pixels(
                      cage.positions[size_t(cage.face_vertices[first + size_t(k)])],
                      cage.positions[size_t(cage.face_vertices[first + size_t((k + 1) % size)])]));
    }
    first += size_t(size);
  }
  int level = 0;
  while (level < max_level && pixels > kUnitEdgePixels &&
         units * std::ldexp(1.0, 2 * (level + 1)) <= double(kMaxTessellationUnits)) {
    ++level;
    pixels *= 0.5f;
  }
  return level;
}

LimitTessellation tessellate_adaptive(const PolygonMesh& cage, const LimitSurface& surface,
                                      const HeightAt& height, const Camera& camera,
                                      const AdaptiveRule& rule) {
  for (int size : cage.face_sizes) {
    if (size != 3 && size != 4)
      throw std::invalid_argument("tessellate_adaptive: the cage must be triangles and quads");
  }
  if (!(rule.max_edge_pixels > 0.0f))
    throw std::invalid_argument("tessellate_adaptive: max_edge_pixels must be positive");
  if (!(rule.flat_stretch >= 1.0f))
    throw std::invalid_argument("tessellate_adaptive: flat_stretch must be at least 1");
  const int level = unit_level(cage, camera, rule.max_level);
  return Tessellator(cage, surface, height, camera, rule, level).run();
}

}  // namespace mapray
