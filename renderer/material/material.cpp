// renderer/material/material.cpp — base colour lookup (and what its alpha means per kind).
#include "renderer/material/material.h"

namespace md3r {

vec4 Material::base_color(vec2 st, vec2 dst_dx, vec2 dst_dy) const {
    vec4 c(1.0f);
    if (base) c = base->sample(st, dst_dx, dst_dy);
    const bool alpha_means_something = kind == Translucent || (kind == Additive && emission_uses_alpha);
    return vec4(vec3(c) * base_factor, alpha_means_something ? c.a : 1.0f);
}

}  // namespace md3r
