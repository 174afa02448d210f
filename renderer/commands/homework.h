// `mapray report homework`: the lecture's shadow-technique comparison table, measured.
//
// The lecture mapray follows, "Texture Mapping II" (chapter 7 of a computer-graphics course:
// light, environment, projective, bump, displacement and solid textures, mip-maps, shadows),
// ends its shadow section with a homework table: for planar shadows, projective
// shadows, shadow maps and shadow volumes, do they self-shadow, shadow curved receivers,
// render from the light's viewpoint, generate extra primitives, show resolution artifacts?
// Here every cell is a number from a scene in scenes/shadows/homework/ built to show it, with
// the light `key` switched to each method by scene overrides and measured against exact
// shadow rays on the frame's primary hits (light_queries.h):
//   self-shadowing      self-shadow.toml: share of the L block's own ray-traced shadow (on
//                       the block) that the method also shadows
//   curved receivers    curved-receiver.toml: share of the dome's ray-traced shadow reproduced
//   light's viewpoint   rays traced from the light at build (TechniqueStats::light_view_rays)
//   extra primitives    curved-receiver.toml: triangles the method generated
//   resolution          resolution.toml: mismatch on the floor at 256^2 and 2048^2 (image
//                       methods; the geometric ones are measured once)
#pragma once

#include <string>

namespace mapray {

struct HomeworkOptions {
  std::string scenes_dir = "scenes/shadows/homework";
  std::string out_dir;
  int threads = 0;
};

// Writes DIR/homework.json and DIR/homework.md; returns the markdown table.
std::string run_homework(const HomeworkOptions& options);

}  // namespace mapray
