#include "renderer/analysis/comparison.h"

#include <stdexcept>
#include <string>

#include "renderer/core/errors.h"

namespace mapray {

Comparison compare_renders(const RenderResult& approx, const RenderResult& reference,
                           const std::optional<PixelRegion>& region) {
  Comparison comparison;
  const Image& full = reference.film;
  check_region(region, full.width(), full.height());
  // The films themselves unless a region is cropped: a sweep compares dozens of films.
  std::optional<Image> cropped_approx, cropped_reference;
  if (region) {
    cropped_approx = approx.film.crop(region->x0, region->y0, region->x1, region->y1);
    cropped_reference = reference.film.crop(region->x0, region->y0, region->x1, region->y1);
  }
  try {
    const Image& a = region ? *cropped_approx : approx.film;
    const Image& r = region ? *cropped_reference : reference.film;
    comparison.image = compare_images(a, r);
    comparison.silhouette = split_error(a, r, silhouette_mask(a, r));
    comparison.mirrors = mirror_error(a, r);
    for (const std::string& light : reference.light_names) {
      comparison.lights[light] = compare_visibility(a, r, light);
    }
  } catch (const std::invalid_argument& e) {
    // Both films come from one scene, so a mismatch is a renderer bug, not user input.
    throw RuntimeFailure(std::string("cannot compare the films: ") + e.what());
  }
  return comparison;
}

}  // namespace mapray
