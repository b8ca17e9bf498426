// loaders/base/math.cpp — Quake → world transform and orientation composition.
#include "loaders/base/math.h"

namespace md3r {

mat4 quake_to_world_matrix() {
    mat4 m(0.0f);
    // columns are the images of the Quake basis vectors
    m[0] = vec4(quake_to_world({1, 0, 0}), 0.0f);
    m[1] = vec4(quake_to_world({0, 1, 0}), 0.0f);
    m[2] = vec4(quake_to_world({0, 0, 1}), 0.0f);
    m[3] = vec4(0, 0, 0, 1);
    return m;
}

Orientation Orientation::compose_child(const Orientation& tag) const {
    Orientation out;
    out.origin = apply(tag.origin);
    for (int i = 0; i < 3; ++i) out.axis[i] = apply_dir(tag.axis[i]);
    return out;
}

}  // namespace md3r
