// Which of the scene's geometries belong to the objects a technique names (planar and
// projective shadows name their occluders and receivers).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "renderer/core/shape.h"

namespace mapray {

// By Embree geometry ID: true for geometry of an object in `names`. Throws ShadowSetupError
// naming the first object that has no geometry.
std::vector<bool> select_objects(const std::vector<std::shared_ptr<const Shape>>& shapes,
                                 const std::vector<std::string>& names, const char* role);

// Occluders as techniques read them: the named objects, or (no names) everything that is not
// a receiver.
std::vector<bool> select_occluders(const std::vector<std::shared_ptr<const Shape>>& shapes,
                                   const std::vector<std::string>& names,
                                   const std::vector<bool>& receivers);

// The selected shapes' triangles in one world-space mesh (curved surfaces tessellated).
TriangleMesh selected_triangles(const std::vector<std::shared_ptr<const Shape>>& shapes,
                                const std::vector<bool>& selected);

}  // namespace mapray
