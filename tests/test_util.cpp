#include "tests/test_util.h"

#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <unistd.h>

#include <gtest/gtest.h>

#include "renderer/pipeline/build.h"
#include "renderer/pipeline/scene_loader.h"

namespace mapray::test {

std::vector<SimdLanes> simd_lane_choices(bool scalar) {
  std::vector<SimdLanes> lanes;
  if (scalar) lanes.push_back(SimdLanes::kScalar);
  if (__builtin_cpu_supports("avx2")) lanes.push_back(SimdLanes::k8);
  if (__builtin_cpu_supports("avx512f")) lanes.push_back(SimdLanes::k16);
  return lanes;
}

RenderOptions quiet(int threads) {
  RenderOptions options;
  options.threads = threads;
  options.progress = false;
  return options;
}

SceneError scene_error(const std::string& text, const std::string& path) {
  return thrown_scene_error([&] { build_scene(load_scene_from_string(text, path), 1); },
                            "the scene\n" + text);
}

std::filesystem::path temp_dir(const std::string& tag) {
  static std::atomic<int> counter{0};
  auto dir =
      std::filesystem::temp_directory_path() /
      ("mapray-test-" + tag + "-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::filesystem::path write_file(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
  return path;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

int run_command(const std::string& command) {
  int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

int run_mapray(const std::string& arguments) {
  return run_command(kMaprayExe + " " + arguments);
}

std::filesystem::path source_dir() {
  return MAPRAY_SOURCE_DIR;
}

std::filesystem::path asset(const std::string& name) {
  return source_dir() / "scenes" / "assets" / name;
}

glm::vec3 face_normal(const TriangleMesh& mesh, const glm::uvec3& t) {
  const glm::vec3& p0 = mesh.positions[t.x];
  return glm::normalize(glm::cross(mesh.positions[t.y] - p0, mesh.positions[t.z] - p0));
}

void figure(const char* format, ...) {
  char text[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(text, sizeof text, format, args);
  va_end(args);
  std::string value = text;
  while (!value.empty() && value.back() == '\n') value.pop_back();
  // Numbered per test: the test's name and how many figures it has recorded so far.
  static std::map<std::string, int> counts;
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string test = info ? std::string(info->test_suite_name()) + "." + info->name() : "";
  ::testing::Test::RecordProperty("figure_" + std::to_string(++counts[test]), value);
}

size_t open_edges(const TriangleMesh& mesh) {
  std::map<std::tuple<float, float, float>, int> id;
  auto vertex = [&](unsigned v) {
    const glm::vec3& p = mesh.positions[v];
    return id.try_emplace({p.x, p.y, p.z}, int(id.size())).first->second;
  };
  std::map<std::pair<int, int>, int> uses;
  for (const glm::uvec3& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = vertex(t[k]), b = vertex(t[(k + 1) % 3]);
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  size_t open = 0;
  for (const auto& [edge, count] : uses) open += count != 2;
  return open;
}

}  // namespace mapray::test
