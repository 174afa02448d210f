// Built-in tessellated shapes, in object space, with uvs. They are flat-faced, so they carry no
// vertex normals: the geometric normal is the shading normal, and nothing is stored twice.
#pragma once

#include <glm/glm.hpp>

#include "renderer/core/mesh.h"

namespace mapray {

// A quad in the xz plane centred at the origin, normal +y, uv (0,0) at (-x, -z), split into
// subdivisions x subdivisions quads (2 triangles each).
TriangleMesh make_plane(glm::vec2 size, int subdivisions);

// An axis-aligned box centred at the origin, wound outwards; every face is a plane mesh
// with its own uv square.
TriangleMesh make_box(glm::vec3 size, int subdivisions);

}  // namespace mapray
