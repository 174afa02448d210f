#include "tests/fuzz/gltf_edits.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/fuzz/base64.h"

namespace mapray::fuzz {

namespace {

using nlohmann::json;

constexpr int kFloat = 5126;
constexpr const char* kDataUri = "data:application/octet-stream;base64,";

// An accessor's floats, decoded from the data: URI of its buffer.
struct Floats {
  std::vector<float> values;  // count * components, tightly packed
  int components = 0;
};

int components_of(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4") return 4;
  return 0;
}

// The float accessor `index` of `gltf`, or nothing (not floats, not an embedded buffer).
std::optional<Floats> read_floats(const json& gltf, int index) {
  const json& accessor = gltf["accessors"][size_t(index)];
  if (accessor.value("componentType", 0) != kFloat || !accessor.contains("bufferView"))
    return std::nullopt;
  const json& view = gltf["bufferViews"][accessor["bufferView"].get<size_t>()];
  const std::string uri = gltf["buffers"][view.value("buffer", size_t(0))].value("uri", "");
  if (uri.rfind(kDataUri, 0) != 0) return std::nullopt;
  const std::string data = base64_decode(uri.substr(std::strlen(kDataUri)));
  Floats floats;
  floats.components = components_of(accessor.value("type", ""));
  const size_t element = sizeof(float) * size_t(floats.components);
  const size_t stride = view.value("byteStride", element);
  const size_t first =
      view.value("byteOffset", size_t(0)) + accessor.value("byteOffset", size_t(0));
  for (size_t i = 0; i < accessor.value("count", size_t(0)); ++i) {
    if (first + i * stride + element > data.size()) return std::nullopt;
    for (int c = 0; c < floats.components; ++c) {
      float value;
      std::memcpy(&value, &data[first + i * stride + sizeof(float) * size_t(c)], sizeof value);
      floats.values.push_back(value);
    }
  }
  return floats;
}

// `floats` as a new accessor of type `type` over a buffer and view of their own; its index.
int add_floats(json& gltf, const std::vector<float>& floats, const std::string& type) {
  const std::string bytes(reinterpret_cast<const char*>(floats.data()),
                          floats.size() * sizeof(float));
  gltf["buffers"].push_back({{"uri", kDataUri + base64_encode(bytes)},
                             {"byteLength", bytes.size()}});
  gltf["bufferViews"].push_back({{"buffer", gltf["buffers"].size() - 1},
                                 {"byteLength", bytes.size()}});
  const size_t components = size_t(components_of(type));
  gltf["accessors"].push_back({{"bufferView", gltf["bufferViews"].size() - 1},
                               {"componentType", kFloat},
                               {"count", components ? floats.size() / components : 0},
                               {"type", type}});
  return int(gltf["accessors"].size() - 1);
}

// A second uv set that lays out no light map a renderer can trust.
void hostile_second_uv(json& gltf, json& primitive, size_t vertices, Random& random,
                       std::string& label) {
  std::vector<float> uv;
  size_t count = vertices;
  switch (random.below(4)) {
    case 0:  // every triangle on the same few texels
      for (size_t v = 0; v < vertices; ++v)
        uv.insert(uv.end(), {0.1f * float(v % 3 == 1), 0.1f * float(v % 3 == 2)});
      label += " TEXCOORD_1 whose triangles overlap";
      break;
    case 1:
      uv.assign(2 * vertices, 0.5f);
      label += " TEXCOORD_1 collapsed to a point";
      break;
    case 2:
      for (size_t v = 0; v < vertices; ++v) uv.insert(uv.end(), {-5.0f + float(v), 1e30f});
      label += " TEXCOORD_1 outside [0, 1]";
      break;
    default:
      count = random.below(2) ? vertices + 1 : 1;
      uv.assign(2 * count, 0.25f);
      label += " TEXCOORD_1 of " + std::to_string(count) + " for " + std::to_string(vertices) +
               " positions";
      break;
  }
  primitive["attributes"]["TEXCOORD_1"] = add_floats(gltf, uv, "VEC2");
}

// Tangents no frame can be built from.
void hostile_tangents(json& gltf, json& primitive, size_t vertices, Random& random,
                      std::string& label) {
  std::vector<float> tangents;
  std::string type = "VEC4";
  const std::optional<Floats> normals =
      primitive["attributes"].contains("NORMAL")
          ? read_floats(gltf, primitive["attributes"]["NORMAL"].get<int>())
          : std::nullopt;
  switch (random.below(5)) {
    case 0:
      tangents.assign(4 * vertices, 0.0f);
      label += " TANGENT zero";
      break;
    case 1:
      for (size_t v = 0; v < vertices; ++v) tangents.insert(tangents.end(), {1, 0, 0, 0});
      label += " TANGENT with w = 0";
      break;
    case 2:
      for (size_t v = 0; v < vertices; ++v) {
        const bool has_normal = normals && normals->components == 3 &&
                                3 * v + 2 < normals->values.size();
        for (int c = 0; c < 3; ++c)
          tangents.push_back(has_normal ? normals->values[3 * v + size_t(c)] : float(c == 1));
        tangents.push_back(1.0f);
      }
      label += " TANGENT along the normal";
      break;
    case 3:
      tangents.assign(4 * vertices, std::numeric_limits<float>::quiet_NaN());
      label += " TANGENT NaN";
      break;
    default:
      tangents.assign(3 * vertices, 1.0f);
      type = "VEC3";
      label += " TANGENT as VEC3";
      break;
  }
  primitive["attributes"]["TANGENT"] = add_floats(gltf, tangents, type);
}

void hostile_normal_texture(json& gltf, json& primitive, Random& random, std::string& label) {
  if (!primitive.contains("material")) {
    gltf["materials"].push_back(json::object());
    primitive["material"] = gltf["materials"].size() - 1;
  }
  json& material = gltf["materials"][primitive["material"].get<size_t>()];
  json texture = material.value("normalTexture", json{{"index", 0}});
  switch (random.below(3)) {
    case 0:
      texture["index"] = 99;
      label += " normalTexture of a texture that is not there";
      break;
    case 1:
      texture["texCoord"] = 1;
      label += " normalTexture on TEXCOORD_1";
      break;
    default:
      texture["scale"] = random.below(2) ? 3e38 : -1e30;
      label += " normalTexture scale " + texture["scale"].dump();
      break;
  }
  material["normalTexture"] = texture;
}

// An attribute whose accessor or buffer view lies about its data.
void lying_attribute(json& gltf, json& primitive, Random& random, std::string& label) {
  std::vector<std::string> names;
  for (auto item = primitive["attributes"].begin(); item != primitive["attributes"].end(); ++item)
    names.push_back(item.key());
  if (names.empty()) return;
  const std::string name = random.pick(names);
  const int index = primitive["attributes"][name].get<int>();
  json& accessor = gltf["accessors"][size_t(index)];
  const std::string type = accessor.value("type", "");
  label.append(" ").append(name);
  switch (random.below(3)) {
    case 0: {
      std::optional<Floats> floats = read_floats(gltf, index);
      if (!floats || floats->values.empty()) break;
      static const float kBad[] = {std::numeric_limits<float>::quiet_NaN(),
                                   std::numeric_limits<float>::infinity(), -3e38f};
      for (size_t i = 0; i < 1 + random.below(4); ++i)
        floats->values[random.below(floats->values.size())] = kBad[random.below(3)];
      primitive["attributes"][name] = add_floats(gltf, floats->values, type);  // `accessor` moved
      label += " with NaN or infinite values";
      return;
    }
    case 1: {
      static const std::vector<long long> kCounts = {0, 1, 268435456, 4294967295LL};
      const long long count =
          random.below(2) ? 2 * accessor.value("count", 0LL) : random.pick(kCounts);
      accessor["count"] = count;
      label += " count " + std::to_string(count);
      return;
    }
    default:
      break;
  }
  if (!accessor.contains("bufferView")) return;
  static const std::vector<int> kStrides = {4, 13, 252, 0};
  const int stride = random.pick(kStrides);
  gltf["bufferViews"][accessor["bufferView"].get<size_t>()]["byteStride"] = stride;
  label += " byteStride " + std::to_string(stride);
}

// Whether every index the edits follow (the primitive's attributes and material, accessors'
// buffer views, views' buffers) names an item that exists: the edits assume a glTF that
// loads, and leave any other as it is.
bool indices_hold(const json& gltf) {
  const auto holds = [&](const json& index, const char* array) {
    return index.is_number_unsigned() && gltf.contains(array) && gltf[array].is_array() &&
           index.get<size_t>() < gltf[array].size();
  };
  if (!gltf.is_object() || !gltf.contains("meshes") || !gltf["meshes"].is_array() ||
      gltf["meshes"].empty())
    return false;
  const json& primitives = gltf["meshes"][0].value("primitives", json::array());
  if (!primitives.is_array() || primitives.empty() || !primitives[0].contains("attributes") ||
      !primitives[0]["attributes"].is_object() || !primitives[0]["attributes"].contains("POSITION"))
    return false;
  if (primitives[0].contains("material") && !holds(primitives[0]["material"], "materials"))
    return false;
  for (const json& attribute : primitives[0]["attributes"])
    if (!holds(attribute, "accessors")) return false;
  for (const json& accessor : gltf["accessors"])
    if (!accessor.is_object() || (accessor.contains("bufferView") &&
                                  !holds(accessor["bufferView"], "bufferViews")))
      return false;
  for (const json& view : gltf.value("bufferViews", json::array()))
    if (!view.is_object() || !holds(view.value("buffer", json(0u)), "buffers")) return false;
  return true;
}

}  // namespace

std::string edit_gltf(const std::string& text, Random& random, std::string& label) {
  json gltf = json::parse(text, nullptr, false);
  if (!indices_hold(gltf)) return text;
  try {
    json& primitive = gltf["meshes"][0]["primitives"][0];
    const size_t vertices =
        gltf["accessors"][primitive["attributes"]["POSITION"].get<size_t>()].value("count", 3u);
    for (const char* key : {"buffers", "bufferViews", "materials"})
      if (!gltf.contains(key)) gltf[key] = json::array();
    switch (random.below(4)) {
      case 0: hostile_second_uv(gltf, primitive, vertices, random, label); break;
      case 1: hostile_tangents(gltf, primitive, vertices, random, label); break;
      case 2: hostile_normal_texture(gltf, primitive, random, label); break;
      default: lying_attribute(gltf, primitive, random, label); break;
    }
  } catch (const json::exception&) {
    return text;  // a value of an unexpected type the checks above let through
  }
  return gltf.dump();
}

}  // namespace mapray::fuzz
