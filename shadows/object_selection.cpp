#include "shadows/object_selection.h"

#include "shadows/shadow_technique.h"

namespace mapray {

std::vector<bool> select_objects(const std::vector<std::shared_ptr<const Shape>>& shapes,
                                 const std::vector<std::string>& names, const char* role) {
  std::vector<bool> selected(shapes.size(), false);
  for (const std::string& name : names) {
    bool found = false;
    for (size_t id = 0; id < shapes.size(); ++id) {
      if (!shapes[id] || shapes[id]->object() != name) continue;
      selected[id] = true;
      found = true;
    }
    if (!found) throw ShadowSetupError(std::string(role) + " '" + name + "' is not an object");
  }
  return selected;
}

std::vector<bool> select_occluders(const std::vector<std::shared_ptr<const Shape>>& shapes,
                                   const std::vector<std::string>& names,
                                   const std::vector<bool>& receivers) {
  if (!names.empty()) return select_objects(shapes, names, "occluder");
  std::vector<bool> occluders(shapes.size());
  for (size_t id = 0; id < shapes.size(); ++id) occluders[id] = !receivers[id];
  return occluders;
}

TriangleMesh selected_triangles(const std::vector<std::shared_ptr<const Shape>>& shapes,
                                const std::vector<bool>& selected) {
  TriangleMesh out;
  for (size_t id = 0; id < shapes.size(); ++id) {
    if (!selected[id] || !shapes[id]) continue;
    const std::shared_ptr<const TriangleMesh> mesh = shapes[id]->triangles();
    const unsigned base = static_cast<unsigned>(out.positions.size());
    out.positions.insert(out.positions.end(), mesh->positions.begin(), mesh->positions.end());
    for (const glm::uvec3& t : mesh->triangles) out.triangles.push_back(t + base);
  }
  return out;
}

}  // namespace mapray
