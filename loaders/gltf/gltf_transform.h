// loaders/gltf/gltf_transform.h — glTF node transforms and baking them into a primitive.
//
// A node's local matrix is its column-major `matrix`, or T·R·S from translation, rotation
// (unit quaternion x,y,z,w) and scale. Baking applies a node's world matrix to positions, applies
// the inverse transpose to normals (renormalised), and reverses the triangle winding when the
// matrix mirrors (determinant < 0) so counter-clockwise stays the front face.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "loaders/gltf/gltf_mesh.h"

namespace md3r {

// Sizes not 16 / 3 / 4 / 3 mean "absent" (identity part). A zero quaternion counts as identity.
glm::dmat4 gltf_node_local_matrix(const std::vector<double>& matrix, const std::vector<double>& translation,
                                  const std::vector<double>& rotation, const std::vector<double>& scale);

// Transforms `prim` in place by `world`. A singular matrix (no inverse transpose) clears normals,
// letting the caller compute flat normals.
void bake_transform(GltfPrimitive& prim, const glm::dmat4& world);

}  // namespace md3r
