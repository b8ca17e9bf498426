// tests/unit/hostile_shader_test.cpp — a shader script with more definitions than kMaxShaderDefs:
// the library keeps the first kMaxShaderDefs and warns once, naming the first dropped shader.
#include <gtest/gtest.h>

#include <string>

#include "loaders/q3/shader_script.h"

namespace {

using namespace md3r;

std::string sname(size_t i) {  // appended piecewise: GCC 12 warns (-Wrestrict) on "s" + std::string
    std::string s = "s";
    s += std::to_string(i);
    return s;
}

TEST(HostileShader, DefinitionsBeyondTheLibraryCapAreDroppedWithOneWarning) {
    std::string text;
    const size_t n = kMaxShaderDefs + 3;
    for (size_t i = 0; i < n; ++i) {
        text += sname(i);
        text += "\n{\n{\nmap s.tga\n}\n}\n";
    }
    Diagnostics diags;
    ShaderLibrary lib;
    lib.add_script(text, "scripts/many.shader", diags);
    EXPECT_EQ(lib.size(), kMaxShaderDefs);
    EXPECT_NE(lib.find(sname(kMaxShaderDefs - 1)), nullptr);
    EXPECT_EQ(lib.find(sname(kMaxShaderDefs)), nullptr);
    ASSERT_EQ(diags.warning_count(), 1u);
    const int line = static_cast<int>(kMaxShaderDefs) * 6 + 1;
    EXPECT_EQ(diags.items().back().str(), "warning: scripts/many.shader:" + std::to_string(line) +
                                              ":1: shader library is full (16384 definitions): 's16384' and 2 later "
                                              "definitions ignored");
    // A second script adds nothing more.
    lib.add_script("extra\n{\n}\n", "scripts/extra.shader", diags);
    EXPECT_EQ(lib.size(), kMaxShaderDefs);
    EXPECT_EQ(lib.find("extra"), nullptr);
    EXPECT_EQ(diags.warning_count(), 2u);
}

}  // namespace
