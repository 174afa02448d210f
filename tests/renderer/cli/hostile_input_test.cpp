// The command as a hostile but realistic user drives it: each case below once crashed, hung,
// grew memory without bound or left a file behind. Every command runs under `timeout`, so a
// hang fails its test (exit 124) instead of stalling the suite.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/test_util.h"

namespace mapray {
namespace {

using test::read_file;

namespace fs = std::filesystem;

constexpr char kHeader[] = R"(format = 1
[render]
resolution = [24, 16]
spp = 1
[camera]
position = [0, 2, 4]
[materials.grey]
type = "diffuse"
albedo = [0.5, 0.5, 0.5]
[lights.key]
type = "point"
position = [0, 3, 0]
intensity = 10
)";

constexpr char kFloor[] = R"([objects.floor]
type = "plane"
material = "grey"
size = [4, 4]
)";

// Runs `mapray ARGS` with a 20 s limit; stderr goes to `err`.
int mapray(const std::string& args, const fs::path& err) {
  return test::run_command("timeout 20 " + test::kMaprayExe + " " + args + " 2> " + err.string() +
                           " > /dev/null");
}

// Renders `scene_text` from a fresh folder; expects exit 2, no image, and `message` (with the
// scene's own file name) on stderr.
void expect_cli_refusal(const std::string& tag, const std::string& scene_text,
                        const std::string& message, const std::string& extra_args = "") {
  const fs::path dir = test::temp_dir(tag);
  const fs::path scene = test::write_file(dir / "s.toml", scene_text);
  const fs::path err = dir / "err.txt";
  EXPECT_EQ(
      mapray("render " + scene.string() + " -o " + (dir / "out.png").string() + " " + extra_args,
             err),
      2)
      << tag << ": " << read_file(err);
  EXPECT_FALSE(fs::exists(dir / "out.png")) << tag;
  EXPECT_NE(read_file(err).find(message), std::string::npos) << tag << ": " << read_file(err);
}

std::string repeated(const std::string& part, int times) {
  std::string out;
  for (int i = 0; i < times; ++i) out += part;
  return out;
}

TEST(HostileInput, DeeplyNestedKeysAreRefusedBeforeParsing) {
  const std::string deep = "a" + repeated(".a", 50000);
  expect_cli_refusal("nest-header", kHeader + ("[" + deep + "]\n") + kFloor,
                     "s.toml:14:2: error: a dotted key or table header has more than 64 parts");
  expect_cli_refusal("nest-key", kHeader + (deep + " = 1\n") + kFloor,
                     "s.toml:14:1: error: a dotted key or table header has more than 64 parts");
  // The same bound holds for --set paths and values.
  expect_cli_refusal("nest-set-path", std::string(kHeader) + kFloor,
                     "error: the --set path has 50001 parts", "--set " + deep + "=1");
  expect_cli_refusal("nest-set-value", std::string(kHeader) + kFloor,
                     "error: a dotted key or table header has more than 64 parts",
                     "--set 'render.x={" + deep + "=1}'");
}

TEST(HostileInput, OnlyRegularFilesAreAssets) {
  const fs::path dir = test::temp_dir("assets");
  ASSERT_EQ(mkfifo((dir / "fifo.png").c_str(), 0600), 0);
  fs::create_symlink("/dev/zero", dir / "zero.png");
  fs::create_directory(dir / "folder.gltf");
  const std::string texture_scene = std::string(kHeader) +
                                    "[textures.t]\ntype = \"image\"\nfile = \"FILE\"\n"
                                    "[materials.m]\ntype = \"diffuse\"\nalbedo = \"t\"\n"
                                    "[objects.floor]\ntype = \"plane\"\nmaterial = \"m\"\n";
  for (const auto& [file, kind] :
       {std::pair{"fifo.png", "a FIFO"}, std::pair{"zero.png", "a character device"}}) {
    std::string text = texture_scene;
    text.replace(text.find("FILE"), 4, (dir / file).string());
    expect_cli_refusal(file, text,
                       "s.toml:16:8: error: cannot use " + (dir / file).string() +
                           " as a texture file: it is not a regular file (" + kind);
  }
  const std::string mesh = std::string(kHeader) + "[objects.m]\ntype = \"mesh\"\nfile = \"" +
                           (dir / "folder.gltf").string() + "\"\n";
  expect_cli_refusal("folder-mesh", mesh, "as a mesh file: it is a directory");
}

// A glTF file whose buffer is named by `uri`, holding one triangle.
std::string gltf_with_buffer(const std::string& uri) {
  return R"({"asset": {"version": "2.0"},
  "buffers": [{"uri": ")" +
         uri + R"(", "byteLength": 36}],
  "bufferViews": [{"buffer": 0, "byteLength": 36}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}]})";
}

