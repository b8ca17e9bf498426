// tests/unit/cli_numeric_test.cpp — bad numbers through `md3render render` with real files: a glTF prop
// with a NaN position is refused naming the vertex, Inf normals and an EXR environment map with
// NaN/Inf texels are sanitised with a warning, a camera looking at its own position and a TOML nan
// are refused with a located error; every frame that is written holds only finite pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "renderer/output/exr_writer.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

using namespace md3r;
namespace fs = std::filesystem;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// A one-triangle glTF prop with an external buffer: 3 positions, 3 normals.
void write_triangle_gltf(const fs::path& dir, const std::string& name, const float pos[9], const float nrm[9]) {
    std::string bin(72, '\0');
    std::memcpy(bin.data(), pos, 36);
    std::memcpy(bin.data() + 36, nrm, 36);
    std::ofstream(dir / (name + ".bin"), std::ios::binary) << bin;
    std::ofstream(dir / (name + ".gltf"))
        << R"({"asset":{"version":"2.0"},"buffers":[{"uri":")" << name << R"(.bin","byteLength":72}],)"
        << R"("bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":36}],)"
        << R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},)"
        << R"({"bufferView":1,"componentType":5126,"count":3,"type":"VEC3"}],)"
        << R"("meshes":[{"name":"tri","primitives":[{"attributes":{"POSITION":0,"NORMAL":1}}]}],)"
        << R"("nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}],"scene":0})";
}

// An 8x4 float RGB EXR of 2.0 with NaN, +Inf and -Inf texels.
void write_env_exr(const fs::path& file) {
    FrameImage img;
    img.width = 8;
    img.height = 4;
    for (const char* c : {"R", "G", "B"}) {
        OutputChannel ch;
        ch.name = c;
        ch.half = false;
        ch.data.assign(32, 2.0f);
        ch.data[3] = kNaN;
        ch.data[10] = kInf;
        ch.data[20] = -kInf;
        img.channels.push_back(std::move(ch));
    }
    ASSERT_TRUE(write_exr(img, file).ok());
}

// The scene: sergei, a camera, optional prop and environment lines.
std::string scene_text(const std::string& camera, const std::string& extra) {
    return "[render]\nresolution = [32, 24]\nspp = 2\nmax_depth = 2\n\n[frames]\nrange = \"1-1\"\n\n[camera]\n" + camera +
           "\n\n[[character]]\nname = \"sergei\"\nmodel = \"sergei\"\n\n  [[character.track]]\n  at = 0.0\n"
           "  legs = \"LEGS_IDLE\"\n  torso = \"TORSO_STAND\"\n\n" +
           extra;
}

const std::string kCamera = "position = [0.0, 1.0, 3.5]\nlook_at = [0.0, 0.8, 0.0]";

test::CommandResult render(const fs::path& dir, const std::string& scene) {
    std::ofstream(dir / "shot.toml") << scene;
    return test::run_command(std::string(MD3R_EXE) + " render " + test::shell_quote(dir / "shot.toml") + " --out " +
                             test::shell_quote(dir / "out" / "f.####.exr"));
}

// Every value of every channel of the frame is finite; returns the sum of R for a signal check.
double expect_all_finite(const fs::path& exr_file) {
    auto exr = read_exr(exr_file);
    EXPECT_TRUE(exr.ok()) << (exr.ok() ? "" : exr.error().str());
    if (!exr.ok()) return 0.0;
    size_t bad = 0;
    for (const auto& c : exr->channels)
        for (float v : c.data) bad += !std::isfinite(v);
    EXPECT_EQ(bad, 0u) << exr_file;
    double sum = 0.0;
    for (float v : exr->find("R")->data) sum += v;
    return sum;
}

}  // namespace

TEST(CliNumeric, GltfPropWithANanPositionIsRefusedNamingTheVertex) {
    MD3R_REQUIRE_BASEOA();
    const auto dir = test::scratch_dir("cli_numeric_nanpos");
    const float pos[9] = {0, 0, 0, kNaN, 0, 0, 0, 1, 0};
    const float nrm[9] = {0, 0, 1, 0, 0, 1, 0, 0, 1};
    write_triangle_gltf(dir, "nan", pos, nrm);
    const auto r = render(dir, scene_text(kCamera, "[[prop]]\nfile = \"nan.gltf\"\n"));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("nan.gltf: 'tri': POSITION of vertex 1 is (nan, 0, 0) (positions must be finite numbers)"), std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir / "out" / "f.0001.exr"));
}

TEST(CliNumeric, GltfPropWithInfiniteNormalsRendersWithFaceNormalsAndAWarning) {
    MD3R_REQUIRE_BASEOA();
    const auto dir = test::scratch_dir("cli_numeric_infnormal");
    const float pos[9] = {-1, 0, 0.5f, 1, 0, 0.5f, 0, 2, 0.5f};
    const float nrm[9] = {0, 0, 1, kInf, 0, 1, 0, 0, 0};
    write_triangle_gltf(dir, "inf", pos, nrm);
    const auto r = render(dir, scene_text(kCamera, "[[prop]]\nfile = \"inf.gltf\"\n"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("inf.gltf: 'tri': 2 NORMAL values are not finite or zero (first: vertex 1 (inf, 0, 1)); "
                         "normals dropped, face normals used"),
              std::string::npos)
        << r.err;
    EXPECT_GT(expect_all_finite(dir / "out" / "f.0001.exr"), 0.0);
}

TEST(CliNumeric, EnvironmentMapWithNanAndInfTexelsIsSanitisedWithAWarning) {
    MD3R_REQUIRE_BASEOA();
    const auto dir = test::scratch_dir("cli_numeric_env");
    write_env_exr(dir / "sky.exr");
    const auto r = render(dir, scene_text(kCamera, "[[light]]\ntype = \"environment\"\nmap = \"sky.exr\"\n"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("sky.exr: environment map: 9 NaN/Inf channel values are treated as 0 (black)"), std::string::npos)
        << r.err;
    EXPECT_GT(expect_all_finite(dir / "out" / "f.0001.exr"), 0.0);  // the finite texels still light the frame
}

TEST(CliNumeric, CameraLookingAtItsOwnPositionIsRefusedWithALocatedError) {
    MD3R_REQUIRE_BASEOA();
    const auto dir = test::scratch_dir("cli_numeric_camera");
    const auto r = render(dir, scene_text("position = [0.0, 1.0, 3.5]\nlook_at = [0.0, 1.0, 3.5]", ""));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("shot.toml:11:11: camera.look_at equals the camera position, so the view direction has zero "
                         "length"),
              std::string::npos)
        << r.err;
    // The same for a key of a keyframed camera.
    const auto k = render(dir, scene_text("[[camera.key]]\nframe = 1\nposition = [1.0, 1.0, 1.0]\nlook_at = [1.0, 1.0, 1.0]", ""));
    EXPECT_EQ(k.status, 2) << k.err;
    EXPECT_NE(k.err.find("camera.key.look_at equals the camera position"), std::string::npos) << k.err;
    EXPECT_FALSE(fs::exists(dir / "out" / "f.0001.exr"));
}

TEST(CliNumeric, NanAndInfInSceneNumbersAreRefusedWithALocatedError) {
    MD3R_REQUIRE_BASEOA();
    const auto dir = test::scratch_dir("cli_numeric_toml_nan");
    const auto r = render(dir, scene_text("position = [nan, 1.0, 3.5]\nlook_at = [0.0, 0.8, 0.0]\nfov = inf", ""));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("shot.toml:10:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("must be a finite number"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("shot.toml:12:"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out" / "f.0001.exr"));
}
