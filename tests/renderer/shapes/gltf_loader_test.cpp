// glTF loading: the committed cube (both containers), node transforms, and malformed files that
// must end in a SceneError naming the file rather than a crash.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "renderer/core/errors.h"
#include "renderer/shapes/gltf_loader.h"
#include "tests/test_util.h"
#include "textures/image_texture.h"

namespace mapray {
namespace {

namespace fs = std::filesystem;

const FileLoc kLoc{"scene.toml", 12, 8};

std::string base64(const std::vector<unsigned char>& bytes) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t n = uint32_t(bytes[i]) << 16 |
                       (i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0) |
                       (i + 2 < bytes.size() ? uint32_t(bytes[i + 2]) : 0);
    out += kDigits[(n >> 18) & 63];
    out += kDigits[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[n & 63] : '=';
  }
  return out;
}

// A one-triangle glTF: vertices (0,0,0), (1,0,0), (0,1,0), normals +z (counter-clockwise from +z).
struct TriangleGltf {
  std::string scene = R"("scene": 0, "scenes": [{"nodes": [0]}],)";
  std::string nodes = R"([{"mesh": 0}])";
  int mode = 4;
  int position_count = 3;         // the accessor's count; more than 3 reads past the buffer
  std::vector<uint16_t> indices;  // empty: not indexed
};

std::string make_gltf(const TriangleGltf& t) {
  std::vector<unsigned char> buffer;
  auto put = [&](const void* p, size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    buffer.insert(buffer.end(), b, b + n);
  };
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const float normals[9] = {0, 0, 1, 0, 0, 1, 0, 0, 1};
  put(positions, sizeof(positions));
  put(normals, sizeof(normals));
  for (uint16_t i : t.indices) put(&i, 2);
  while (buffer.size() % 4) buffer.push_back(0);
  const size_t index_bytes = t.indices.size() * 2;
  std::string json = "{\"asset\": {\"version\": \"2.0\"}, " + t.scene + "\"nodes\": " + t.nodes +
                     ", \"meshes\": [{\"primitives\": [{\"attributes\": {\"POSITION\": 0, "
                     "\"NORMAL\": 1}, \"mode\": " +
                     std::to_string(t.mode) + (t.indices.empty() ? "" : ", \"indices\": 2") +
                     "}]}], \"accessors\": [" +
                     "{\"bufferView\": 0, \"componentType\": 5126, \"count\": " +
                     std::to_string(t.position_count) + ", \"type\": \"VEC3\"}, " +
                     "{\"bufferView\": 1, \"componentType\": 5126, \"count\": 3, \"type\": "
                     "\"VEC3\"}";
  if (!t.indices.empty()) {
    json += ", {\"bufferView\": 2, \"componentType\": 5123, \"count\": " +
            std::to_string(t.indices.size()) + ", \"type\": \"SCALAR\"}";
  }
  json +=
      "], \"bufferViews\": [{\"buffer\": 0, \"byteOffset\": 0, \"byteLength\": 36}, "
      "{\"buffer\": 0, \"byteOffset\": 36, \"byteLength\": 36}";
  if (!t.indices.empty()) {
    json += ", {\"buffer\": 0, \"byteOffset\": 72, \"byteLength\": " + std::to_string(index_bytes) +
            "}";
  }
  json += "], \"buffers\": [{\"byteLength\": " + std::to_string(buffer.size()) +
          ", \"uri\": \"data:application/octet-stream;base64," + base64(buffer) + "\"}]}";
  return json;
}

std::vector<GltfPrimitive> load_text(const std::string& json, const std::string& tag) {
  const fs::path path = test::temp_dir("gltf-" + tag) / "model.gltf";
  test::write_file(path, json);
  return load_gltf(path.string(), kLoc);
}

// Loads and expects a SceneError at kLoc naming the file and containing `needle`.
void expect_scene_error(const std::string& json, const std::string& tag,
                        const std::string& needle) {
  const fs::path path = test::temp_dir("gltf-" + tag) / "bad.gltf";
  test::write_file(path, json);
  const SceneError e = test::thrown_scene_error(
      [&] { load_gltf(path.string(), kLoc); },
      (testing::Message() << tag << ": expected SceneError").GetString());
  EXPECT_EQ(e.loc().line, kLoc.line) << tag;
  EXPECT_EQ(e.message().rfind(path.string() + ": ", 0), 0u) << e.message();
  EXPECT_NE(e.message().find(needle), std::string::npos) << tag << ": " << e.message();
}

void check_committed_cube(const std::vector<GltfPrimitive>& primitives) {
  ASSERT_EQ(primitives.size(), 1u);
  const GltfPrimitive& cube = primitives[0];
  const TriangleMesh& mesh = cube.mesh;
  EXPECT_EQ(mesh.triangles.size(), 12u);
  ASSERT_EQ(mesh.positions.size(), 24u);
  ASSERT_EQ(mesh.normals.size(), 24u);
  ASSERT_EQ(mesh.uvs.size(), 24u);
  // Node "cube" scales the unit cube by 2 inside node "base", translated by (0, 1, 0): parent
  // after child gives [-1, 0, -1]..[1, 2, 1] (child after parent would give y up to 3).
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& p : mesh.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  EXPECT_EQ(lo, glm::vec3(-1.0f, 0.0f, -1.0f));
  EXPECT_EQ(hi, glm::vec3(1.0f, 2.0f, 1.0f));
  for (const glm::uvec3& t : mesh.triangles) {
    // Counter-clockwise from outside: the winding normal agrees with the vertex normal.
    const glm::vec3 winding = glm::cross(mesh.positions[t.y] - mesh.positions[t.x],
                                         mesh.positions[t.z] - mesh.positions[t.x]);
    EXPECT_GT(glm::dot(winding, mesh.normals[t.x]), 0.0f);
  }
  for (const glm::vec2& uv : mesh.uvs) {
    EXPECT_TRUE(uv.x >= 0.0f && uv.x <= 1.0f && uv.y >= 0.0f && uv.y <= 1.0f);
  }
  EXPECT_EQ(cube.material.base_color_factor, glm::vec3(1.0f));
  ASSERT_NE(cube.material.base_color_texture, nullptr);
  const auto* texture = dynamic_cast<const ImageTexture*>(cube.material.base_color_texture.get());
  ASSERT_NE(texture, nullptr);
  EXPECT_EQ(texture->width(), 128);
  EXPECT_EQ(texture->height(), 128);
  EXPECT_EQ(texture->wrap(), WrapMode::kRepeat);
  // The red orientation marker is in the image's top-left, i.e. at uv near (0, 0); its sRGB
  // (0.85, 0.10, 0.08) decodes to about (0.70, 0.010, 0.007).
  const glm::vec3 marker = texture->lookup({0.04f, 0.04f});
  EXPECT_NEAR(marker.x, srgb_to_linear(217.0f / 255.0f), 1e-3f);
  EXPECT_LT(marker.y, 0.02f);
  EXPECT_LT(texture->lookup({0.96f, 0.04f}).x, 0.5f);  // no marker at the top-right
}

TEST(GltfLoader, LoadsCommittedTexturedCubeGltf) {
  check_committed_cube(load_gltf(test::asset("textured_cube.gltf").string(), kLoc));
}

TEST(GltfLoader, LoadsCommittedTexturedCubeGlb) {
  check_committed_cube(load_gltf(test::asset("textured_cube.glb").string(), kLoc));
}

// TEXCOORD_1 is a light map's layout: one per vertex, inside the unit square; a file without
// one has none.
TEST(GltfLoader, ReadsTexcoord1AsTheLightMapLayout) {
  const auto primitives = load_gltf(test::asset("crate_uv1.gltf").string(), kLoc);
  ASSERT_EQ(primitives.size(), 1u);
  const TriangleMesh& mesh = primitives[0].mesh;
  ASSERT_EQ(mesh.lightmap_uvs.size(), mesh.positions.size());
  for (const glm::vec2& uv : mesh.lightmap_uvs) {
    EXPECT_TRUE(uv.x > 0.0f && uv.x < 1.0f && uv.y > 0.0f && uv.y < 1.0f) << uv.x << ", " << uv.y;
  }
  EXPECT_TRUE(load_gltf(test::asset("l_block.gltf").string(), kLoc)[0].mesh.lightmap_uvs.empty());
}

// The normal tile (tools/make_assets.py) has NORMAL and TEXCOORD_0 but no TANGENT: its frame
// is generated (u along +x, v along +z on a square facing +y: the bitangent points to -z, up
// the image, so w = +1), and its normal map is
// read as linear values (a flat texel stores 128/255, which sRGB would decode to 0.22).
TEST(GltfLoader, NormalTextureGetsLinearTexelsAndGeneratedTangents) {
  const auto primitives = load_gltf(test::asset("normal_tile.gltf").string(), kLoc);
  ASSERT_EQ(primitives.size(), 1u);
  const GltfPrimitive& tile = primitives[0];
  ASSERT_NE(tile.material.normal_texture, nullptr);
  EXPECT_EQ(tile.material.normal_scale, 1.0f);
  ASSERT_EQ(tile.mesh.tangents.size(), 4u);
  for (const glm::vec4& t : tile.mesh.tangents) EXPECT_EQ(t, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
  const auto* map = dynamic_cast<const ImageTexture*>(tile.material.normal_texture.get());
  ASSERT_NE(map, nullptr);
  const glm::vec3 flat = map->lookup(glm::vec2(0.5f / 128.0f));
  EXPECT_NEAR(flat.x, 128.0f / 255.0f, 1e-6f);
  EXPECT_NEAR(flat.y, 128.0f / 255.0f, 1e-6f);
  EXPECT_NEAR(flat.z, 1.0f, 1e-6f);
}

// A normal map needs uv (the file still loads, without it) and is read on TEXCOORD_0 only.
TEST(GltfLoader, NormalTextureNeedsUvAndTexcoordZero) {
  std::ifstream in(test::asset("normal_tile.gltf"));
  const nlohmann::json tile = nlohmann::json::parse(in);
  nlohmann::json no_uv = tile;
  no_uv["meshes"][0]["primitives"][0]["attributes"].erase("TEXCOORD_0");
  const auto without_uv = load_text(no_uv.dump(), "normal-no-uv");
  ASSERT_EQ(without_uv.size(), 1u);
  EXPECT_EQ(without_uv[0].material.normal_texture, nullptr);
  EXPECT_TRUE(without_uv[0].mesh.tangents.empty());
  nlohmann::json second_set = tile;
  second_set["materials"][0]["normalTexture"]["texCoord"] = 1;
  const SceneError e = test::thrown_scene_error(
      [&] { load_text(second_set.dump(), "normal-texcoord-1"); });
  EXPECT_NE(e.message().find("normalTexture uses TEXCOORD_1"), std::string::npos) << e.what();
}

TEST(GltfLoader, NonIndexedTriangle) {
  const auto primitives = load_text(make_gltf({}), "plain");
  ASSERT_EQ(primitives.size(), 1u);
  EXPECT_EQ(primitives[0].mesh.triangles.size(), 1u);
  EXPECT_EQ(primitives[0].mesh.triangles[0], glm::uvec3(0, 1, 2));
  EXPECT_TRUE(primitives[0].mesh.uvs.empty());
  EXPECT_EQ(primitives[0].material.base_color_texture, nullptr);
  EXPECT_EQ(primitives[0].material.base_color_factor, glm::vec3(1.0f));
}

TEST(GltfLoader, IndexedTriangles) {
  TriangleGltf t;
  t.indices = {0, 1, 2, 2, 1, 0};
  const auto primitives = load_text(make_gltf(t), "indexed");
  ASSERT_EQ(primitives.size(), 1u);
  ASSERT_EQ(primitives[0].mesh.triangles.size(), 2u);
  EXPECT_EQ(primitives[0].mesh.triangles[1], glm::uvec3(2, 1, 0));
}

TEST(GltfLoader, MatrixAndTrsComposeDownTheHierarchy) {
  TriangleGltf t;
  // Parent: column-major matrix translating by (10, 0, 0). Child: scale 2, then 90 degrees
  // about +z (quaternion x, y, z, w = 0, 0, sin 45, cos 45).
  t.nodes = R"([{"children": [1], "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 10,0,0,1]},
                {"mesh": 0, "scale": [2, 2, 2],
                 "rotation": [0, 0, 0.70710678, 0.70710678]}])";
  const auto primitives = load_text(make_gltf(t), "hierarchy");
  ASSERT_EQ(primitives.size(), 1u);
  const TriangleMesh& mesh = primitives[0].mesh;
  const glm::vec3 expected[3] = {{10, 0, 0}, {10, 2, 0}, {8, 0, 0}};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(glm::length(mesh.positions[i] - expected[i]), 0.0f, 1e-5f) << i;
    EXPECT_NEAR(glm::length(mesh.normals[i] - glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
  }
}

