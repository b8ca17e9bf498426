// Tests for loaders/q3/shader_script: comment order ("//" before "/*"), the whole-file rejection
// of unbalanced scripts, cull/alphaFunc/blendFunc/rgbGen parsing and first-definition-wins.
#include <gtest/gtest.h>

#include <string>

#include "loaders/q3/shader_script.h"

using namespace md3r;
using Blend = ShaderStage::Blend;

TEST(ShaderScript, BannerCommentDoesNotSwallowTheNextShader) {
    // "//****" must be read as a line comment; read as "/*" it would eat everything up to a "*/".
    std::string text =
        "//*****************************\r\n"
        "// player_x.shader\r\n"
        "//*****************************\r\n"
        "models/players/x/a\r\n{\r\n\t{\r\n\t\tmap models/players/x/a.tga\r\n\t}\r\n}\r\n"
        "/* block comment */\r\n"
        "models/players/x/b\r\n{\r\n\t{ map models/players/x/b.tga }\r\n}\r\n"
        "//**** */ not a block end\r\n"
        "models/players/x/c { { map c.tga } }\r\n";
    ShaderLibrary lib;
    Diagnostics d;
    lib.add_script(text, "scripts/player_x.shader", d);
    EXPECT_EQ(lib.size(), 3u);
    ASSERT_NE(lib.find("models/players/x/a"), nullptr);
    ASSERT_NE(lib.find("models/players/x/b"), nullptr);
    ASSERT_NE(lib.find("models/players/x/c"), nullptr);
    EXPECT_EQ(lib.find("models/players/x/a")->where.line, 4);
    EXPECT_EQ(lib.find("models/players/x/b")->stages.at(0).map, "models/players/x/b.tga");
    EXPECT_EQ(d.warning_count(), 0u);
}

TEST(ShaderScript, UnbalancedFileIsIgnoredAsAWhole) {
    ShaderLibrary lib;
    Diagnostics d;
    lib.add_script("good { { map a.tga } }\nbad { { map b.tga }\n", "scripts/bad.shader", d);
    EXPECT_EQ(lib.size(), 0u);
    EXPECT_EQ(lib.find("good"), nullptr);
    EXPECT_TRUE(d.contains("missing closing brace"));
    Diagnostics d2;
    lib.add_script("good { { map a.tga } }\nbad map b.tga }\n", "scripts/bad2.shader", d2);
    EXPECT_EQ(lib.size(), 0u);
    EXPECT_TRUE(d2.contains("missing opening brace"));
    // A later good file still loads.
    lib.add_script("ok { { map a.tga } }", "scripts/ok.shader", d2);
    EXPECT_EQ(lib.size(), 1u);
}

TEST(ShaderScript, CullVariants) {
    std::string text;
    const char* parms[] = {"none", "twosided", "DISABLE", "back", "backside", "BackSided", "front"};
    for (int i = 0; i < 7; ++i) {
        text += 's';
        text += std::to_string(i);
        text += std::string(" { cull ") + parms[i] + " { map a.tga } }\n";
    }
    text += "s7 { { map a.tga } }\n";
    ShaderLibrary lib;
    Diagnostics d;
    lib.add_script(text, "cull.shader", d);
    ASSERT_EQ(lib.size(), 8u);
    using C = ShaderDef::Cull;
    EXPECT_EQ(lib.find("s0")->cull, C::TwoSided);
    EXPECT_EQ(lib.find("s1")->cull, C::TwoSided);
    EXPECT_EQ(lib.find("s2")->cull, C::TwoSided);
    EXPECT_EQ(lib.find("s3")->cull, C::Back);
    EXPECT_EQ(lib.find("s4")->cull, C::Back);
    EXPECT_EQ(lib.find("s5")->cull, C::Back);
    EXPECT_EQ(lib.find("s6")->cull, C::Front);  // ayumi's "cull front": invalid, default kept
    EXPECT_EQ(lib.find("s7")->cull, C::Front);
    EXPECT_TRUE(d.contains("invalid cull parm 'front'"));
    EXPECT_EQ(d.warning_count(), 1u);
}

