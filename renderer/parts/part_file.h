// A part file: one unit of a split job (a band of a render's rows, a range of its samples, a
// sweep's configuration), written by one process and merged by another, maybe on another node.
//
// It is an EXR. A unit with every sample holds the film's finished channels, viewable as is; a
// sample range holds its pixels' sums (pixel_sums.h) as exact 32-bit words. Either way the
// string attribute "maprayPart" describes it as JSON: the mapray version, a digest of the
// executable, the job's digest (version, build, scene description, settings), the unit, and
// what finishing its sums needs. Merges refuse parts whose job digests differ, and name the
// units that are missing instead of writing a partial result.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderer/core/image.h"
#include "renderer/integrator/pixel_sums.h"
#include "renderer/integrator/render_unit.h"
#include "renderer/pipeline/render.h"
#include "renderer/scene/scene_desc.h"

namespace mapray {

inline constexpr const char* kPartAttribute = "maprayPart";

struct PartHeader {
  std::string version, build, job;
  std::string kind;   // "render", "sweep"
  std::string scene;  // the scene file as the command named it (for messages)
  std::string unit;   // unit_name(), or a sweep's "reference", "config 3/16"
  int width = 0, height = 0, spp = 0;
  RenderUnit render_unit;
  RowBand rows;
  std::vector<SampleNode> nodes;  // the sums' nodes; empty: finished channels
  PixelFinish finish;
  std::vector<std::string> channels;
  nlohmann::json extra;  // what a merge needs besides pixels (a sweep row's figures)
  // The digest of the pixel data as written (write_part sets it): a part whose bits changed
  // since, on a disk or in a copy, is refused rather than merged.
  std::string pixels;
};

// The digest every part of one job carries: version, build, the scene description and the
// job's settings (what the command line adds to the scene).
std::string job_digest(const std::string& kind, const SceneDesc& scene,
                       const std::string& settings);

// The header of a render unit's result.
PartHeader render_part_header(const std::string& kind, const SceneDesc& scene,
                              const std::string& settings, const RenderResult& result,
                              const RenderUnit& unit);

// Writes the result (its film, or its sums when it has them) with header, atomically.
// Throws IoError.
void write_part(const PartHeader& header, const RenderResult& result, const std::string& path);

// Throws UsageError naming the path when the file is not a mapray part; IoError when it
// cannot be read.
PartHeader read_part_header(const std::string& path);

// A part's finished channels, in the order its header lists them (an EXR stores channels
// sorted by name). Throws UsageError when they do not match the header, IoError.
Image read_part_film(const PartHeader& header, const std::string& path);

// The whole film from render parts of one job (of `kind`: "render", or "compare" for a
// compare's reference), bit for bit what one process renders. Throws UsageError (parts of
// different jobs, a unit twice, units missing: each named), IoError.
struct MergedFilm {
  Image film;
  std::vector<PartHeader> parts;
};
MergedFilm merge_film_parts(const std::vector<std::string>& paths, const std::string& kind);

// merge_film_parts' error for units that have no part, with the bands that have none at all
// (a Slurm render's task K renders band K: those are the tasks to run again).
class MissingUnits : public UsageError {
 public:
  MissingUnits(const std::string& message, std::vector<int> empty_tiles)
      : UsageError(message), empty_tiles(std::move(empty_tiles)) {}
  std::vector<int> empty_tiles;
};

// The .exr files in `dir`, in name order (none when it does not exist), less the temporaries
// a writer killed mid-write leaves.
std::vector<std::string> part_files_in(const std::string& dir);

// Parts of one job, each header read: throws UsageError for a part of another job (saying
// whether the version, the build or the scene and settings differ) or of another kind.
std::vector<PartHeader> read_job_parts(const std::vector<std::string>& paths,
                                       const std::string& kind);

}  // namespace mapray
