#include "tests/fuzz/hostile_files.h"

#include <sys/stat.h>

#include <cmath>
#include <filesystem>

#include "renderer/core/image.h"
#include "tests/fuzz/fuzz_files.h"
#include "tests/fuzz/hostile_grids.h"

namespace mapray::fuzz {

namespace {

namespace fs = std::filesystem;

std::string gltf_with_buffer(const std::string& uri, int count) {
  return R"({"asset": {"version": "2.0"}, "buffers": [{"uri": ")" + uri +
         R"(", "byteLength": 36}], "bufferViews": [{"buffer": 0, "byteLength": 36}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": )" +
         std::to_string(count) + R"(, "type": "VEC3"}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}]})";
}

}  // namespace

HostileFiles make_hostile_files(const std::string& folder, const std::string& png) {
  const fs::path dir(folder);
  fs::remove_all(dir);  // a previous run's
  fs::create_directories(dir);
  HostileFiles files;
  auto add = [&](const fs::path& path) { files.paths.push_back(path.string()); };

  mkfifo((dir / "fifo.png").c_str(), 0600);
  add(dir / "fifo.png");
  fs::create_symlink("/dev/zero", dir / "zero.png");
  add(dir / "zero.png");
  fs::create_directories(dir / "folder.gltf");
  add(dir / "folder.gltf");
  add(dir / "missing.png");

  std::string bytes = read_bytes(png);
  std::string corrupt = bytes;
  corrupt[20] = char(corrupt[20] ^ 0xff);
  write_bytes(dir / "corrupt.png", corrupt);
  add(dir / "corrupt.png");
  write_bytes(dir / "truncated.png", bytes.substr(0, bytes.size() / 3));
  add(dir / "truncated.png");

  Image texels(4, 4, {"R", "G", "B"});
  const float values[] = {NAN, INFINITY, -1.5f, 1e30f};
  for (size_t i = 0; i < texels.data().size(); ++i) texels.data()[i] = values[i % 4];
  write_image(texels, (dir / "texels.exr").string());
  add(dir / "texels.exr");

  write_bytes(dir / "claims.gltf", R"({"asset": {"version": "2.0"},
  "accessors": [{"componentType": 5126, "count": 268435456, "type": "VEC3"}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}]})");
  add(dir / "claims.gltf");
  write_bytes(dir / "overrun.gltf",
              gltf_with_buffer("data:application/octet-stream;base64,AAAA", 1000));
  add(dir / "overrun.gltf");
  write_bytes(dir / "fifo-buffer.gltf", gltf_with_buffer("fifo.png", 3));
  add(dir / "fifo-buffer.gltf");
  write_bytes(dir / "folder-buffer.gltf", gltf_with_buffer("folder.gltf", 3));
  add(dir / "folder-buffer.gltf");
  for (const std::string& grid : make_hostile_grids((dir / "grids").string()))
    files.paths.push_back(grid);
  return files;
}

}  // namespace mapray::fuzz
