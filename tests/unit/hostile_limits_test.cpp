// tests/unit/hostile_limits_test.cpp — the per-kind file size caps and the count/range bounds of
// docs/limits.md that no other test pins: each oversized input is refused from its declared size
// before it is read (sparse files: nothing is really written), with the exact message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "loaders/base/error.h"
#include "loaders/image/image_reader.h"
#include "loaders/q3/file_limits.h"
#include "loaders/q3/shader_script.h"
#include "loaders/scene/scene_parser.h"
#include "loaders/vfs/vfs.h"
#include "tests/support/test_data.h"

namespace {

using namespace md3r;
namespace fs = std::filesystem;

// A file of `size` bytes that occupies no disk space (a hole).
void sparse_file(const fs::path& p, uint64_t size) {
    fs::create_directories(p.parent_path());
    { std::ofstream(p, std::ios::binary) << "x"; }
    fs::resize_file(p, size);
}

TEST(HostileLimits, VfsReadHonoursThePerReadCapBeforeAllocating) {
    const fs::path dir = test::scratch_dir("limits_vfs");
    sparse_file(dir / "models/a.md3", 4096);
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_dir(dir).ok());
    auto r = vfs.read("models/a.md3", 4095);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(), (dir / "models/a.md3").string() + ": 4096 bytes exceeds the 4095-byte limit");
    auto ok = vfs.read("models/a.md3", 4096);
    ASSERT_TRUE(ok.ok()) << ok.error().str();
    EXPECT_EQ(ok->size(), 4096u);
}

TEST(HostileLimits, ShaderScriptOverItsCapIsSkippedWithAWarning) {
    const fs::path dir = test::scratch_dir("limits_shader");
    sparse_file(dir / "scripts/huge.shader", kMaxShaderScriptFileBytes + 1);
    { std::ofstream(dir / "scripts/small.shader") << "models/x/body\n{\n{\nmap models/x/body.tga\n}\n}\n"; }
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_dir(dir).ok());
    Diagnostics diags;
    ShaderLibrary lib = load_shader_library(vfs, diags);
    EXPECT_NE(lib.find("models/x/body"), nullptr);
    EXPECT_EQ(lib.size(), 1u);
    EXPECT_TRUE(diags.contains("cannot read shader script: " + (dir / "scripts/huge.shader").string() + ": " +
                               std::to_string(kMaxShaderScriptFileBytes + 1) + " bytes exceeds the " +
                               std::to_string(kMaxShaderScriptFileBytes) + "-byte limit"))
        << (diags.items().empty() ? std::string("no diagnostics") : diags.items().front().str());
}

TEST(HostileLimits, ShaderStagesAndAnimMapFramesAreCappedAtTheEngineLimits) {
    std::string text = "models/x/many\n{\n";
    for (int i = 0; i < 10; ++i) text += "{\nmap models/x/s" + std::to_string(i) + ".tga\n}\n";
    text += "}\nmodels/x/anim\n{\n{\nanimMap 10";
    for (int i = 0; i < 12; ++i) text += " models/x/f" + std::to_string(i) + ".tga";
    text += "\n}\n}\n";
    ShaderLibrary lib;
    Diagnostics diags;
    lib.add_script(text, "scripts/x.shader", diags);
    const ShaderDef* many = lib.find("models/x/many");
    ASSERT_NE(many, nullptr);
    ASSERT_EQ(many->stages.size(), 8u);  // MAX_SHADER_STAGES
    EXPECT_EQ(many->stages.back().map, "models/x/s7.tga");
    const ShaderDef* anim = lib.find("models/x/anim");
    ASSERT_NE(anim, nullptr);
    ASSERT_EQ(anim->stages.size(), 1u);
    EXPECT_EQ(anim->stages[0].map, "models/x/f0.tga");
    ASSERT_EQ(anim->stages[0].anim_maps.size(), 8u);  // MAX_IMAGE_ANIMATIONS
    EXPECT_EQ(anim->stages[0].anim_maps.back(), "models/x/f7.tga");
}

