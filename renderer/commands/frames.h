// `mapray render SCENE --frames FILE -o DIR`: a sequence of frames, each the scene with its own
// `--set` edits, rendered one after another with their light maps carried over
// (renderer/scene/lightmap_history.h). A frame whose edits differ from the previous frame's
// only under lights.* and render.* re-bakes just the luxels a changed light can reach
// (Rebake::kPartial), or every luxel (kFull), or none (kNone: the maps go stale, to measure what
// that costs). Writes DIR/frame_NNNN.exr (or .png) and DIR/frames.json: per frame its edits,
// build and render times, each light map's luxels baked and bake time, and with `reference`
// its error against the same frame without approximations.
//
// FILE holds one frame per line: `PATH=VALUE` edits separated by ';' (so no value may hold a
// ';'; an empty line is a frame with none); '#' starts a comment line. At most 10000 frames.
#pragma once

#include <string>
#include <vector>

#include "renderer/pipeline/render.h"
#include "renderer/scene/overrides.h"

namespace mapray {

struct FrameEdits {
  std::vector<Override> sets;
  int line = 0;  // in the frames file
};

// Throws SceneError (file:line:col) for an edit without '=' or a path, IoError for no file.
std::vector<FrameEdits> read_frames_file(const std::string& path);

struct FramesOptions {
  std::string frames_file;
  std::string out_dir;
  std::string extension = ".exr";
  Rebake rebake = Rebake::kPartial;
  bool reference = false;
  RenderOptions render;
};

// Every frame's scene is loaded (and its errors reported) before the first render; nothing is
// written before all frames are rendered. Returns a summary line per frame.
std::string run_frames(const std::string& scene_path, const std::vector<Override>& overrides,
                       const FramesOptions& options);

}  // namespace mapray