TEST(GltfLoader, MirroringNodeKeepsWindingWithNormals) {
  TriangleGltf t;
  t.nodes = R"([{"mesh": 0, "scale": [1, 1, -1]}])";
  const TriangleMesh mesh = load_text(make_gltf(t), "mirror").at(0).mesh;
  const glm::uvec3 tri = mesh.triangles[0];
  const glm::vec3 winding = glm::cross(mesh.positions[tri.y] - mesh.positions[tri.x],
                                       mesh.positions[tri.z] - mesh.positions[tri.x]);
  EXPECT_NEAR(mesh.normals[0].z, -1.0f, 1e-6f);
  EXPECT_GT(glm::dot(winding, mesh.normals[0]), 0.0f);
}

TEST(GltfLoader, WithoutScenesEveryRootNodeIsLoaded) {
  TriangleGltf t;
  t.scene = "";
  t.nodes = R"([{"mesh": 0, "translation": [5, 0, 0]}, {"mesh": 0, "children": [2]},
                {"translation": [0, 3, 0], "mesh": 0}])";
  const auto primitives = load_text(make_gltf(t), "no-scene");
  ASSERT_EQ(primitives.size(), 3u);
  EXPECT_EQ(primitives[0].mesh.positions[0], glm::vec3(5, 0, 0));
  EXPECT_EQ(primitives[1].mesh.positions[0], glm::vec3(0, 0, 0));
  EXPECT_EQ(primitives[2].mesh.positions[0], glm::vec3(0, 3, 0));
}

