// Elliptical weighted average (EWA) filtering of a texel grid (Heckbert 1989, "Fundamentals of
// Texture Mapping and Image Warping", UC Berkeley MS thesis; pbrt-v4's texture filtering chapter
// describes the same filter).
//
// Method: the pixel's footprint in texture space is the ellipse spanned by the two footprint
// vectors (the change of texel position per pixel step in x and in y):
// {c + a cos t + b sin t}. Its quadratic form Q(d) = d^T (a a^T + b b^T)^-1 d is < 1 inside.
// Every texel centre inside gets the weight exp(-alpha Q) - exp(-alpha), alpha = 2 (a Gaussian
// with sigma = half the footprint radius, shifted to reach 0 on the boundary), evaluated as a
// cubic fit (within 0.06% of the peak); the result is the weighted sum over the sum of weights.
// The principal axes come from the eigen-decomposition of a a^T + b b^T (so sheared footprints keep
// their true shape), the minor one is lengthened to major / max_anisotropy, and the caller picks
// the mip level where the minor radius is 1 to 2 texels, so an ellipse covers pi * minor * major,
// at most 4 pi max_anisotropy texels, whatever its size. Lines of texels (rows, or columns when
// the ellipse is taller than wide, so lines are long) are walked over the ellipse's exact span (a
// quadratic per line), with Q updated by forward differences along the line.
//
// Known failure modes: cost grows linearly with the anisotropy (25 to 100 texels a level at
// 8:1, a quarter more when the next coarser level is blended in), and diagonal ellipses cost more
// per texel than axis-aligned ones (shorter lines). Footprints beyond max_anisotropy are blurred
// across their minor axis to keep the cost bounded. The Gaussian is evaluated on an already
// box-filtered level, so the total filter is about 15% wider than trilinear's for the same
// isotropic footprint (slightly softer). The ellipse comes from a first-order (affine) footprint,
// wrong where the surface curves or the projection changes fast within a pixel. On a level the
// ellipse is never narrower than one texel, so under magnification EWA is a radius-1 Gaussian,
// a little softer than bilinear. On non-power-of-two levels the level's texel is not exactly 2^l
// level-0 texels; the ellipse is mapped with each level's true scale per axis, and on very
// elongated images (4096x1) the short axis stops at 1 texel, so coarse-level ellipses wrap over
// it many times (cost grows with the aspect ratio).
#pragma once

#include <glm/glm.hpp>

#include "textures/mip_pyramid.h"
#include "textures/wrap_mode.h"

namespace mapray {

// A footprint ellipse in level-0 texels by its principal semi-axes.
struct EwaEllipse {
  glm::vec2 major_axis{1.0f, 0.0f};  // unit direction of the major axis
  float major_radius = 0.0f;
  float minor_radius = 0.0f;  // <= major_radius, >= major_radius / max_anisotropy
};

// Footprint vectors at or beyond this many texels are clamped (the level clamps long before).
inline constexpr float kEwaMaxFootprintTexels = 1e8f;

// The principal semi-axes of the ellipse {a cos t + b sin t} with the minor one lengthened to
// major / max_anisotropy (max_anisotropy >= 1). a and b are in level-0 texels; NaN components
// count as 0, infinite ones as kEwaMaxFootprintTexels. A zero footprint gives zero radii.
EwaEllipse ewa_ellipse(glm::vec2 a, glm::vec2 b, float max_anisotropy);

// The EWA average over `ellipse` (level-0 texels) centred at texture coordinate `s` on `grid`;
// `grid_per_level0` is the grid's size over level 0's, per axis. `s` must be reduced into the
// wrap mode's period (repeat [0, 1], mirror [0, 2]); for clamp, coordinates farther out than
// the ellipse reaches may be pulled in. The ellipse is widened to at least one grid texel in
// every direction, so at least one texel centre has a positive weight and the result is never
// NaN for a finite `s`. The cost is the ellipse's area in grid texels: the caller picks a grid on
// which it is small. `texels_read`, when given, receives the number of texels weighed.
glm::vec3 ewa_average(const TexelGrid& grid, glm::vec2 grid_per_level0, glm::vec2 s,
                      const EwaEllipse& ellipse, WrapMode wrap, int* texels_read = nullptr);

}  // namespace mapray
