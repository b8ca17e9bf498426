// tests/unit/cli_metadata_test.cpp — a rendered frame's header (read with OpenEXR directly):
// software, chromaticities, the camera as render:camera:* floats, render time as a float, and the
// scene file's SHA-256 (checked against coreutils' sha256sum of the file) with the overrides.
#include <gtest/gtest.h>

#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <cmath>

#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

using namespace md3r;

namespace {
std::string exe() { return MD3R_EXE; }
std::string scenes() { return std::string(MD3R_SOURCE_DIR) + "/scenes/"; }
}  // namespace

TEST(CliMetadata, TurntableFrameRecordsSoftwareCameraTimeAndSceneHash) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_metadata");
    const std::string scene = scenes() + "turntable.toml";
    auto r = test::run_command(exe() + " render " + scene + " --frames 1 --res 32x24 --spp 1 --no-preview" +
                               " --set render.max_depth=1 --out " + (dir / "t.####.exr").string());
    ASSERT_EQ(r.status, 0) << r.err;
    auto sum = test::run_command("sha256sum " + test::shell_quote(scene));
    ASSERT_EQ(sum.status, 0);
    const std::string want_sha = sum.out.substr(0, 64);

    Imf::InputFile in((dir / "t.0001.exr").c_str());
    const Imf::Header& h = in.header();
    const auto* sw = h.findTypedAttribute<Imf::StringAttribute>("software");
    ASSERT_NE(sw, nullptr);
    EXPECT_EQ(sw->value().rfind("md3render ", 0), 0u) << sw->value();
    ASSERT_TRUE(Imf::hasChromaticities(h));
    EXPECT_FLOAT_EQ(Imf::chromaticities(h).white.x, 0.3127f);
    auto f = [&](const char* name) {
        const auto* a = h.findTypedAttribute<Imf::FloatAttribute>(name);
        EXPECT_NE(a, nullptr) << name << " missing or not a float";
        return a ? a->value() : NAN;
    };
    EXPECT_FLOAT_EQ(f("render:camera:fov_deg"), 32.0f);  // turntable.toml: fov = 32
    EXPECT_NEAR(f("render:camera:focal_length_mm"), 12.0 / std::tan(16.0 * M_PI / 180.0), 1e-3);
    EXPECT_FLOAT_EQ(f("render:camera:sensor_height_mm"), 24.0f);
    EXPECT_GT(f("render:camera:far"), f("render:camera:near"));
    EXPECT_FLOAT_EQ(f("render:camera:fstop"), 0.0f);  // pinhole
    EXPECT_GT(f("render:seconds"), 0.0f);
    const auto* sha = h.findTypedAttribute<Imf::StringAttribute>("render:scene_sha256");
    ASSERT_NE(sha, nullptr);
    EXPECT_EQ(sha->value(), want_sha);
    const auto* ov = h.findTypedAttribute<Imf::StringAttribute>("render:scene_overrides");
    ASSERT_NE(ov, nullptr);
    EXPECT_NE(ov->value().find("render.max_depth=1"), std::string::npos) << ov->value();
}
