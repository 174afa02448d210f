// Small helpers shared by the test suites.
#pragma once

#include <cstddef>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "renderer/core/errors.h"
#include "renderer/core/mesh.h"
#include "renderer/core/simd_lanes.h"
#include "renderer/pipeline/render.h"
#include "renderer/scene/scene_desc.h"

namespace mapray::test {

inline constexpr float kPi = std::numbers::pi_v<float>;

// The mapray executable of this build (the CLI tests run it).
inline const std::string kMaprayExe = MAPRAY_EXE;

// Render options for a test: all cores (or `threads`), no progress line.
RenderOptions quiet(int threads = 0);
// The lane counts a wide kernel can run with on this processor: the scalar path first when
// `scalar`, then 8 (AVX2) and 16 (AVX-512) where supported.
std::vector<SimdLanes> simd_lane_choices(bool scalar);

// A figure a test measured (a mismatch, a count), kept out of the test's output: it is
// recorded as a property of the running test, "figure_1", "figure_2", ... in order, which
// `--gtest_output=xml:FILE` (or ctest's `--output-junit`) writes. printf's format.
void figure(const char* format, ...) __attribute__((format(printf, 1, 2)));

// The SceneError that `action` throws. When it throws none: a test failure naming `what`, and
// an error at line 0 with no message (so the caller's checks of it fail as well).
template <typename Action>
SceneError thrown_scene_error(Action&& action, const std::string& what = "the action") {
  try {
    action();
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a SceneError from " << what;
  return SceneError({}, "");
}

// The SceneError that loading and building `text` (read as from `path`) raises. When the scene
// is accepted: a test failure, and an error at line 0 with no message.
SceneError scene_error(const std::string& text, const std::string& path = "s.toml");

// A fresh empty folder under the system temp folder, unique per call.
std::filesystem::path temp_dir(const std::string& tag);

// Writes text to a file (creating folders) and returns its path.
std::filesystem::path write_file(const std::filesystem::path& path, const std::string& text);

// A file's whole text ("" when it cannot be read).
std::string read_file(const std::filesystem::path& path);

// Texture `name` of `scene` as its type's record (renderer/textures/); std::bad_cast when it is
// of another type.
template <typename Desc>
const Desc& texture_as(const SceneDesc& scene, const std::string& name) {
  return dynamic_cast<const Desc&>(*scene.textures.at(name));
}

// Material `name` of `scene` as its type's record (renderer/materials/), likewise.
template <typename Desc>
const Desc& material_as(const SceneDesc& scene, const std::string& name) {
  return dynamic_cast<const Desc&>(*scene.materials.at(name));
}

// Light `name` of `scene` as its type's record (renderer/lights/), likewise.
template <typename Desc>
const Desc& light_as(const SceneDesc& scene, const std::string& name) {
  return dynamic_cast<const Desc&>(*scene.lights.at(name));
}

// Runs a shell command; returns its exit code (or -1 if it did not exit normally).
int run_command(const std::string& command);

// Runs this build's mapray with `arguments` (shell words): its exit code, as run_command's.
int run_mapray(const std::string& arguments);

// The repository root (tests find scenes/ and tools/ through it).
std::filesystem::path source_dir();

// scenes/assets/NAME, the assets the scenes use.
std::filesystem::path asset(const std::string& name);

// The unit normal of triangle t of the mesh, by its winding.
glm::vec3 face_normal(const TriangleMesh& mesh, const glm::uvec3& t);

// How many edges of the mesh, its vertices compared by position (exactly), are not shared by
// exactly two triangles: 0 for a closed surface without cracks or T-junctions.
size_t open_edges(const TriangleMesh& mesh);

}  // namespace mapray::test
