#include "shadows/object_selection.h"

#include "shadows/shadow_technique.h"

namespace mapray {

std::vector<bool> select_objects(const std::vector<SurfaceGeometry>& geometry,
                                 const std::vector<std::string>& names, const char* role) {
  std::vector<bool> selected(geometry.size(), false);
  for (const std::string& name : names) {
    bool found = false;
    for (size_t id = 0; id < geometry.size(); ++id) {
      if (geometry[id].object != name) continue;
      selected[id] = true;
      found = true;
    }
    if (!found) throw ShadowSetupError(std::string(role) + " '" + name + "' is not an object");
  }
  return selected;
}

std::vector<bool> select_occluders(const std::vector<SurfaceGeometry>& geometry,
                                   const std::vector<std::string>& names,
                                   const std::vector<bool>& receivers) {
  if (!names.empty()) return select_objects(geometry, names, "occluder");
  std::vector<bool> occluders(geometry.size());
  for (size_t id = 0; id < geometry.size(); ++id) occluders[id] = !receivers[id];
  return occluders;
}

TriangleMesh selected_triangles(const std::vector<SurfaceGeometry>& geometry,
                                const std::vector<bool>& selected) {
  TriangleMesh out;
  auto append = [&out](const TriangleMesh& mesh) {
    const unsigned base = static_cast<unsigned>(out.positions.size());
    out.positions.insert(out.positions.end(), mesh.positions.begin(), mesh.positions.end());
    for (const glm::uvec3& t : mesh.triangles) out.triangles.push_back(t + base);
  };
  for (size_t id = 0; id < geometry.size(); ++id) {
    if (!selected[id]) continue;
    const SurfaceGeometry& g = geometry[id];
    if (g.kind == SurfaceGeometry::Kind::kSphere) {
      append(shadow_sphere(g.center, g.radius));
    } else if (g.mesh) {
      append(*g.mesh);
    }
  }
  return out;
}

}  // namespace mapray