TEST(ShaderScript, AlphaFuncValues) {
    ShaderLibrary lib;
    Diagnostics d;
    lib.add_script("a { { map a.tga\nalphaFunc GE128 } }\nb { { map b.tga\nalphafunc gt0 } }\n"
                   "c { { map c.tga\nalphaFunc LT128 } }\nd { { map d.tga\nalphaFunc GE129 } }\n",
                   "alpha.shader", d);
    using AF = ShaderStage::AlphaFunc;
    EXPECT_EQ(lib.find("a")->stages[0].alpha_func, AF::GE128);
    EXPECT_EQ(lib.find("b")->stages[0].alpha_func, AF::GT0);
    EXPECT_EQ(lib.find("c")->stages[0].alpha_func, AF::LT128);
    EXPECT_EQ(lib.find("d")->stages[0].alpha_func, AF::None);
    EXPECT_TRUE(d.contains("invalid alphaFunc name 'GE129'"));
}

TEST(ShaderScript, BlendFuncShorthandsAndGlPairs) {
    ShaderLibrary lib;
    Diagnostics d;
    lib.add_script(
        "add { { map a.tga\nblendFunc add } }\n"
        "filter { { map a.tga\nblendfunc filter } }\n"
        "blend { { map a.tga\nblendFunc blend } }\n"
        "mod2x { { map a.tga\nblendFunc GL_DST_COLOR GL_SRC_COLOR } }\n"
        "addpair { { map a.tga\nblendFunc gl_one gl_one } }\n"
        "alphaadd { { map a.tga\nblendFunc GL_SRC_ALPHA GL_ONE } }\n"
        "opaque { { map a.tga\nblendFunc GL_ONE GL_ZERO } }\n"
        "filter2 { { map a.tga\nblendFunc GL_ZERO GL_SRC_COLOR } }\n"
        "dw { { map a.tga\nblendFunc blend\ndepthWrite } }\n"
        "none { { map a.tga } }\n",
        "blend.shader", d);
    auto st = [&](const char* n) { return lib.find(n)->stages.at(0); };
    EXPECT_EQ(st("add").blend, Blend::Add);
    EXPECT_EQ(st("add").blend_src, "GL_ONE");
    EXPECT_EQ(st("add").blend_dst, "GL_ONE");
    EXPECT_FALSE(st("add").depth_write);
    EXPECT_EQ(st("filter").blend, Blend::Filter);
    EXPECT_EQ(st("filter").blend_src, "GL_DST_COLOR");
    EXPECT_EQ(st("filter").blend_dst, "GL_ZERO");
    EXPECT_EQ(st("blend").blend, Blend::Blend);
    EXPECT_EQ(st("blend").blend_dst, "GL_ONE_MINUS_SRC_ALPHA");
    EXPECT_EQ(st("mod2x").blend, Blend::Modulate2x);
    EXPECT_EQ(st("addpair").blend, Blend::Add);
    EXPECT_EQ(st("alphaadd").blend, Blend::Other);
    EXPECT_EQ(st("alphaadd").blend_src, "GL_SRC_ALPHA");
    EXPECT_EQ(st("opaque").blend, Blend::None);
    EXPECT_TRUE(st("opaque").depth_write);
    EXPECT_EQ(st("filter2").blend, Blend::Filter);
    EXPECT_TRUE(st("dw").depth_write);
    EXPECT_EQ(st("none").blend, Blend::None);
    EXPECT_TRUE(st("none").depth_write);
    EXPECT_EQ(d.warning_count(), 0u);
}

