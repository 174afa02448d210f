#include "tests/fuzz/command_inputs.h"

#include <algorithm>
#include <filesystem>
#include <typeinfo>

#include "renderer/commands/frames.h"
#include "renderer/core/errors.h"
#include "renderer/parts/part_file.h"
#include "renderer/pipeline/render.h"
#include "renderer/pipeline/scene_loader.h"
#include "tests/fuzz/asset_mutator.h"
#include "tests/fuzz/bad_pixel.h"
#include "tests/fuzz/forged_parts.h"
#include "tests/fuzz/fuzz_files.h"
#include "tests/fuzz/fuzz_random.h"

namespace mapray::fuzz {

namespace {

namespace fs = std::filesystem;

// Unit `unit` of the scene at 24x32 (two rows of render tiles) with `spp` samples (another
// count is another job), written as a part.
std::string render_part(const std::string& scene_path, const RenderUnit& unit,
                        const std::string& spp, const fs::path& path) {
  SceneDesc scene = load_scene(scene_path, {{"render.resolution", "[24, 32]"},
                                            {"render.spp", spp}});
  RenderOptions options;
  options.threads = 1;
  options.unit = unit;
  const RenderResult result = render_scene(scene, options);
  write_part(render_part_header("render", scene, "", result, options.unit), result,
             path.string());
  return read_bytes(path);
}

// Frames text past the reader's bounds: a line of 100,000 characters, 10,001 frames.
std::string oversized_frames(Random& random, std::string& label) {
  if (random.below(2) == 0) {
    label += " a line of 100000 characters";
    return "lights.torch.look_at = [" + std::string(100000, '1') + ", 0, 0]\n";
  }
  label += " 10001 frames";
  std::string text;
  for (int f = 0; f < 10001; ++f) text += "render.spp = 1\n";
  return text;
}

// Frames text with one to three edits: a line's value replaced, a line duplicated or cut, a
// fragment inserted.
std::string mutated_frames(std::string text, Random& random, std::string& label) {
  static const std::vector<std::string> kFragments = {
      "=", ";", "#", "\n", "lights.torch.look_at", " = [1e39, 0, 0]", " = nan", "a.b.c.d = 1",
      "render.resolution = [16384, 16384]", std::string(1, '\0'), "\xff", "lights = 1"};
  const int edits = 1 + int(random.below(3));
  for (int e = 0; e < edits && !text.empty(); ++e) {
    const size_t at = random.below(text.size());
    switch (random.below(3)) {
      case 0:
        text.insert(at, random.pick(kFragments));
        label += " fragment inserted at " + std::to_string(at);
        break;
      case 1:
        text.erase(at, 1 + random.below(std::min<size_t>(40, text.size() - at)));
        label += " span cut at " + std::to_string(at);
        break;
      default:
        text.insert(at, text.substr(at, random.below(std::min<size_t>(200, text.size() - at))));
        label += " span repeated at " + std::to_string(at);
        break;
    }
  }
  return text;
}

}  // namespace

CommandInputs::CommandInputs(const std::string& corpus, std::string folder)
    : corpus_(corpus), folder_(fs::absolute(folder).string()) {
  fs::create_directories(folder_);
  frames_text_ = read_bytes(fs::path(corpus_) / "lightmap" / "torch-swing.frames");
  const std::string scene = (fs::path(corpus_) / "shadows" / "bias.toml").string();
  const fs::path dir(folder_);
  parts_ = {render_part(scene, RenderUnit{0, 2, {}}, "2", dir / "seed-0.exr"),
            render_part(scene, RenderUnit{1, 2, {}}, "2", dir / "seed-1.exr"),
            render_part(scene, RenderUnit{0, 2, {}}, "3", dir / "seed-other.exr"),
            render_part(scene, RenderUnit{0, 1, SampleRange{0, 16}}, "32", dir / "seed-s0.exr"),
            render_part(scene, RenderUnit{0, 1, SampleRange{16, 32}}, "32", dir / "seed-s1.exr")};
}

CommandOutcome CommandInputs::run(uint64_t seed, uint64_t index, std::string& label,
                                  std::string& finding) const {
  try {
    if (index % 2 == 0) return run_frames(seed, index, label);
    return run_merge(seed, index, label, finding);
  } catch (const SceneError&) {
    return CommandOutcome::kRejected;
  } catch (const UsageError&) {
    return CommandOutcome::kRejected;
  } catch (const IoError&) {
    return CommandOutcome::kRejected;
  } catch (const std::exception& e) {
    finding = std::string("uncaught ") + typeid(e).name() + ": " + e.what();
    return CommandOutcome::kFinding;
  }
}

CommandOutcome CommandInputs::run_frames(uint64_t seed, uint64_t index, std::string& label) const {
  Random random(seed ^ 0xf4a3e5, index);
  label = "frames file:";
  const std::string text = random.below(16) == 0 ? oversized_frames(random, label)
                                                 : mutated_frames(frames_text_, random, label);
  const fs::path path = fs::path(folder_) / "input.frames";
  write_bytes(path, text);
  const std::vector<FrameEdits> frames = read_frames_file(path.string());
  // Each of the first frames' edits loaded over the room: validated as `--set`s are.
  const std::string scene = (fs::path(corpus_) / "lightmap" / "quake-room.toml").string();
  for (size_t f = 0; f < std::min<size_t>(frames.size(), 3); ++f) load_scene(scene, frames[f].sets);
  return CommandOutcome::kAccepted;
}

CommandOutcome CommandInputs::run_merge(uint64_t seed, uint64_t index, std::string& label,
                                        std::string& finding) const {
  Random random(seed ^ 0x9a475, index);
  label = "merge:";
  // Two bands, or a band of another job in place of one, or two sample ranges; one of them
  // repeated, its bytes mutated, or its description forged (or both's, alike).
  std::vector<std::string> bytes;
  switch (random.below(3)) {
    case 0: bytes = {parts_[0], parts_[random.below(4) == 0 ? 2 : 1]}; break;
    case 1: bytes = {parts_[0], parts_[1]}; break;
    default: bytes = {parts_[3], parts_[4]}; label += " sample ranges"; break;
  }
  const size_t mutated = random.below(2);
  const std::string scratch = (fs::path(folder_) / "scratch.exr").string();
  if (random.below(8) == 0) {
    bytes[1] = bytes[0];
    label += " part 0 twice";
  } else if (random.below(2) == 0) {
    label += " part " + std::to_string(mutated) + ":";
    bytes[mutated] = mutate_bytes(bytes[mutated], random, label);
  } else {
    const bool both = random.below(2) == 0;
    label += both ? " both descriptions:" : " description " + std::to_string(mutated) + ":";
    const uint64_t edits = random.next();
    for (size_t p = 0; p < bytes.size(); ++p) {
      if (!both && p != mutated) continue;
      Random same(edits, 0);  // alike in both parts
      std::string ignored;
      bytes[p] = forged_part(bytes[p], same, p == 0 || !both ? label : ignored, scratch);
    }
  }
  std::vector<std::string> paths;
  for (size_t p = 0; p < bytes.size(); ++p) {
    paths.push_back((fs::path(folder_) / ("input-" + std::to_string(p) + ".exr")).string());
    write_bytes(paths.back(), bytes[p]);
  }
  finding = bad_pixel(merge_film_parts(paths, "render").film);
  return finding.empty() ? CommandOutcome::kAccepted : CommandOutcome::kFinding;
}

}  // namespace mapray::fuzz
