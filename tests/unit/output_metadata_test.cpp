// tests/unit/output_metadata_test.cpp — the EXR writer's attributes of issue 15: raw string
// attributes under their own names (Cryptomatte manifests, software), render:* floats, and
// chromaticities (Rec.709 primaries, D65 white), read with OpenEXR directly and by read_exr.
#include <gtest/gtest.h>

#include <OpenEXR/ImfChromaticitiesAttribute.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>

#include "renderer/output/exr_writer.h"
#include "tests/support/test_data.h"

using namespace md3r;

namespace {
FrameImage tiny() {
    FrameImage fb;
    fb.width = 2;
    fb.height = 2;
    fb.channels.push_back({"R", true, {0.1f, 0.2f, 0.3f, 0.4f}});
    return fb;
}
}  // namespace

TEST(OutputMetadata, RawStringsFloatsAndChromaticitiesRoundTrip) {
    const auto dir = test::scratch_dir("output_metadata");
    FrameImage fb = tiny();
    fb.attributes["software"] = "md3render 0.1.0";
    fb.attributes["cryptomatte/3ae39a5/manifest"] = R"({"a":"3f800000"})";
    fb.extra_floats["camera:fov_deg"] = 32.5f;
    fb.extra["scene_sha256"] = "abc";
    const auto path = dir / "m.exr";
    ASSERT_TRUE(write_exr(fb, path).ok());

    Imf::InputFile in(path.c_str());
    const Imf::Header& h = in.header();
    const auto* sw = h.findTypedAttribute<Imf::StringAttribute>("software");
    ASSERT_NE(sw, nullptr);
    EXPECT_EQ(sw->value(), "md3render 0.1.0");
    const auto* man = h.findTypedAttribute<Imf::StringAttribute>("cryptomatte/3ae39a5/manifest");
    ASSERT_NE(man, nullptr);
    EXPECT_EQ(man->value(), R"({"a":"3f800000"})");
    const auto* fov = h.findTypedAttribute<Imf::FloatAttribute>("render:camera:fov_deg");
    ASSERT_NE(fov, nullptr) << "a float attribute, not a string";
    EXPECT_FLOAT_EQ(fov->value(), 32.5f);
    ASSERT_NE(h.findTypedAttribute<Imf::FloatAttribute>("render:seconds"), nullptr) << "render time is a float";
    ASSERT_TRUE(Imf::hasChromaticities(h));
    const Imf::Chromaticities c = Imf::chromaticities(h);
    EXPECT_FLOAT_EQ(c.red.x, 0.64f);
    EXPECT_FLOAT_EQ(c.red.y, 0.33f);
    EXPECT_FLOAT_EQ(c.green.x, 0.30f);
    EXPECT_FLOAT_EQ(c.green.y, 0.60f);
    EXPECT_FLOAT_EQ(c.blue.x, 0.15f);
    EXPECT_FLOAT_EQ(c.blue.y, 0.06f);
    EXPECT_FLOAT_EQ(c.white.x, 0.3127f);
    EXPECT_FLOAT_EQ(c.white.y, 0.3290f);

    auto r = read_exr(path);
    ASSERT_TRUE(r.ok()) << r.error().str();
    EXPECT_EQ(r->attributes.at("software"), "md3render 0.1.0");
    EXPECT_EQ(r->attributes.at("cryptomatte/3ae39a5/manifest"), R"({"a":"3f800000"})");
    EXPECT_FLOAT_EQ(r->extra_floats.at("camera:fov_deg"), 32.5f);
    EXPECT_EQ(r->extra.at("scene_sha256"), "abc");
}

TEST(OutputMetadata, ARawNameNeverReplacesAStandardAttribute) {
    const auto dir = test::scratch_dir("output_metadata_clash");
    FrameImage fb = tiny();
    fb.attributes["compression"] = "none please";
    const auto path = dir / "c.exr";
    ASSERT_TRUE(write_exr(fb, path).ok());
    Imf::InputFile in(path.c_str());
    EXPECT_EQ(in.header().findTypedAttribute<Imf::StringAttribute>("compression"), nullptr);
}