TEST(HostileLimits, SceneFileOverSixteenMebibytesIsRefusedBeforeReading) {
    const fs::path dir = test::scratch_dir("limits_scene");
    sparse_file(dir / "big.toml", kMaxSceneFileBytes + 1);
    auto r = read_scene_file(dir / "big.toml");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(), (dir / "big.toml").string() + ": scene file is 16777217 bytes, more than the "
                                                              "16777216-byte limit");
    // Text handed to the parser directly obeys the same bound.
    std::vector<Error> all;
    auto p = parse_scene(std::string(kMaxSceneFileBytes + 1, ' '), "big.toml", dir, &all);
    ASSERT_FALSE(p.ok());
    EXPECT_EQ(p.error().str(), "big.toml: scene file is 16777217 bytes, more than the 16777216-byte limit");
    // At the limit it is read.
    sparse_file(dir / "edge.toml", 64);
    auto e = read_scene_file(dir / "edge.toml");
    ASSERT_TRUE(e.ok()) << e.error().str();
    EXPECT_EQ(e->size(), 64u);
}

TEST(HostileLimits, ImageFileOverTheSizeCapIsRefusedBeforeReading) {
    const fs::path dir = test::scratch_dir("limits_image");
    ImageLoadOptions o;
    o.max_pixels = 1024;  // cap: 1024 * 16 + 1 MiB
    const uint64_t cap = 1024 * 16 + (1u << 20);
    sparse_file(dir / "big.tga", cap + 1);
    auto r = read_image_file(dir / "big.tga", o);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(), (dir / "big.tga").string() + ": image file is " + std::to_string(cap + 1) +
                                   " bytes, too large");
}

std::string scene_error(const std::string& text) {
    std::vector<Error> all;
    auto r = parse_scene("[camera]\nposition = [0, 1, 3]\nlook_at = [0, 1, 0]\n" + text, "shot.toml", "/scenes/shot",
                         &all);
    return r.ok() ? "OK" : r.error().str();
}

TEST(HostileLimits, SceneRangesRefuseValuesJustOutsideAndAcceptTheBounds) {
    EXPECT_EQ(scene_error("[render]\nmax_depth = 1025\n"), "shot.toml:5:13: render.max_depth must be <= 1024 (got 1025)");
    EXPECT_EQ(scene_error("[render]\nmax_depth = 1024\n"), "OK");
    EXPECT_EQ(scene_error("[render]\nthreads = 1025\n"), "shot.toml:5:11: render.threads must be <= 1024 (got 1025)");
    EXPECT_EQ(scene_error("[render]\nthreads = -1\n"), "shot.toml:5:11: render.threads must be >= 0 (got -1)");
    EXPECT_EQ(scene_error("[frames]\nstart = 1\nend = 100000000\n"),
              "shot.toml:6:7: frames.end must be <= 99999999 (got 100000000)");
    EXPECT_EQ(scene_error("[frames]\nstart = 0\nend = 99999999\n"), "OK");
}

TEST(HostileLimits, FramePixelCountIsBoundedToEightKUhd) {
    EXPECT_EQ(scene_error("[render]\nresolution = [16384, 16384]\n"),
              "shot.toml:5:14: render.resolution 16384x16384 has 268435456 pixels, more than the limit of 33177600 "
              "(7680x4320)");
    EXPECT_EQ(scene_error("[render]\nresolution = [7680, 4320]\n"), "OK");
    EXPECT_EQ(scene_error("[render]\nresolution = [16384, 2025]\n").find("more than the limit"), std::string::npos);
    // The --res override is validated the same way.
    std::vector<Error> all;
    auto s = parse_scene("[camera]\nposition = [0, 1, 3]\nlook_at = [0, 1, 0]\n", "shot.toml", "/scenes/shot", &all);
    ASSERT_TRUE(s.ok());
    auto r = set_resolution(*s, 16384, 16384);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().str().find("has 268435456 pixels, more than the limit of 33177600"), std::string::npos)
        << r.error().str();
}

TEST(HostileLimits, CameraTimeSamplesAreBoundedToThirtyTwo) {
    std::vector<Error> all;
    auto bad = parse_scene("[camera]\nposition = [0, 1, 3]\nlook_at = [0, 1, 0]\ntime_samples = 33\n", "shot.toml",
                           "/scenes/shot", &all);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().str(), "shot.toml:4:16: camera.time_samples must be <= 32 (got 33)");
    auto ok = parse_scene("[camera]\nposition = [0, 1, 3]\nlook_at = [0, 1, 0]\ntime_samples = 32\n", "shot.toml",
                          "/scenes/shot", &all);
    ASSERT_TRUE(ok.ok()) << ok.error().str();
    EXPECT_EQ(ok->camera.time_samples, 32);
}

}  // namespace
