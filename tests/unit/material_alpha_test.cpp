// tests/unit/material_alpha_test.cpp — what texture alpha means per material kind (docs/material.md):
// opaque and cut-out colour ignore it, additive glow ignores it unless the shader blends
// GL_SRC_ALPHA, translucent surfaces use it as coverage; and the kind sets how rays see the mesh.
#include <gtest/gtest.h>

#include "renderer/material/material.h"

namespace md3r {

TEST(MaterialAlpha, TheKindDecidesWhatAlphaMeans) {
    Material m;
    m.base = Texture::constant(vec4(0.2f, 0.6f, 0.9f, 0.0f));  // a colour with alpha 0
    m.base_factor = vec3(0.5f);
    for (Material::Kind k : {Material::Opaque, Material::Cutout, Material::Additive}) {
        m.kind = k;
        const vec4 c = m.base_color(vec2(0.3f, 0.7f));
        EXPECT_FLOAT_EQ(c.r, 0.1f);
        EXPECT_FLOAT_EQ(c.g, 0.3f);
        EXPECT_FLOAT_EQ(c.b, 0.45f);
        EXPECT_EQ(c.a, 1.0f) << "kind " << k;
    }
    m.kind = Material::Additive;
    m.emission_uses_alpha = true;  // blendFunc GL_SRC_ALPHA GL_ONE
    EXPECT_EQ(m.base_color(vec2(0.5f)).a, 0.0f);
    m.emission_uses_alpha = false;
    m.kind = Material::Translucent;
    EXPECT_EQ(m.base_color(vec2(0.5f)).a, 0.0f);
    EXPECT_FLOAT_EQ(m.base_color(vec2(0.5f)).g, 0.3f);  // colour kept even so
}

TEST(MaterialAlpha, VisibilityFollowsSidednessAndKind) {
    Material m;
    EXPECT_TRUE(m.visibility().one_sided);
    EXPECT_TRUE(m.visibility().occludes);
    m.two_sided = true;
    EXPECT_FALSE(m.visibility().one_sided);
    m.kind = Material::Additive;
    EXPECT_FALSE(m.visibility().occludes);
}

}  // namespace md3r