TEST(ShaderScript, MultiStageRgbGenTcGenAndAnimation) {
    std::string text =
        "models/players/m/body\n{\n\tcull disable\n"
        "\t{\n\t\tclampmap models/players/m/body.tga\n\t\trgbGen lightingDiffuse\n\t\talphaFunc GE128\n\t}\n"
        "\t{\n\t\tmap models/players/m/env.tga\n\t\ttcGen environment\n\t\tblendFunc GL_DST_COLOR GL_SRC_COLOR\n\t}\n"
        "\t{\n\t\tmap $whiteimage\n\t\trgbGen wave sin 0.5 0.5 0 1\n\t\tblendFunc add\n\t}\n"
        "\t{\n\t\tanimMap 10 a1.tga a2.tga a3.tga\n\t\trgbGen const ( 1 0.5 0 )\n\t}\n"
        "\t{\n\t\tmap s.tga\n\t\ttcMod scale 2 2\n\t\trgbGen identity\n\t}\n"
        "\t{\n\t\tmap r.tga\n\t\ttcMod rotate 30\n\t}\n"
        "}\n";
    ShaderLibrary lib;
    Diagnostics d;
    lib.add_script(text, "multi.shader", d);
    const ShaderDef* s = lib.find("MODELS/PLAYERS/M/BODY");
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(s->cull, ShaderDef::Cull::TwoSided);
    ASSERT_EQ(s->stages.size(), 6u);
    using RG = ShaderStage::RgbGen;
    EXPECT_TRUE(s->stages[0].clamp);
    EXPECT_EQ(s->stages[0].map, "models/players/m/body.tga");
    EXPECT_EQ(s->stages[0].rgb_gen, RG::LightingDiffuse);
    EXPECT_EQ(s->stages[0].line, 4);
    EXPECT_TRUE(s->stages[1].tcgen_environment);
    EXPECT_EQ(s->stages[1].blend, Blend::Modulate2x);
    EXPECT_EQ(s->stages[1].rgb_gen, RG::Default);
    EXPECT_EQ(s->stages[2].map, "$whiteimage");
    EXPECT_EQ(s->stages[2].rgb_gen, RG::Wave);
    EXPECT_TRUE(s->stages[2].animated);
    EXPECT_EQ(s->stages[3].map, "a1.tga");
    EXPECT_EQ(s->stages[3].anim_maps.size(), 3u);
    EXPECT_FLOAT_EQ(s->stages[3].anim_map_fps, 10.0f);
    EXPECT_TRUE(s->stages[3].animated);
    EXPECT_EQ(s->stages[3].rgb_gen, RG::Const);
    EXPECT_FALSE(s->stages[4].animated);  // tcMod scale is static
    ASSERT_EQ(s->stages[4].tc_mods.size(), 1u);
    EXPECT_EQ(s->stages[4].tc_mods[0], "scale 2 2");
    EXPECT_EQ(s->stages[4].rgb_gen, RG::Identity);
    EXPECT_TRUE(s->stages[5].animated);
    EXPECT_EQ(d.warning_count(), 0u);
}

TEST(ShaderScript, GeneralKeywordsAreSkippedAndUnknownOnesWarn) {
    ShaderLibrary lib;
    Diagnostics d;
    lib.add_script("s { surfaceparm nodraw\nqer_editorimage x.tga\nq3map_foo 1 2\nsort additive\nfrobnicate 3\n"
                   "{ map a.tga\nwobble 2 } }\n",
                   "g.shader", d);
    ASSERT_NE(lib.find("s"), nullptr);
    EXPECT_EQ(lib.find("s")->stages.size(), 1u);
    EXPECT_TRUE(d.contains("unknown general shader parameter 'frobnicate'"));
    EXPECT_TRUE(d.contains("unknown stage parameter 'wobble'"));
    EXPECT_EQ(d.warning_count(), 2u);
}

TEST(ShaderScript, FirstDefinitionWins) {
    ShaderLibrary lib;
    Diagnostics d;
    lib.add_script("dup { { map first.tga } }\nDUP { { map second.tga } }\n", "a.shader", d);
    lib.add_script("dup { { map third.tga } }\n", "b.shader", d);
    EXPECT_EQ(lib.size(), 1u);
    EXPECT_EQ(lib.find("dup")->stages[0].map, "first.tga");
    EXPECT_TRUE(d.contains("already defined at a.shader:1"));
}

TEST(ShaderScript, GarbageNeverCrashes) {
    const std::string inputs[] = {"", "{", "}", "a", "a {", "a { {", "a { } }", "\"", "/*", "//", "a { { map } }",
                            "a { cull }", "a { { blendFunc } }", "a { { animMap } }", "a { { { } } }",
                            "a { { rgbGen } }", std::string(5000, '{')};
    for (const std::string& in : inputs) {
        ShaderLibrary lib;
        Diagnostics d;
        lib.add_script(in, "junk.shader", d);
        EXPECT_LE(lib.size(), 1u) << in;
    }
}