TEST(GltfLoader, MissingFile) {
  const std::string path = (test::temp_dir("gltf-missing") / "none.glb").string();
  const SceneError e = test::thrown_scene_error([&] { load_gltf(path, kLoc); });
  EXPECT_EQ(e.loc().line, kLoc.line);
  EXPECT_EQ(e.message().rfind(path + ": ", 0), 0u) << e.message();
}

TEST(GltfLoader, TruncatedGlbIsASceneError) {
  std::ifstream in(test::asset("textured_cube.glb"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 1000u);
  const fs::path dir = test::temp_dir("gltf-truncated");
  // Cut inside the JSON chunk, inside the binary chunk, and just before the end.
  for (size_t keep : {size_t(40), bytes.size() / 2, bytes.size() - 3}) {
    const fs::path path = dir / ("cut" + std::to_string(keep) + ".glb");
    std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(keep));
    const SceneError e = test::thrown_scene_error(
        [&] { load_gltf(path.string(), kLoc); },
        (testing::Message() << "expected SceneError for " << keep << " bytes").GetString());
    EXPECT_EQ(e.message().rfind(path.string() + ": ", 0), 0u) << e.message();
  }
}

TEST(GltfLoader, CorruptJsonIsASceneError) {
  std::ifstream in(test::asset("textured_cube.gltf"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  expect_scene_error(text.substr(0, text.size() / 2), "corrupt-json", "glTF");
  expect_scene_error("", "empty", "glTF");
  expect_scene_error("glTF but not really", "fake-magic", "glTF");
}

TEST(GltfLoader, AccessorPastTheEndOfItsBufferViewIsASceneError) {
  TriangleGltf t;
  t.position_count = 4;  // 48 bytes from a 36-byte view
  expect_scene_error(make_gltf(t), "accessor-bounds", "POSITION");
}

// An accessor of no elements (the fuzzer's structured glTF edits: a primitive of no vertices
// reached a copy from a null buffer, which the sanitizers report).
TEST(GltfLoader, AnAccessorOfNoElementsIsASceneError) {
  TriangleGltf t;
  t.position_count = 0;
  expect_scene_error(make_gltf(t), "no-vertices", "POSITION (accessor 0): count is 0");
}

TEST(GltfLoader, IndexOutOfRangeIsASceneError) {
  TriangleGltf t;
  t.indices = {0, 1, 7};
  expect_scene_error(make_gltf(t), "index-range", "out of range");
}

TEST(GltfLoader, NonTriangleModeIsASceneError) {
  TriangleGltf t;
  t.mode = 1;
  expect_scene_error(make_gltf(t), "lines", "LINES");
}

TEST(GltfLoader, IncompleteTriangleIsASceneError) {
  TriangleGltf t;
  t.indices = {0, 1};
  expect_scene_error(make_gltf(t), "partial", "multiple of 3");
}

TEST(GltfLoader, NodeCycleIsASceneError) {
  TriangleGltf t;
  t.nodes = R"([{"children": [1]}, {"mesh": 0, "children": [0]}])";
  expect_scene_error(make_gltf(t), "cycle", "node");
}

// A PNG whose header claims 20000 x 20000 pixels (1.6 GB decoded, 6.4 GB as float texels) in a
// few bytes: it is refused before the decoder allocates.
TEST(GltfLoader, AnEmbeddedImageClaimingTooManyPixelsIsNotDecoded) {
  std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n',
                                    0,    0,   0,   13,  'I',  'H',  'D',  'R'};
  for (uint32_t side : {20000u, 20000u}) {
    for (int shift = 24; shift >= 0; shift -= 8) png.push_back((side >> shift) & 0xff);
  }
  png.insert(png.end(), {8, 6, 0, 0, 0, 0, 0, 0, 0});  // depth, colour type, ..., CRC
  std::string json = make_gltf(TriangleGltf{});
  json.pop_back();  // the closing brace
  json += ", \"images\": [{\"uri\": \"data:image/png;base64," + base64(png) + "\"}]}";
  expect_scene_error(json, "huge-image", "image 0 claims 20000x20000 pixels");
  // glTF allows PNG and JPEG only; the decoder would also take BMP, PSD, TGA and others.
  std::string bmp_json = make_gltf(TriangleGltf{});
  bmp_json.pop_back();
  bmp_json += ", \"images\": [{\"uri\": \"data:image/bmp;base64," +
              base64({'B', 'M', 0, 0, 0, 0, 0, 0, 0, 0, 54, 0, 0, 0}) + "\"}]}";
  expect_scene_error(bmp_json, "bmp-image", "image 0 is neither a PNG nor a JPEG");
}

}  // namespace
}  // namespace mapray
