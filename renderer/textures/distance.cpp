#include "renderer/textures/distance.h"

#include "renderer/scene/value_checks.h"
#include "renderer/textures/filter_approximation.h"

namespace mapray {

namespace {

// The distance's source: one of `point`, `plane` and `object` (checked once the objects are
// read, check_distance_objects in scene_loader.cpp).
void read_source(TableReader& r, DistanceTextureDesc& desc) {
  DistanceTexture::Params& d = desc.distance;
  const bool point = r.get("point") != nullptr, plane = r.get("plane") != nullptr,
             object = r.get("object") != nullptr;
  if (int(point) + int(plane) + int(object) > 1) {
    r.fail(r.loc_of(object ? "object" : "plane"),
           "give one of 'point', 'plane' and 'object', not several");
  }
  if (!point && !plane && !object)
    r.fail(r.loc(), "a distance texture needs 'point', 'plane' or 'object'");
  if (point) d.point = r.vec3("point", d.point, coordinate_range());
  if (object) {
    d.from = DistanceTexture::From::kObject;
    desc.object = r.required_string("object");
    desc.object_loc = r.loc_of("object");
    if (desc.object.empty()) r.fail(desc.object_loc, "'object' is empty");
  }
  if (plane) {
    const glm::vec4 p = r.vec4("plane", d.plane, Range::closed(-1e7, 1e7));
    const std::optional<glm::vec3> n = normalized(glm::vec3(p));
    if (!n) r.fail(r.loc_of("plane"), "'plane' needs a normal [a, b, c] that is not zero");
    // d = (n . p + c) / |n|: a distance in world units whatever the plane's scale.
    const float length = glm::length(glm::vec3(p));
    d.from = DistanceTexture::From::kPlane;
    d.plane = glm::vec4(*n, p.w / length);
  }
}

}  // namespace

// The source, the ramp over `range` and the contour lines.
std::shared_ptr<TextureDesc> DistanceTextureDesc::read(TextureReading& reading) {
  TableReader& r = reading.table;
  auto desc = std::make_shared<DistanceTextureDesc>();
  read_source(r, *desc);
  DistanceTexture::Params& d = desc->distance;
  d.range = r.vec2("range", d.range, Range::closed(-1e7, 1e7));
  if (!(d.range.y > d.range.x))
    r.fail(r.loc_of("range"), "'range' must run from a smaller distance to a larger one");
  d.ramp = r.vec3_list("ramp", 1, 64, Range::closed(0, 1));
  if (d.ramp.empty()) d.ramp = {glm::vec3(0.1f, 0.2f, 0.8f), glm::vec3(0.9f, 0.9f, 0.2f)};
  d.interval = static_cast<float>(r.number("interval", d.interval, Range::closed(0, 1e7)));
  d.line_width = static_cast<float>(r.number("line_width", 0.05f * d.interval, Range::at_least(0)));
  if (d.interval > 0.0f && !(d.line_width < d.interval))
    r.fail(r.loc_of("line_width"), "'line_width' must be below 'interval'");
  d.line_color = r.vec3("line_color", d.line_color, Range::closed(0, 1));
  desc->filter = r.choice("filter", desc->filter, DistanceTexture::filter_names());
  return desc;
}

std::shared_ptr<Texture> DistanceTextureDesc::make(const TextureContext&) const {
  return std::make_shared<DistanceTexture>(distance, filter);
}

void DistanceTextureDesc::declare_approximation(bool in_use,
                                                std::vector<Approximation>& out) const {
  out.push_back(filter_approximation(*this, in_use, &DistanceTextureDesc::filter,
                                     DistanceTexture::filter_names(),
                                     DistanceTexture::kReferenceFilter));
}

std::string DistanceTextureDesc::measured_object(FileLoc* where) const {
  if (distance.from != DistanceTexture::From::kObject) return {};
  if (where) *where = object_loc;
  return object;
}

}  // namespace mapray
