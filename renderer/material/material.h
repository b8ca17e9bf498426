// renderer/material/material.h — the renderer's surface description (one per mesh material index).
//
// Kinds (docs/material.md, "What alpha means"): Opaque (BSDF; texture alpha ignored); Cutout
// (alpha-tested by the mesh's AlphaMask inside the accel, for every ray type alike; the colour
// ignores alpha); Additive (emissive glow = base texture × base_factor × emission_scale, × alpha
// only when the shader blends GL_SRC_ALPHA; never occludes: rays continue through it, picking up
// its emission); Translucent (alpha-blended: a ray passes with probability 1 - alpha, shadow rays
// are attenuated by 1 - alpha); Hidden (never drawn; not even put in the accel).
#pragma once

#include <memory>

#include "loaders/base/math.h"
#include "renderer/core/mesh.h"
#include "renderer/texture/texture.h"

namespace md3r {

struct Material {
    enum Kind { Opaque, Cutout, Additive, Translucent, Hidden };
    Kind kind = Opaque;
    bool two_sided = false;
    std::shared_ptr<const Texture> base;   // linear RGB + straight alpha; null = white
    vec3 base_factor{1.0f};
    float roughness = 0.6f;                // perceptual; GGX alpha = roughness^2
    float specular = 0.04f;                // F0 of the GGX lobe (0 disables the lobe)
    vec3 emission{0.0f};                   // radiance added at the surface (× emission_scale)
    float emission_scale = 1.0f;
    bool unlit = false;                    // base colour is shown as radiance, no lighting
    float alpha_cutoff = 0.5f;             // Cutout threshold on base alpha (glTF MASK; Q3 uses the mask's func)
    bool emission_uses_alpha = false;      // Additive: blendFunc GL_SRC_ALPHA GL_ONE (alpha scales the glow)
    // Shadow catcher (turntable ground): in the beauty the surface itself is transparent and its
    // alpha carries the shadow amount: alpha = 1 - E_occluded / E_unoccluded of the direct light.
    bool shadow_catcher = false;
    // Light group of the light the surface emits (emission, Additive glow, unlit base colour).
    uint8_t light_group = 0;

    // Base colour (straight) at st and the alpha this kind gives meaning to: Translucent's blend
    // alpha, Additive's alpha when emission_uses_alpha, else 1 (derivatives for filtering; zero =
    // point lookup).
    vec4 base_color(vec2 st, vec2 dst_dx = vec2(0.0f), vec2 dst_dy = vec2(0.0f)) const;
    bool emissive() const { return emission.r > 0.0f || emission.g > 0.0f || emission.b > 0.0f; }
    // How rays see a mesh of this material: one-sided unless two_sided, additive glow casts no shadow.
    MeshVisibility visibility() const { return {!two_sided, kind != Additive && kind != Hidden}; }
};

}  // namespace md3r
