#include "renderer/pipeline/memory_budget.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <set>

#include "renderer/core/errors.h"
#include "renderer/core/image.h"
#include "renderer/core/text.h"
#include "renderer/integrator/integrator.h"
#include "renderer/lights/light_desc.h"
#include "renderer/materials/material_desc.h"
#include "renderer/pipeline/approximations.h"
#include "renderer/shapes/displaced_mesh.h"
#include "renderer/shapes/mesh_shape.h"
#include "renderer/shapes/shape_desc.h"
#include "renderer/textures/texture_desc.h"
#include "shadows/shadow_factory.h"
#include "textures/mip_pyramid.h"

namespace mapray {

namespace {

// A displaced object: its refined cage (a reference's at the sub-pixel cap), twice over, since
// OpenSubdiv's refiner holds about as much again while it works. Adaptive refinement is
// bounded by its deepest level and, roughly, by four times the image's pixels over the
// triangle area E allows (the parts out of view are refined too).
uint64_t displaced_bytes(const ObjectDesc& object, const SceneDesc& scene) {
  const DisplacementDesc& d = object.displacement;
  const SubdivisionScheme scheme = d.scheme.value_or(SubdivisionScheme::kLoop);
  const bool adaptive = d.sub_pixel || d.max_edge_pixels > 0.0f;
  double triangles = refined_triangles(object.shape->estimated_cage_triangles(), scheme,
                                       adaptive ? kMaxSubdivisionLevel : d.level);
  if (d.sub_pixel) triangles = std::min(triangles, double(kMaxSubPixelTriangles));
  if (!d.sub_pixel && d.max_edge_pixels > 0.0f) {
    const double e = d.max_edge_pixels, pixels = double(scene.render.width) * scene.render.height;
    triangles = std::min(triangles, std::max(double(object.shape->estimated_cage_triangles()),
                                             4.0 * pixels / (0.433 * e * e)));
  }
  return static_cast<uint64_t>(
      std::min(2.0 * triangles * double(kEstimatedBytesPerTriangle), 1e18));
}


uint64_t film_bytes(const SceneDesc& scene) {
  const uint64_t channels =
      uint64_t(film_channel_count(scene.lights.size(), has_mirror_channel(scene)));
  return uint64_t(scene.render.width) * uint64_t(scene.render.height) * channels * sizeof(float);
}

// An environment map its mirrors read: every face's mip pyramid (12 bytes a texel), and for a
// capture the six faces' film, which render one after another. A file's size is its header's.
uint64_t envmap_bytes(const EnvmapDesc& map, size_t lights) {
  double texels = 0.0, film_bytes = 0.0;
  if (!map.file.empty()) {
    try {
      const ImageHeader header = read_image_header(map.file);
      texels = double(header.width) * double(header.height);
    } catch (const IoError& e) {
      throw SceneError(map.file_loc,
                       "cannot read environment map '" + map.file + "': " + e.message());
    }
  } else {
    const glm::ivec2 face = face_size(map.layout, map.resolution);
    texels = double(face.x) * double(face.y) * face_count(map.layout);
    const double side = double(map.resolution) * double(map.resolution);
    // A lat-long or sphere map is resampled from a captured cube held beside it.
    if (map.layout != EnvironmentLayout::kCube) texels += 6.0 * side;
    film_bytes = side * double(film_channel_count(lights, true)) * sizeof(float);
  }
  const double pyramid = map.filter == EnvironmentMap::Filter::kTrilinear ? kPyramidFactor : 1.0;
  const double bytes = texels * 3.0 * sizeof(float) * pyramid + film_bytes;
  return saturated_bytes(bytes);
}

// The limit of the process's control group (cgroup v2), or 0 when there is none.
uint64_t cgroup_memory_limit() {
  std::ifstream in("/sys/fs/cgroup/memory.max");
  std::string text;
  if (!(in >> text) || text == "max") return 0;
  char* end = nullptr;
  const unsigned long long limit = std::strtoull(text.c_str(), &end, 10);
  return (end && *end == '\0') ? uint64_t(limit) : 0;
}

}  // namespace

uint64_t MemoryEstimate::total_bytes() const {
  uint64_t total = 0;
  for (const MemoryItem& item : items) total = std::min(total + item.bytes, kSaturatedBytes);
  return total;
}

std::string MemoryEstimate::describe(size_t max_items) const {
  std::string text = format_bytes(total_bytes()) + " (";
  for (size_t i = 0; i < items.size() && i < max_items; ++i) {
    text += (i > 0 ? "; " : "") + items[i].what + ": " + format_bytes(items[i].bytes);
  }
  if (items.size() > max_items) text += "; ...";
  return text + ")";
}

MemoryEstimate estimate_render_memory(const SceneDesc& scene, int films) {
  MemoryEstimate estimate;
  const int channels = film_channel_count(scene.lights.size(), has_mirror_channel(scene));
  estimate.items.push_back({"film " + std::to_string(scene.render.width) + "x" +
                                std::to_string(scene.render.height) + " x " +
                                std::to_string(channels) + " channels" +
                                (films > 1 ? " x " + std::to_string(films) + " images" : ""),
                            film_bytes(scene) * uint64_t(std::max(films, 1))});
  for (const auto& [name, light] : scene.lights) {
    if (const uint64_t bytes = estimated_shadow_bytes(light->shadow, light->omnidirectional())) {
      estimate.items.push_back({"shadow map of light '" + name + "'", bytes});
    }
    if (const std::optional<uint64_t> bytes = light->file_bytes())  // a projector's slide
      estimate.items.push_back({"image of light '" + name + "'", *bytes});
  }
  // What the frame's build holds while a capture builds the scene again: its textures and
  // objects (captures run before the BVH, the shadow maps and the slides are made).
  uint64_t held_during_capture = 0;
  auto held = [&](uint64_t bytes) {
    held_during_capture = std::min(held_during_capture + bytes, kSaturatedBytes);
  };
  for (const std::string& name : textures_in_use(scene, true)) {  // what each reads from files
    const std::optional<uint64_t> bytes = scene.textures.at(name)->file_bytes();
    if (!bytes) continue;
    estimate.items.push_back({"texture '" + name + "'", *bytes});
    held(*bytes);
  }
  std::vector<MemoryItem> captures;
  for (const auto& [name, map] : scene.envmaps) {
    // Only a map some mirror of an object reads, or the background, is made.
    if (envmap_users(scene, name).empty() && scene.environment.map != name) continue;
    MemoryItem item{"envmap '" + name + "'", envmap_bytes(map, scene.lights.size())};
    (map.file.empty() ? captures : estimate.items).push_back(item);
  }
  for (const auto& [name, object] : scene.objects) {
    uint64_t bytes = object.shape->estimated_bytes();
    if (!object.displacement.texture.empty()) bytes = displaced_bytes(object, scene);
    if (bytes > 0) estimate.items.push_back({"object '" + name + "'", bytes});
    held(bytes);
  }
  if (!captures.empty()) {
    // A capture's own build (one at a time) is about the frame's, which the items count; what
    // the frame holds meanwhile comes on top of it.
    estimate.items.push_back(
        {"the frame's textures and objects, held during a capture", held_during_capture});
    estimate.items.insert(estimate.items.end(), captures.begin(), captures.end());
  }
  std::stable_sort(estimate.items.begin(), estimate.items.end(),
                   [](const MemoryItem& a, const MemoryItem& b) { return a.bytes > b.bytes; });
  return estimate;
}

MemoryEstimate check_memory_budget(const SceneDesc& scene, uint64_t budget_bytes, int films) {
  if (budget_bytes == 0) return {};
  MemoryEstimate estimate = estimate_render_memory(scene, films);
  if (estimate.total_bytes() <= budget_bytes) return estimate;
  throw SceneError(scene.render.loc, "this render would hold an estimated " + estimate.describe() +
                                         ", more than the memory budget of " +
                                         format_bytes(budget_bytes) +
                                         "; make its largest items smaller or raise --max-memory");
}

MemoryLedger budget_ledger(const SceneDesc& scene, uint64_t budget_bytes, int films) {
  const MemoryEstimate estimate = check_memory_budget(scene, budget_bytes, films);
  return MemoryLedger(budget_bytes, estimate.total_bytes(), estimate.describe());
}

uint64_t default_memory_budget() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGE_SIZE);
  uint64_t memory = pages > 0 && page_size > 0 ? uint64_t(pages) * uint64_t(page_size) : 0;
  if (const uint64_t limit = cgroup_memory_limit(); limit > 0 && (memory == 0 || limit < memory)) {
    memory = limit;
  }
  return memory / 2;  // 0 (no budget) only when the system does not say
}

uint64_t parse_byte_size(const std::string& text) {
  const auto fail = []() -> uint64_t {
    throw UsageError("expected a size such as 8G, 512M, 1.5GiB or a number of bytes");
  };
  size_t used = 0;
  double number = 0.0;
  try {
    number = std::stod(text, &used);
  } catch (const std::exception&) {
    return fail();
  }
  std::string unit = text.substr(used);
  std::transform(unit.begin(), unit.end(), unit.begin(),
                 [](unsigned char c) { return char(std::toupper(c)); });
  double scale = 1.0;
  if (!unit.empty() && unit != "B") {
    const std::string prefixes = "KMGT";
    const size_t power = prefixes.find(unit[0]);
    const std::string rest = unit.substr(1);
    if (power == std::string::npos || !(rest.empty() || rest == "B" || rest == "IB")) return fail();
    scale = std::pow(1024.0, double(power + 1));
  }
  const double bytes = number * scale;
  if (!std::isfinite(bytes) || bytes < 1.0 || bytes > 1e19) return fail();
  return uint64_t(bytes);
}

}  // namespace mapray
