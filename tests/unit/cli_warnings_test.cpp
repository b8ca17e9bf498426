// tests/unit/cli_warnings_test.cpp — warnings a user can act on: MD3 reader notes on stock data are
// summarised once per model file (--verbose lists them), weapons whose textures are not installed
// are drawn with the engine's default shader look and warned about in render and preview.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "renderer/cli/warnings.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

using namespace md3r;

namespace {
std::string exe() { return MD3R_EXE; }
size_t lines_with(const std::string& text, const std::string& needle) {
    std::istringstream in(text);
    size_t n = 0;
    for (std::string line; std::getline(in, line);) n += line.find(needle) != std::string::npos;
    return n;
}
bool have_weapon_textures() { return std::filesystem::exists(test::baseoa_path() / "pak0.pk3"); }
}  // namespace

TEST(CliWarnings, Md3NotesAreSummarisedOncePerModelFile) {
    Diagnostics d;
    d.warn(SourceLoc::at_offset("models/players/x/upper.md3", 0x6c), "tag 'tag_head' axis scaled (x1.02)");
    d.warn(SourceLoc::at_offset("models/players/x/upper.md3", 0x9c), "tag 'tag_weapon' axis scaled (x1.03)");
    d.warn(SourceLoc::at_offset("models/players/x/lower.md3", 0x10), "12 normals 0x8000");
    d.warn(SourceLoc{"models/players/x/lower_default.skin"}, "surface 'l_legs' has no skin entry");
    d.info(SourceLoc{"models/players/x/animation.cfg"}, "legs skip 63");
    std::ostringstream brief, full;
    cli::print_warnings(d, brief, false);
    cli::print_warnings(d, full, true);
    EXPECT_EQ(brief.str(),
              "warning: models/players/x/lower_default.skin: surface 'l_legs' has no skin entry\n"
              "warning: models/players/x/upper.md3: 2 notes on the model data (first: tag 'tag_head' axis scaled (x1.02)); "
              "--verbose lists them\n"
              "warning: models/players/x/lower.md3: offset 0x10: 12 normals 0x8000\n");
    EXPECT_EQ(lines_with(full.str(), "warning: "), 4u) << full.str();
    EXPECT_EQ(lines_with(full.str(), "legs skip"), 0u);  // infos are not warnings
}

TEST(CliWarnings, RenderSummarisesSergeisStockNotesAndVerboseShowsThemAll) {
    MD3R_REQUIRE_BASEOA();
    const std::string tiny = std::string(MD3R_SOURCE_DIR) + "/tests/farm/tiny.toml";
    auto brief = test::run_command(exe() + " render " + tiny + " --check");
    auto full = test::run_command(exe() + " render " + tiny + " --check --verbose");
    ASSERT_EQ(brief.status, 0) << brief.err;
    ASSERT_EQ(full.status, 0) << full.err;
    for (const char* part : {"lower.md3", "upper.md3", "head.md3"})
        EXPECT_LE(lines_with(brief.err, std::string("sergei/") + part), 1u) << brief.err;
    EXPECT_GT(lines_with(full.err, "warning: "), lines_with(brief.err, "warning: ")) << brief.err << "\n---\n" << full.err;
}

TEST(CliWarnings, WeaponWithMissingTexturesGetsTheDefaultLookAndAWarning) {
    MD3R_REQUIRE_BASEOA();
    auto info = test::run_command(exe() + " info sergei --weapon bfg");
    ASSERT_EQ(info.status, 0) << info.err;
    const size_t at = info.out.find("  weapon: ");
    ASSERT_NE(at, std::string::npos) << info.out;
    const std::string bfg = info.out.substr(at);
    EXPECT_EQ(lines_with(bfg, "-> hidden"), 0u) << "a weapon surface is left out:\n" << bfg;
    auto dir = test::scratch_dir("cli_warnings_bfg");
    auto pre = test::run_command(exe() + " preview sergei --weapon bfg --res 8x6 --spp 1 --out '" + (dir / "p.exr").string() + "'");
    ASSERT_EQ(pre.status, 0) << pre.err;
    if (have_weapon_textures()) {
        EXPECT_EQ(lines_with(pre.err, "is not installed"), 0u) << pre.err;
    } else {  // only the 081 packages: bfg's textures are missing
        EXPECT_GT(lines_with(bfg, "-> default-grey"), 0u) << bfg;
        EXPECT_GT(lines_with(pre.err, "models/weapons2/bfg/bfg.md3: surface '"), 0u) << pre.err;
        EXPECT_GT(lines_with(pre.err, "is not installed: drawn with the engine's default shader"), 0u) << pre.err;
    }
}
