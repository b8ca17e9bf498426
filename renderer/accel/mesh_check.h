// renderer/accel/mesh_check.h — checks a TriangleMesh before it is bound to Embree as shared buffers.
#pragma once

#include <string>

#include "renderer/core/mesh.h"

namespace md3r {

// "" if the mesh can be bound safely, otherwise why not (bad index, short array, K out of range,
// alpha mask without UVs, ...). O(triangles).
std::string check_mesh(const TriangleMesh& mesh);

}  // namespace md3r
