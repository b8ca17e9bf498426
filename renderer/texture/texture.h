// renderer/texture/texture.h — in-memory MIP-mapped RGBA textures and filtered lookups.
//
// Built from a linear, straight-alpha ImageRGBA and stored straight: colour and alpha are filtered
// each on its own, as the engine's GL texture units do, so a texel's colour survives alpha 0 (team
// skins have alpha 0 on most texels and are drawn opaque). What alpha means is the material's
// business (renderer/material/material.h).
// Lookups take (s, t) in MD3/Q3 convention (t = 0 at the top, wrap addressing) and the screen-space
// derivatives of (s, t) from ray differentials; zero derivatives give a bilinear lookup of level 0.
#pragma once

#include <memory>
#include <vector>

#include "loaders/base/image_data.h"
#include "loaders/base/math.h"
#include "renderer/core/mesh.h"

namespace md3r {

class Texture {
public:
    static std::shared_ptr<const Texture> create(const ImageRGBA& image);
    // A 1x1 constant texture.
    static std::shared_ptr<const Texture> constant(const vec4& rgba);

    // Trilinear filtered lookup; returns straight linear RGB and alpha in .a.
    vec4 sample(vec2 st, vec2 dst_dx = vec2(0.0f), vec2 dst_dy = vec2(0.0f)) const;
    int width() const;
    int height() const;
    int levels() const;
    bool has_alpha() const;  // any texel with alpha < 1
    vec3 average() const;    // mean colour of level 0 (= the 1x1 level's colour; alpha plays no part)

    // Bilinear lookup of one fractional MIP level (0 = full resolution, clamped to [0, levels-1]),
    // trilinear between floor(lod) and floor(lod)+1; straight alpha. sample() = sample_lod(st, lod(...)).
    vec4 sample_lod(vec2 st, float lod) const;
    // The LOD sample() uses: log2 of the longer st-derivative vector measured in level-0 texels.
    float lod(vec2 dst_dx, vec2 dst_dy) const;
    int level_width(int level) const;
    int level_height(int level) const;

private:
    struct Level {
        int w = 0, h = 0;
        std::vector<float> rgba;  // straight
    };
    std::vector<Level> levels_;
    bool has_alpha_ = false;
    vec4 bilinear(const Level& l, vec2 st) const;
};

// The engine-style alpha test mask of an image (8-bit unassociated alpha of level 0,
// round(alpha * 255), row 0 = top).
AlphaMask make_alpha_mask(const ImageRGBA& image, AlphaMask::Func func);

}  // namespace md3r
