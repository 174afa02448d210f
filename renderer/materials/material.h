// How a surface scatters light, evaluated at hits: a material reads its textures at the hit's
// footprint and may replace the hit's shading normal (the slot bump and normal mapping use).
// Each type is one file (diffuse_material.h, mirror_material.h); build.cpp makes them.
//
// Batches: shade() answers a span of hits and scatter() turns a span's rays; a plain loop
// inside is fine until the loops are SIMD.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "renderer/core/shape.h"
#include "renderer/core/surface_hit.h"
#include "textures/texture.h"

namespace mapray {

class EnvironmentMap;

// What the integrator does next at a hit.
enum class Scattering {
  kDiffuse,  // direct light from every light, weighted by the BRDF; the path ends
  kMirror,   // perfect specular reflection, weighted by reflectance; the path goes on
};

struct Shading {
  Scattering scattering = Scattering::kDiffuse;
  // kDiffuse: the BRDF, the same for every pair of directions (a Lambertian surface's albedo / pi),
  // which the integrator multiplies each light's irradiance by.
  glm::vec3 brdf{0.0f};
  glm::vec3 reflectance{0.0f};  // kMirror
  // kMirror: the map the reflection is looked up in instead of traced, if any, and the
  // material whose scatter() turns the ray.
  const EnvironmentMap* environment = nullptr;
  const class Material* material = nullptr;
  // The mip level of the albedo lookup, when the material has a texture and levels were asked.
  bool textured = false;
  float level = 0.0f;
  // A bump map tilted the hit's shading normal and asks for Chiang et al.'s terminator term
  // (textures/bump.h) on each light's cosine; smooth_normal is the normal before bumping.
  bool bump_shadowing = false;
  glm::vec3 smooth_normal{0.0f};
};

class Material {
 public:
  virtual ~Material() = default;

  // The optional hit fields shade() reads (uv for textures, object points for solid ones).
  virtual HitFields hit_fields() const = 0;
  // Whether its textures filter over the footprint (else the integrator skips computing it).
  virtual bool uses_footprint() const = 0;
  // Whether the light's direct illumination shades it (diffuse surfaces; light queries and
  // reports count their points).
  virtual bool lit_by_lights() const = 0;

  // shading[i] at hits[i], with queries[i] the texture query there (queries is empty when
  // hit_fields() is 0: such a material reads no texture). May change hits[i].shading_normal.
  // `levels`: also report the albedo lookups' mip levels.
  virtual void shade(std::span<SurfaceHit> hits, std::span<const TextureQuery> queries, bool levels,
                     std::span<Shading> shading) const = 0;
  // A kMirror surface's next rays: for each i of `which`, rays[i], which met hits[i], turned
  // into the ray that leaves it, with its differential or cone. Materials whose paths end at
  // them leave the rays as they are.
  virtual void scatter(std::span<const SurfaceHit> hits, std::span<const uint32_t> which,
                       std::span<TracedRay> rays) const {
    (void)hits;
    (void)which;
    (void)rays;
  }
};

}  // namespace mapray
