// renderer/material/material.cpp — base colour lookup.
#include "renderer/material/material.h"

namespace md3r {

vec4 Material::base_color(vec2 st, vec2 dst_dx, vec2 dst_dy) const {
    vec4 c(1.0f);
    if (base) c = base->sample(st, dst_dx, dst_dy);
    return vec4(vec3(c) * base_factor, c.a);
}

}  // namespace md3r
