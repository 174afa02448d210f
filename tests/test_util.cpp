#include "tests/test_util.h"

#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <unistd.h>

#include <gtest/gtest.h>

#include "renderer/scene/build.h"
#include "renderer/scene/scene_loader.h"

namespace mapray::test {

RenderOptions quiet(int threads) {
  RenderOptions options;
  options.threads = threads;
  options.progress = false;
  return options;
}

SceneError scene_error(const std::string& text, const std::string& path) {
  try {
    build_scene(load_scene_from_string(text, path), 1);
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted: " << text;
  return SceneError({}, "");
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