TEST(HostileInput, GltfBuffersAreRegularFilesToo) {
  const fs::path dir = test::temp_dir("gltf-buffers");
  fs::create_directory(dir / "folder");
  ASSERT_EQ(mkfifo((dir / "fifo").c_str(), 0600), 0);
  fs::create_symlink("/dev/zero", dir / "zero");
  for (const auto& [uri, reason] : {std::pair{"folder", "it is a directory"},
                                    std::pair{"fifo", "it is not a regular file (a FIFO)"},
                                    std::pair{"zero", "(a character device)"}}) {
    const fs::path gltf = test::write_file(dir / "m.gltf", gltf_with_buffer(uri));
    expect_cli_refusal(
        std::string("buffer-") + uri,
        std::string(kHeader) + "[objects.m]\ntype = \"mesh\"\nfile = \"" + gltf.string() + "\"\n",
        reason);
  }
}

TEST(HostileInput, CountsAFileClaimsMustBeHeldByTheFile) {
  // 232 bytes claiming 268 million vertices and holding none (no buffer view).
  const fs::path dir = test::temp_dir("gltf-claims");
  const fs::path gltf = test::write_file(dir / "claim.gltf", R"({"asset": {"version": "2.0"},
  "accessors": [{"componentType": 5126, "count": 268435456, "type": "VEC3"}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}]})");
  expect_cli_refusal(
      "claims",
      std::string(kHeader) + "[objects.m]\ntype = \"mesh\"\nfile = \"" + gltf.string() + "\"\n",
      "POSITION has no buffer view: its 268435456 vertices");
}

TEST(HostileInput, ARenderAboveTheMemoryBudgetIsRefusedWithItsEstimate) {
  // The documented maximum resolution: an 11 GiB film, far above a 1 GiB budget.
  expect_cli_refusal("budget-film", std::string(kHeader) + kFloor,
                     "s.toml:2:1: error: this render would hold an estimated 11.0 GiB (film "
                     "16384x16384 x 11 channels: 11.0 GiB",
                     "--set 'render.resolution=[16384,16384]' --max-memory 1G");
  // A finely subdivided box: 50 million triangles.
  expect_cli_refusal(
      "budget-mesh",
      std::string(kHeader) +
          "[objects.box]\ntype = \"box\"\nmaterial = \"grey\"\nsubdivisions = 2048\n",
      "(object 'box': 7.5 GiB", "--max-memory 2G");
  expect_cli_refusal("budget-map", std::string(kHeader) + kFloor,
                     "shadow map of light 'key': 1.5 GiB",
                     "--set lights.key.shadow.method=map --set lights.key.shadow.resolution=8192 "
                     "--max-memory 1G");
  // A sweep checks every configuration before its first render, and writes nothing.
  {
    const fs::path dir = test::temp_dir("budget-sweep");
    const fs::path scene = test::write_file(dir / "s.toml", std::string(kHeader) + kFloor);
    const fs::path err = dir / "err.txt";
    EXPECT_EQ(mapray("sweep " + scene.string() + " -o " + (dir / "out").string() +
                         " --set lights.key.shadow.method=map"
                         " --vary lights.key.shadow.resolution=64,8192 --max-memory 1G",
                     err),
              2);
    EXPECT_NE(read_file(err).find("shadow map of light 'key': 1.5 GiB"), std::string::npos)
        << read_file(err);
    EXPECT_FALSE(fs::exists(dir / "out"));
  }
  expect_cli_refusal("budget-usage", std::string(kHeader) + kFloor,
                     "--max-memory: lots: expected a size such as 8G", "--max-memory lots");
}

TEST(HostileInput, TheImageAndItsLodPngAppearTogetherOrNotAtAll) {
  const fs::path dir = test::temp_dir("lod-png");
  const fs::path scene = test::write_file(dir / "s.toml", std::string(kHeader) + kFloor);
  const fs::path err = dir / "err.txt";
  test::write_file(dir / "file", "");
  // The heatmap cannot be written (its folder would be inside a file): no image either.
  EXPECT_EQ(mapray("render " + scene.string() + " -o " + (dir / "a.png").string() + " --lod-png " +
                       (dir / "file/lod.png").string(),
                   err),
            1);
  EXPECT_FALSE(fs::exists(dir / "a.png"));
  // Both folders are made when missing.
  EXPECT_EQ(mapray("render " + scene.string() + " -o " + (dir / "x/a.png").string() +
                       " --lod-png " + (dir / "y/lod.png").string(),
                   err),
            0)
      << read_file(err);
  EXPECT_TRUE(fs::exists(dir / "x/a.png"));
  EXPECT_TRUE(fs::exists(dir / "y/lod.png"));
  // One file cannot be both.
  EXPECT_EQ(mapray("render " + scene.string() + " -o " + (dir / "b.png").string() + " --lod-png " +
                       (dir / "./b.png").string(),
                   err),
            2);
  EXPECT_NE(read_file(err).find("is the -o image"), std::string::npos) << read_file(err);
  EXPECT_FALSE(fs::exists(dir / "b.png"));
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().string().find(".part"), std::string::npos) << entry.path();
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

