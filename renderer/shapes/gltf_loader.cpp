// glTF 2.0 loading through tinygltf (parsing, base64/GLB containers, PNG/JPEG decoding), with
// every index and byte range checked here: tinygltf validates the JSON, not whether accessors
// stay inside their buffers, and a malformed file must end in a SceneError, not a crash.
#include "renderer/shapes/gltf_loader.h"
#include "renderer/core/warnings.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
// The Debian package ships tinygltf as a shared library built with its defaults (stb_image
// and file-system callbacks on), which is what the header assumes without any defines; only the
// library itself defines TINYGLTF_IMPLEMENTATION.
#include <tiny_gltf.h>

#include "renderer/core/encoded_image_size.h"
#include "renderer/core/image.h"
#include "renderer/core/input_file.h"
#include "renderer/core/text.h"
#include "textures/image_texture.h"

namespace mapray {

namespace {

// More elements than this in one accessor is taken as a corrupt count rather than allocated.
constexpr size_t kMaxAccessorCount = size_t(1) << 28;

// A file's images together may hold this many pixels (one 16384 x 16384 image); one claiming
// more is not decoded.
constexpr uint64_t kMaxImagePixels = uint64_t(1) << 28;

// Vertices, and triangles, that a file's nodes may instance in all: 2^26, about 10 GiB of
// mesh and BVH at the memory budget's 160 bytes per triangle.
constexpr uint64_t kMaxInstancedElements = uint64_t(1) << 26;

// A glTF file and the buffers and images it names may hold this many bytes in all.
constexpr uint64_t kMaxFileBytes = uint64_t(4) << 30;

int component_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    case TINYGLTF_TYPE_MAT2:
      return 4;
    case TINYGLTF_TYPE_MAT3:
      return 9;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

const char* accessor_type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    default:
      return "a matrix or unknown type";
  }
}

const char* mode_name(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS:
      return "POINTS";
    case TINYGLTF_MODE_LINE:
      return "LINES";
    case TINYGLTF_MODE_LINE_LOOP:
      return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP:
      return "LINE_STRIP";
    case TINYGLTF_MODE_TRIANGLE_STRIP:
      return "TRIANGLE_STRIP";
    case TINYGLTF_MODE_TRIANGLE_FAN:
      return "TRIANGLE_FAN";
    default:
      return "unknown";
  }
}

// A bounds-checked window onto an accessor's elements.
struct ElementView {
  const unsigned char* data = nullptr;  // null: the accessor has no buffer view (all zeros)
  size_t count = 0;
  size_t stride = 0;
  int component_type = 0;
  int components = 0;
  bool normalized = false;

  const unsigned char* element(size_t i) const { return data + i * stride; }
};

template <typename T>
T load_unaligned(const unsigned char* p) {
  T value;
  std::memcpy(&value, p, sizeof(T));
  return value;
}

class GltfLoader {
 public:
  GltfLoader(const std::string& path, const FileLoc& loc, GltfMaterials materials,
             TextureFilter filter)
      : path_(path), loc_(loc), materials_(materials), filter_(filter) {}

