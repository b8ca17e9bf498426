// loaders/gltf/gltf_transform.cpp — node matrices and baking (see gltf_transform.h).
#include "loaders/gltf/gltf_transform.h"

#include <cmath>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace md3r {

glm::dmat4 gltf_node_local_matrix(const std::vector<double>& matrix, const std::vector<double>& translation,
                                  const std::vector<double>& rotation, const std::vector<double>& scale) {
    if (matrix.size() == 16) {
        glm::dmat4 m(1.0);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m[c][r] = matrix[size_t(c * 4 + r)];
        return m;
    }
    glm::dmat4 t(1.0), r(1.0), s(1.0);
    if (translation.size() == 3) t = glm::translate(glm::dmat4(1.0), {translation[0], translation[1], translation[2]});
    if (rotation.size() == 4) {
        glm::dquat q(rotation[3], rotation[0], rotation[1], rotation[2]);  // (w, x, y, z)
        double len = glm::length(q);
        if (len > 1e-12 && std::isfinite(len)) r = glm::mat4_cast(q / len);
    }
    if (scale.size() == 3) s = glm::scale(glm::dmat4(1.0), {scale[0], scale[1], scale[2]});
    return t * r * s;
}

void bake_transform(GltfPrimitive& prim, const glm::dmat4& world) {
    for (glm::vec3& p : prim.positions) p = glm::vec3(world * glm::dvec4(glm::dvec3(p), 1.0));

    const glm::dmat3 linear(world);
    const double det = glm::determinant(linear);
    if (!prim.normals.empty()) {
        if (!std::isfinite(det) || std::abs(det) < 1e-30) {
            prim.normals.clear();
        } else {
            const glm::dmat3 nm = glm::transpose(glm::inverse(linear));
            for (glm::vec3& n : prim.normals) {
                glm::dvec3 v = nm * glm::dvec3(n);
                double len = glm::length(v);
                n = len > 0 ? glm::vec3(v / len) : glm::vec3(0.0f);
            }
        }
    }
    if (det < 0)
        for (size_t t = 0; t + 2 < prim.indices.size(); t += 3) std::swap(prim.indices[t + 1], prim.indices[t + 2]);
}

}  // namespace md3r