// SIGINT while the image is being written: the temporary goes, the process dies of SIGINT.
TEST(HostileInput, InterruptWhileWritingLeavesNothing) {
  const fs::path dir = test::temp_dir("sigint");
  const fs::path scene = test::write_file(dir / "s.toml", std::string(kHeader) + kFloor);
  // The script waits for the temporary to appear, interrupts, and prints the exit status. Job
  // control is on: a script's background job would otherwise start with SIGINT ignored.
  const fs::path script = test::write_file(dir / "interrupt.sh", R"(
set -m
cd ")" + dir.string() + R"(" || exit 3
")" + test::kMaprayExe + R"(" render s.toml -o big.exr --quiet \
  --set 'render.resolution=[4096,4096]' &
pid=$!
for i in $(seq 1 20000); do
  if ls | grep -q 'big.*tmp'; then kill -INT $pid; wait $pid; echo "status $?"; exit 0; fi
  sleep 0.001
done
wait $pid
echo "never saw the temporary"
)");
  ASSERT_EQ(test::run_command("bash " + script.string() + " > " + (dir / "out.txt").string()), 0);
  EXPECT_EQ(read_file(dir / "out.txt"), "status 130\n");  // 128 + SIGINT
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename().string().find("big"), std::string::npos) << entry.path();
  }
}

TEST(HostileInput, MessagesComeAloneOnOneLine) {
  const fs::path dir = test::temp_dir("messages");
  // A corrupt PNG: libpng's own line is folded into mapray's message.
  std::string png = read_file(test::source_dir() / "scenes/assets/bricks_512.png");
  png[20] = char(png[20] ^ 0xff);
  test::write_file(dir / "bad.png", png);
  const std::string textured =
      std::string(kHeader) + "[textures.t]\ntype = \"image\"\nfile = \"" +
      (dir / "bad.png").string() +
      "\"\n[materials.m]\ntype = \"diffuse\"\nalbedo = \"t\"\n[objects.floor]\ntype = "
      "\"plane\"\nmaterial = \"m\"\n";
  const fs::path scene = test::write_file(dir / "s.toml", textured);
  const fs::path err = dir / "err.txt";
  EXPECT_EQ(mapray("render " + scene.string() + " -o " + (dir / "a.png").string(), err), 2);
  EXPECT_EQ(read_file(err).rfind(scene.string() + ":16:8: error: cannot read texture", 0), 0u)
      << read_file(err);
  // A NUL and an escape sequence in a string are spelt out, not cut short or sent raw.
  const fs::path nul = test::write_file(
      dir / "nul.toml", std::string(kHeader) + "[objects.a]\ntype = \"pl\\u0000ane\\u001b[31m\"\n");
  EXPECT_EQ(mapray("render " + nul.string() + " -o " + (dir / "b.png").string(), err), 2);
  EXPECT_NE(read_file(err).find("got \"pl\\x00ane\\x1b[31m\"\n"), std::string::npos)
      << read_file(err);
  // A [[render]] array is the scene's fault, not the --set argument's.
  std::string array = std::string(kHeader) + kFloor;
  array.replace(array.find("[render]"), 8, "[[render]]");
  const fs::path arrays = test::write_file(dir / "array.toml", array);
  EXPECT_EQ(
      mapray("render " + arrays.string() + " -o " + (dir / "c.png").string() + " --spp 2", err), 2);
  EXPECT_EQ(read_file(err).rfind(arrays.string() + ":2:1: error: 'render' is array", 0), 0u)
      << read_file(err);
}

TEST(HostileInput, CommandLineMistakesExitTwoWithAMessage) {
  const fs::path dir = test::temp_dir("cli-mistakes");
  const fs::path err = dir / "err.txt";
  EXPECT_EQ(mapray("frobnicate", err), 2);
  EXPECT_NE(read_file(err).find("unknown command 'frobnicate'; the commands are render, compare"),
            std::string::npos)
      << read_file(err);
  EXPECT_EQ(mapray("rendr x.toml", err), 2);
  EXPECT_NE(read_file(err).find("did you mean 'render'?"), std::string::npos) << read_file(err);
  EXPECT_EQ(mapray("report homework --scenes /nonexistent -o " + (dir / "hw").string(), err), 2);
  EXPECT_FALSE(fs::exists(dir / "hw"));
  // More threads than TBB allows: capped, and nothing printed with --quiet.
  const fs::path scene = test::write_file(dir / "s.toml", std::string(kHeader) + kFloor);
  EXPECT_EQ(mapray("render " + scene.string() + " -o " + (dir / "t.png").string() +
                       " --quiet --threads 1024",
                   err),
            0);
  EXPECT_EQ(read_file(err), "");
}

}  // namespace
}  // namespace mapray