  std::vector<GltfPrimitive> load() {
    read_model();
    for (const std::string& ext : model_.extensionsRequired) {
      fail("requires the extension " + ext + ", which is not supported");
    }
    visited_.assign(model_.nodes.size(), false);
    for (const auto& [node, object_from_parent] : root_nodes()) visit(node, object_from_parent);
    if (model_.nodes.empty() && model_.scenes.empty()) {
      // No node hierarchy at all: every mesh sits at the root.
      for (size_t m = 0; m < model_.meshes.size(); ++m) add_mesh(int(m), glm::mat4(1.0f));
    }
    if (primitives_.empty()) fail("contains no triangles (expected at least one mesh primitive)");
    return std::move(primitives_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw SceneError(loc_, path_ + ": " + what);
  }

  void read_model() {
    std::ifstream file(path_, std::ios::binary);
    if (!file) fail("cannot open the file");
    char magic[4] = {};
    file.read(magic, 4);
    // GLB files start with the magic "glTF"; anything else is parsed as JSON (.gltf).
    const bool binary = file.gcount() == 4 && std::memcmp(magic, "glTF", 4) == 0;
    file.close();

    tinygltf::TinyGLTF parser;
    // The file and every buffer or image it names are read through these: regular files only.
    tinygltf::FsCallbacks callbacks{};
    callbacks.FileExists = &file_exists;
    callbacks.ExpandFilePath = &tinygltf::ExpandFilePath;
    callbacks.ReadWholeFile = &read_whole_file;
    callbacks.WriteWholeFile = &tinygltf::WriteWholeFile;
    callbacks.user_data = &totals_;
    parser.SetFsCallbacks(callbacks);
    // Images nobody will look at are not decoded.
    parser.SetImageLoader(materials_ == GltfMaterials::kSkip ? &skip_image : &decode_image,
                          &totals_);
    std::string err, warn;
    bool ok = false;
    try {
      ok = binary ? parser.LoadBinaryFromFile(&model_, &err, &warn, path_)
                  : parser.LoadASCIIFromFile(&model_, &err, &warn, path_);
    } catch (const std::exception& e) {
      // The JSON parser may throw on some malformed input; keep it a scene error.
      err = e.what();
      ok = false;
    }
    if (!ok) {
      fail(err.empty() ? std::string("not a valid glTF 2.0 file")
                       : "not a valid glTF 2.0 file: " + one_line(err));
    }
  }

  // (node, object_from_parent) pairs to start the traversal from.
  std::vector<std::pair<int, glm::mat4>> root_nodes() const {
    std::vector<std::pair<int, glm::mat4>> roots;
    if (!model_.scenes.empty()) {
      const int scene = model_.defaultScene >= 0 ? model_.defaultScene : 0;
      if (scene >= int(model_.scenes.size())) {
        fail("default scene " + std::to_string(scene) + " does not exist");
      }
      for (int node : model_.scenes[scene].nodes) roots.emplace_back(node, glm::mat4(1.0f));
      return roots;
    }
    // No scene: every node that is nobody's child is a root.
    std::vector<bool> is_child(model_.nodes.size(), false);
    for (const tinygltf::Node& node : model_.nodes) {
      for (int child : node.children) {
        if (child >= 0 && child < int(model_.nodes.size())) is_child[child] = true;
      }
    }
    for (size_t n = 0; n < model_.nodes.size(); ++n) {
      if (!is_child[n]) roots.emplace_back(int(n), glm::mat4(1.0f));
    }
    return roots;
  }

  glm::mat4 parent_from_node(const tinygltf::Node& node, int index) const {
    const std::string what = "node " + std::to_string(index);
    auto check_finite = [&](const std::vector<double>& values, const char* field) {
      for (double v : values) {
        if (!std::isfinite(v)) fail(what + ": " + field + " has a non-finite value");
      }
    };
    if (!node.matrix.empty()) {
      if (node.matrix.size() != 16) fail(what + ": matrix must have 16 numbers");
      check_finite(node.matrix, "matrix");
      glm::mat4 m;
      for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) m[c][r] = float(node.matrix[size_t(c) * 4 + r]);  // columns
      }
      return m;
    }
    glm::mat4 t(1.0f), r(1.0f), s(1.0f);
    if (!node.translation.empty()) {
      if (node.translation.size() != 3) fail(what + ": translation must have 3 numbers");
      check_finite(node.translation, "translation");
      t = glm::translate(glm::mat4(1.0f),
                         glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
    }
    if (!node.rotation.empty()) {
      if (node.rotation.size() != 4) fail(what + ": rotation must have 4 numbers (x, y, z, w)");
      check_finite(node.rotation, "rotation");
      // glTF stores x, y, z, w; glm::quat's constructor takes w first.
      glm::quat q(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]),
                  float(node.rotation[2]));
      if (glm::length(q) <= 0.0f) fail(what + ": rotation is a zero quaternion");
      // Exporters round unit quaternions; renormalising keeps the rotation rigid.
      r = glm::mat4_cast(glm::normalize(q));
    }
    if (!node.scale.empty()) {
      if (node.scale.size() != 3) fail(what + ": scale must have 3 numbers");
      check_finite(node.scale, "scale");
      s = glm::scale(glm::mat4(1.0f), glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
    }
    return t * r * s;  // glTF: scale first, then rotate, then translate
  }

  // Iterative depth-first walk, so a deep (or malicious) hierarchy cannot overflow the stack.
  void visit(int root, const glm::mat4& object_from_parent) {
    std::vector<std::pair<int, glm::mat4>> stack{{root, object_from_parent}};
    while (!stack.empty()) {
      auto [index, object_from_parent_of_node] = stack.back();
      stack.pop_back();
      if (index < 0 || index >= int(model_.nodes.size())) {
        fail("node index " + std::to_string(index) + " does not exist");
      }
      // A node reached twice means a cycle or a shared child: not a tree, as glTF requires.
      if (visited_[index]) {
        fail("node " + std::to_string(index) +
             " is reached twice (the node hierarchy must be a tree)");
      }
      visited_[index] = true;
      const tinygltf::Node& node = model_.nodes[index];
      const glm::mat4 object_from_node = object_from_parent_of_node * parent_from_node(node, index);
      if (node.mesh >= 0) add_mesh(node.mesh, object_from_node);
      for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) {
        stack.emplace_back(*it, object_from_node);
      }
    }
  }

  ElementView view_accessor(int accessor_index, const std::string& what, int expected_type) const {
    if (accessor_index < 0 || accessor_index >= int(model_.accessors.size())) {
      fail(what + ": accessor " + std::to_string(accessor_index) + " does not exist");
    }
    const tinygltf::Accessor& accessor = model_.accessors[accessor_index];
    const std::string name = what + " (accessor " + std::to_string(accessor_index) + ")";
    if (accessor.sparse.isSparse) fail(name + ": sparse accessors are not supported");
    if (accessor.type != expected_type) {
      fail(name + ": type is " + accessor_type_name(accessor.type) + ", expected " +
           accessor_type_name(expected_type));
    }
    const int size = component_size(accessor.componentType);
    if (size == 0) {
      fail(name + ": unknown component type " + std::to_string(accessor.componentType));
    }
    if (accessor.count == 0) fail(name + ": count is 0 (glTF requires at least 1)");
    if (accessor.count > kMaxAccessorCount) {
      fail(name + ": count " + std::to_string(accessor.count) + " is implausibly large");
    }
    ElementView view;
    view.count = accessor.count;
    view.component_type = accessor.componentType;
    view.components = component_count(accessor.type);
    view.normalized = accessor.normalized;
    const size_t element_bytes = size_t(size) * size_t(view.components);
    view.stride = element_bytes;
    if (accessor.bufferView < 0) return view;  // glTF: no buffer view means zeros

    if (accessor.bufferView >= int(model_.bufferViews.size())) {
      fail(name + ": buffer view " + std::to_string(accessor.bufferView) + " does not exist");
    }
    const tinygltf::BufferView& buffer_view = model_.bufferViews[accessor.bufferView];
    const std::string view_name = "buffer view " + std::to_string(accessor.bufferView);
    if (buffer_view.buffer < 0 || buffer_view.buffer >= int(model_.buffers.size())) {
      fail(view_name + ": buffer " + std::to_string(buffer_view.buffer) + " does not exist");
    }
    const tinygltf::Buffer& buffer = model_.buffers[buffer_view.buffer];
    if (buffer_view.byteOffset > buffer.data.size() ||
        buffer_view.byteLength > buffer.data.size() - buffer_view.byteOffset) {
      fail(view_name + ": bytes " + std::to_string(buffer_view.byteOffset) + ".." +
           std::to_string(buffer_view.byteOffset + buffer_view.byteLength) +
           " lie outside its buffer of " + std::to_string(buffer.data.size()) + " bytes");
    }
    if (buffer_view.byteStride != 0) {
      if (buffer_view.byteStride < element_bytes) {
        fail(view_name + ": byteStride " + std::to_string(buffer_view.byteStride) +
             " is smaller than the " + std::to_string(element_bytes) + "-byte elements of " + name);
      }
      view.stride = buffer_view.byteStride;
    }
    if (view.count > 0) {
      // Last element must end inside the view: offset + (count - 1) * stride + element <= length,
      // written so that no term can overflow.
      const size_t length = buffer_view.byteLength;
      if (accessor.byteOffset > length || element_bytes > length - accessor.byteOffset ||
          (view.count - 1) > (length - accessor.byteOffset - element_bytes) / view.stride) {
        fail(name + ": " + std::to_string(view.count) + " elements read past the end of " +
             view_name + " (" + std::to_string(length) + " bytes)");
      }
    }
    view.data = buffer.data.data() + buffer_view.byteOffset + accessor.byteOffset;
    return view;
  }

  // Float components; integer components only when normalized (as glTF allows for TEXCOORD).
  std::vector<float> read_floats(const ElementView& view, const std::string& what,
                                 bool allow_normalized) const {
    const bool is_float = view.component_type == TINYGLTF_COMPONENT_TYPE_FLOAT;
    const bool is_unorm =
        view.normalized && (view.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                            view.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    if (!is_float && !(allow_normalized && is_unorm)) {
      fail(what + ": component type " + std::to_string(view.component_type) +
           (allow_normalized
                ? " is not supported (expected FLOAT or normalized UNSIGNED_BYTE/SHORT)"
                : " is not supported (expected FLOAT)"));
    }
    std::vector<float> values(view.count * size_t(view.components), 0.0f);
    if (view.data == nullptr) return values;
    for (size_t i = 0; i < view.count; ++i) {
      const unsigned char* e = view.element(i);
      for (int c = 0; c < view.components; ++c) {
        float v = 0.0f;
        switch (view.component_type) {
          case TINYGLTF_COMPONENT_TYPE_FLOAT:
            v = load_unaligned<float>(e + 4 * c);
            break;
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            v = float(e[c]) / 255.0f;
            break;
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            v = float(load_unaligned<uint16_t>(e + 2 * c)) / 65535.0f;
            break;
        }
        if (!std::isfinite(v)) {
          fail(what + ": element " + std::to_string(i) + " has a non-finite value");
        }
        values[i * view.components + c] = v;
      }
    }
    return values;
  }

  std::vector<uint32_t> read_indices(const ElementView& view, const std::string& what) const {
    std::vector<uint32_t> indices(view.count, 0);
    if (view.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        view.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        view.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
      fail(what + ": component type " + std::to_string(view.component_type) +
           " is not an index type (expected UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT)");
    }
    if (view.data == nullptr) return indices;
    for (size_t i = 0; i < view.count; ++i) {
      const unsigned char* e = view.element(i);
      switch (view.component_type) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
          indices[i] = e[0];
          break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
          indices[i] = load_unaligned<uint16_t>(e);
          break;
        default:
          indices[i] = load_unaligned<uint32_t>(e);
          break;
      }
    }
    return indices;
  }

  void add_mesh(int mesh_index, const glm::mat4& object_from_node) {
    if (mesh_index >= int(model_.meshes.size())) {
      fail("mesh " + std::to_string(mesh_index) + " does not exist");
    }
    const tinygltf::Mesh& mesh = model_.meshes[mesh_index];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const std::string what =
          "mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(p);
      GltfPrimitive primitive = read_primitive(mesh.primitives[p], what);
      if (primitive.mesh.triangles.empty()) continue;
      primitive.mesh.transform(object_from_node);
      primitives_.push_back(std::move(primitive));
    }
  }

  GltfPrimitive read_primitive(const tinygltf::Primitive& source, const std::string& what) {
    // tinygltf leaves -1 when "mode" is absent; glTF's default is TRIANGLES.
    if (source.mode != -1 && source.mode != TINYGLTF_MODE_TRIANGLES) {
      fail(what + ": mode " + mode_name(source.mode) + " is not supported (expected TRIANGLES)");
    }
    GltfPrimitive primitive;
    TriangleMesh& mesh = primitive.mesh;

    const auto position = source.attributes.find("POSITION");
    if (position == source.attributes.end()) fail(what + ": has no POSITION attribute");
    const ElementView positions =
        view_accessor(position->second, what + " POSITION", TINYGLTF_TYPE_VEC3);
    // Without a buffer view an accessor is all zeros (sparse ones are refused): the file holds
    // none of the vertices it counts, so nothing is allocated for them.
    if (positions.data == nullptr && positions.count > 0) {
      fail(what + " POSITION has no buffer view: its " + std::to_string(positions.count) +
           " vertices would all be at the origin");
    }
    hold(totals_.vertices, positions.count, "vertices");
    const std::vector<float> xyz = read_floats(positions, what + " POSITION", false);
    if (positions.count > std::numeric_limits<uint32_t>::max()) {
      fail(what + ": too many vertices");
    }
    const size_t vertex_count = positions.count;
    mesh.positions.resize(vertex_count);
    std::memcpy(mesh.positions.data(), xyz.data(), xyz.size() * sizeof(float));

    read_vertex_attribute(source, "NORMAL", TINYGLTF_TYPE_VEC3, false, what, vertex_count,
                          mesh.normals);
    read_vertex_attribute(source, "TEXCOORD_0", TINYGLTF_TYPE_VEC2, true, what, vertex_count,
                          mesh.uvs);
    read_vertex_attribute(source, "TANGENT", TINYGLTF_TYPE_VEC4, false, what, vertex_count,
                          mesh.tangents);
    read_vertex_attribute(source, "TEXCOORD_1", TINYGLTF_TYPE_VEC2, true, what, vertex_count,
                          mesh.lightmap_uvs);

    std::vector<uint32_t> indices;
    if (source.indices >= 0) {
      const ElementView view =
          view_accessor(source.indices, what + " indices", TINYGLTF_TYPE_SCALAR);
      if (view.data == nullptr && view.count > 0) {
        fail(what + " indices have no buffer view: all " + std::to_string(view.count) +
             " would be 0, every triangle degenerate");
      }
      hold(totals_.triangles, view.count / 3, "triangles");
      indices = read_indices(view, what + " indices");
      for (size_t i = 0; i < indices.size(); ++i) {
        if (indices[i] >= vertex_count) {
          fail(what + ": index " + std::to_string(indices[i]) + " at position " +
               std::to_string(i) + " is out of range (" + std::to_string(vertex_count) +
               " vertices)");
        }
      }
    } else {
      hold(totals_.triangles, vertex_count / 3, "triangles");
      indices.resize(vertex_count);
      for (size_t i = 0; i < vertex_count; ++i) indices[i] = uint32_t(i);
    }
    if (indices.size() % 3 != 0) {
      fail(what + ": " + std::to_string(indices.size()) +
           " vertex indices do not form whole triangles (expected a multiple of 3)");
    }
    mesh.triangles.resize(indices.size() / 3);
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      mesh.triangles[t] = glm::uvec3(indices[3 * t], indices[3 * t + 1], indices[3 * t + 2]);
    }

    if (materials_ == GltfMaterials::kLoad) read_material(source.material, what, primitive);
    return primitive;
  }

  // An optional per-vertex attribute (NORMAL, TEXCOORD_0, TANGENT) into `out`, one element
  // per vertex; left empty when the primitive has none.
  template <typename Vec>
  void read_vertex_attribute(const tinygltf::Primitive& source, const std::string& name, int type,
                             bool allow_normalized, const std::string& what, size_t vertex_count,
                             std::vector<Vec>& out) const {
    const auto found = source.attributes.find(name);
    if (found == source.attributes.end()) return;
    const ElementView view = view_accessor(found->second, what + " " + name, type);
    if (view.count != vertex_count) {
      fail(what + ": " + name + " has " + std::to_string(view.count) + " elements, POSITION has " +
           std::to_string(vertex_count));
    }
    const std::vector<float> values = read_floats(view, what + " " + name, allow_normalized);
    out.resize(vertex_count);
    std::memcpy(out.data(), values.data(), values.size() * sizeof(float));
  }

  void read_material(int material_index, const std::string& what, GltfPrimitive& primitive) {
    if (material_index < 0) return;  // glTF's default material: white, untextured
    if (material_index >= int(model_.materials.size())) {
      fail(what + ": material " + std::to_string(material_index) + " does not exist");
    }
    const tinygltf::Material& material = model_.materials[material_index];
    const std::string name = "material " + std::to_string(material_index);
    const tinygltf::PbrMetallicRoughness& pbr = material.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() != 4) fail(name + ": baseColorFactor must have 4 numbers");
    for (int c = 0; c < 3; ++c) {
      const double v = pbr.baseColorFactor[c];
      if (!std::isfinite(v) || v < 0.0 || v > 1.0)
        fail(name + ": baseColorFactor must hold numbers in 0..1");
      primitive.material.base_color_factor[c] = float(v);
    }
    read_normal_texture(material.normalTexture, name, primitive);
    const tinygltf::TextureInfo& info = pbr.baseColorTexture;
    if (info.index < 0) return;
    if (info.texCoord != 0) {
      fail(name + ": baseColorTexture uses TEXCOORD_" + std::to_string(info.texCoord) +
           " (only TEXCOORD_0 is supported)");
    }
    primitive.material.base_color_texture = texture(info.index, Encoding::kSrgb);
  }

  // A normal map needs the mesh's uv and normals, and a tangent frame: the file's TANGENT, or
  // one generated from the uv.
  void read_normal_texture(const tinygltf::NormalTextureInfo& info, const std::string& name,
                           GltfPrimitive& primitive) {
    if (info.index < 0) return;
    if (info.texCoord != 0) {
      fail(name + ": normalTexture uses TEXCOORD_" + std::to_string(info.texCoord) +
           " (only TEXCOORD_0 is supported)");
    }
    if (!std::isfinite(info.scale) || std::abs(info.scale) > 1e6)
      fail(name + ": normalTexture.scale must be a finite number");
    TriangleMesh& mesh = primitive.mesh;
    if (mesh.uvs.empty() || mesh.normals.empty()) {
      report_warning(path_ + ": " + name + ": its normalTexture is not applied to a primitive " +
                     "without " + (mesh.uvs.empty() ? "TEXCOORD_0" : "NORMAL") +
                     " (a normal map needs both)");
      return;
    }
    if (mesh.tangents.empty()) generate_tangents(mesh);
    primitive.material.normal_texture = texture(info.index, Encoding::kLinear);
    primitive.material.normal_scale = float(info.scale);
  }

  WrapMode wrap_mode(int sampler_index, const std::string& name) const {
    if (sampler_index < 0) return WrapMode::kRepeat;
    if (sampler_index >= int(model_.samplers.size())) {
      fail(name + ": sampler " + std::to_string(sampler_index) + " does not exist");
    }
    const tinygltf::Sampler& sampler = model_.samplers[sampler_index];
    // WrapMode is one mode for both axes; a sampler mixing modes falls back to repeat.
    if (sampler.wrapS != sampler.wrapT) return WrapMode::kRepeat;
    switch (sampler.wrapS) {
      case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
        return WrapMode::kClamp;
      case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
        return WrapMode::kMirror;
      default:
        return WrapMode::kRepeat;
    }
  }

  // How a texture's 8- or 16-bit samples encode their values: colours are sRGB, normal maps
  // linear.
  enum class Encoding { kSrgb, kLinear };

  std::shared_ptr<Texture> texture(int texture_index, Encoding encoding) {
    const auto key = std::make_pair(texture_index, encoding);
    if (const auto cached = textures_.find(key); cached != textures_.end()) {
      return cached->second;
    }
    if (texture_index >= int(model_.textures.size())) {
      fail("texture " + std::to_string(texture_index) + " does not exist");
    }
    const tinygltf::Texture& source = model_.textures[texture_index];
    const std::string name = "texture " + std::to_string(texture_index);
    if (source.source < 0 || source.source >= int(model_.images.size())) {
      fail(name + ": image " + std::to_string(source.source) + " does not exist");
    }
    const tinygltf::Image& image = model_.images[source.source];
    const std::string image_name = "image " + std::to_string(source.source);
    if (image.image.empty() || image.width <= 0 || image.height <= 0) {
      fail(image_name + " could not be decoded (expected PNG or JPEG data)");
    }
    if ((image.bits != 8 && image.bits != 16) || image.component < 1 || image.component > 4) {
      fail(image_name + ": " + std::to_string(image.component) + " channels of " +
           std::to_string(image.bits) + " bits are not supported");
    }
    const size_t bytes_per_sample = size_t(image.bits / 8);
    const size_t samples = size_t(image.width) * size_t(image.height) * size_t(image.component);
    if (image.image.size() != samples * bytes_per_sample) {
      fail(image_name + ": decoded size does not match " + std::to_string(image.width) + "x" +
           std::to_string(image.height));
    }
    static const std::vector<std::string> kNames[4] = {
        {"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
    Image linear(image.width, image.height, kNames[image.component - 1]);
    // Alpha (the last channel of 2- and 4-channel images) is coverage, not colour: no decode.
    const int colour_channels =
        (image.component == 2 || image.component == 4) ? image.component - 1 : image.component;
    const float max_value = image.bits == 8 ? 255.0f : 65535.0f;
    std::vector<float>& out = linear.data();
    for (size_t i = 0; i < samples; ++i) {
      const float stored =
          (image.bits == 8 ? float(image.image[i])
                           : float(load_unaligned<uint16_t>(&image.image[2 * i]))) /
          max_value;
      const bool colour = int(i % size_t(image.component)) < colour_channels;
      out[i] = colour && encoding == Encoding::kSrgb ? srgb_to_linear(stored) : stored;
    }
    ImageSampling sampling;
    sampling.filter = filter_;
    sampling.wrap = wrap_mode(source.sampler, name);
    auto result = std::make_shared<ImageTexture>(linear, sampling);
    textures_.emplace(key, result);
    return result;
  }

  // Without opening it (a FIFO would block): whether it is readable is read_whole_file's to say.
  static bool file_exists(const std::string& path, void*) {
    std::error_code error;
    return std::filesystem::exists(path, error);
  }

  static bool read_whole_file(std::vector<unsigned char>* out, std::string* err,
                              const std::string& path, void* user_data) {
    ReadTotals& totals = *static_cast<ReadTotals*>(user_data);
    try {
      *out = read_regular_file(path, kMaxFileBytes - totals.file_bytes);
      totals.file_bytes += out->size();
      return true;
    } catch (const IoError& e) {
      if (err) *err += e.message() + "\n";
      return false;
    }
  }

  // Decodes with tinygltf's own decoder once the header says a PNG or JPEG (the formats glTF
  // allows) of a sane size, the file's images together within kMaxImagePixels.
  static bool decode_image(tinygltf::Image* image, const int index, std::string* err,
                           std::string* warn, int width, int height, const unsigned char* bytes,
                           int size, void* user_data) {
    ReadTotals& totals = *static_cast<ReadTotals*>(user_data);
    const std::string name = "image " + std::to_string(index);
    const auto claimed = encoded_image_size(bytes, size_t(std::max(size, 0)));
    std::string problem;
    if (!claimed) {
      problem = name + " is neither a PNG nor a JPEG";
    } else if (claimed->width <= 0 || claimed->height <= 0 ||
               uint64_t(claimed->width) * uint64_t(claimed->height) >
                   kMaxImagePixels - totals.image_pixels) {
      problem = name + " claims " + std::to_string(claimed->width) + "x" +
                std::to_string(claimed->height) + " pixels; the file's images may hold " +
                std::to_string(kMaxImagePixels) + " in all";
    }
    if (!problem.empty()) {
      if (err) *err += problem + "\n";
      return false;
    }
    totals.image_pixels += uint64_t(claimed->width) * uint64_t(claimed->height);
    return tinygltf::LoadImageData(image, index, err, warn, width, height, bytes, size, nullptr);
  }

  static bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                         const unsigned char*, int, void*) {
    return true;
  }

  // What the file has asked to be held so far, each bounded: bytes read (the file, its buffers
  // and images), decoded image pixels, and vertices and triangles as its nodes instance them
  // (a mesh named by 10^5 nodes is held 10^5 times).
  struct ReadTotals {
    uint64_t file_bytes = 0;
    uint64_t image_pixels = 0;
    uint64_t vertices = 0;
    uint64_t triangles = 0;
  };

  // Adds `count` to `total`, failing when it would pass kMaxInstancedElements.
  void hold(uint64_t& total, uint64_t count, const std::string& what) {
    if (count > kMaxInstancedElements - total) {
      fail("its nodes instance more than " + std::to_string(kMaxInstancedElements) + " " + what +
           " in all");
    }
    total += count;
  }

  ReadTotals totals_;
  std::string path_;
  FileLoc loc_;
  GltfMaterials materials_;
  TextureFilter filter_;
  tinygltf::Model model_;
  std::vector<bool> visited_;
  std::map<std::pair<int, Encoding>, std::shared_ptr<Texture>> textures_;
  std::vector<GltfPrimitive> primitives_;
};

}  // namespace

std::vector<GltfPrimitive> load_gltf(const std::string& path, const FileLoc& file_loc,
                                     GltfMaterials materials, TextureFilter filter) {
  return GltfLoader(path, file_loc, materials, filter).load();
}

}  // namespace mapray
