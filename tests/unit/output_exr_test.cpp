// tests/unit/output_exr_test.cpp — write_exr / read_exr round trip, checked against OpenEXR directly.
#include <gtest/gtest.h>

#include <Imath/ImathMatrix.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <cmath>
#include <set>

#include "renderer/output/exr_writer.h"
#include "tests/support/test_data.h"

namespace md3r {
namespace {

FrameImage make_frame(int w, int h) {
    FrameImage fb;
    fb.width = w;
    fb.height = h;
    const size_t n = static_cast<size_t>(w) * h;
    auto channel = [&](const std::string& name, bool half, float base) {
        OutputChannel c;
        c.name = name;
        c.half = half;
        c.data.resize(n);
        for (size_t i = 0; i < n; ++i) c.data[i] = base + 0.001234f * static_cast<float>(i) * (half ? 1.0f : 3.1f);
        fb.channels.push_back(std::move(c));
    };
    channel("R", true, 0.1f);
    channel("G", true, 0.5f);
    channel("B", true, 2.0f);
    channel("A", true, 1.0f);
    channel("N.x", false, -0.577f);
    channel("N.y", false, 0.123456789f);
    channel("N.z", false, 0.3f);
    channel("Z", false, 12.3456789f);
    channel("id.object", false, 7.0f);
    fb.world_to_camera = glm::translate(mat4(1.0f), vec3(1.0f, -2.0f, 3.5f)) *
                         glm::rotate(mat4(1.0f), 0.3f, vec3(0.0f, 1.0f, 0.0f));
    fb.world_to_ndc = glm::perspective(0.8f, 1.5f, 0.1f, 100.0f) * fb.world_to_camera;
    fb.frames_per_second = 24.0;
    fb.frame = 42;
    fb.spp = 256;
    fb.render_seconds = 3.25;
    fb.extra["scene"] = "sarge_run.toml";
    fb.extra["camera"] = "orbit";
    return fb;
}

TEST(OutputExr, RoundTripKeepsChannelsPrecisionAndAttributes) {
    const auto dir = test::scratch_dir("output_exr_roundtrip");
    const FrameImage fb = make_frame(37, 19);
    const auto path = dir / "frames" / "frame_0042.exr";
    auto w = write_exr(fb, path);
    ASSERT_TRUE(w.ok()) << w.error().str();

    auto r = read_exr(path);
    ASSERT_TRUE(r.ok()) << r.error().str();
    EXPECT_EQ(r->width, 37);
    EXPECT_EQ(r->height, 19);
    std::set<std::string> want, got;
    for (const auto& c : fb.channels) want.insert(c.name);
    for (const auto& c : r->channels) got.insert(c.name);
    EXPECT_EQ(got, want);
    for (const auto& c : fb.channels) {
        const OutputChannel* back = r->find(c.name);
        ASSERT_NE(back, nullptr) << c.name;
        EXPECT_EQ(back->half, c.half) << c.name;
        ASSERT_EQ(back->data.size(), c.data.size());
        for (size_t i = 0; i < c.data.size(); ++i) {
            if (c.half)
                ASSERT_NEAR(back->data[i], c.data[i], 1e-3 * std::abs(c.data[i]) + 1e-7) << c.name << " " << i;
            else
                ASSERT_EQ(back->data[i], c.data[i]) << c.name << " " << i;
        }
    }
    EXPECT_EQ(r->frame, 42);
    EXPECT_EQ(r->spp, 256);
    EXPECT_DOUBLE_EQ(r->render_seconds, 3.25);
    EXPECT_DOUBLE_EQ(r->frames_per_second, 24.0);
    EXPECT_EQ(r->extra.at("scene"), "sarge_run.toml");
    EXPECT_EQ(r->extra.at("camera"), "orbit");
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            EXPECT_FLOAT_EQ(r->world_to_camera[i][j], fb.world_to_camera[i][j]);
            EXPECT_FLOAT_EQ(r->world_to_ndc[i][j], fb.world_to_ndc[i][j]);
        }
}

TEST(OutputExr, FileHasStandardAttributesReadByOpenExrDirectly) {
    const auto dir = test::scratch_dir("output_exr_attrs");
    FrameImage fb = make_frame(8, 4);
    fb.frames_per_second = 24000.0 / 1001.0;
    const auto path = dir / "f.exr";
    ASSERT_TRUE(write_exr(fb, path).ok());

    Imf::InputFile in(path.c_str());
    const Imf::Header& h = in.header();
    EXPECT_EQ(h.compression(), Imf::ZIP_COMPRESSION);
    ASSERT_TRUE(Imf::hasWorldToCamera(h));
    const Imath::M44f m = Imf::worldToCamera(h);
    // Imath is row-vector: a world point p maps to p * M. Compare with glm's M * p.
    const vec4 p(0.7f, -1.3f, 2.2f, 1.0f);
    const vec4 expect = fb.world_to_camera * p;
    const Imath::V3f q = Imath::V3f(p.x, p.y, p.z) * m;
    EXPECT_NEAR(q.x, expect.x, 1e-5);
    EXPECT_NEAR(q.y, expect.y, 1e-5);
    EXPECT_NEAR(q.z, expect.z, 1e-5);
    ASSERT_TRUE(Imf::hasWorldToNDC(h));
    ASSERT_TRUE(Imf::hasFramesPerSecond(h));
    EXPECT_EQ(Imf::framesPerSecond(h).n, 24000);
    EXPECT_EQ(Imf::framesPerSecond(h).d, 1001u);
    const auto* frame = h.findTypedAttribute<Imf::IntAttribute>("render:frame");
    ASSERT_NE(frame, nullptr);
    EXPECT_EQ(frame->value(), 42);
    const auto* spp = h.findTypedAttribute<Imf::IntAttribute>("render:spp");
    ASSERT_NE(spp, nullptr);
    EXPECT_EQ(spp->value(), 256);
    const auto* secs = h.findTypedAttribute<Imf::FloatAttribute>("render:seconds");
    ASSERT_NE(secs, nullptr);
    EXPECT_FLOAT_EQ(secs->value(), 3.25f);
    const auto* scene = h.findTypedAttribute<Imf::StringAttribute>("render:scene");
    ASSERT_NE(scene, nullptr);
    EXPECT_EQ(scene->value(), "sarge_run.toml");
    EXPECT_EQ(h.channels().findChannel("R")->type, Imf::HALF);
    EXPECT_EQ(h.channels().findChannel("N.y")->type, Imf::FLOAT);
    EXPECT_EQ(h.channels().findChannel("N.Y"), nullptr);  // names kept exactly (lower-case suffixes)
}

TEST(OutputExr, HalfChannelsClampInsteadOfOverflowing) {
    const auto dir = test::scratch_dir("output_exr_clamp");
    FrameImage fb;
    fb.width = 3;
    fb.height = 1;
    fb.channels.push_back({"R", true, {1e6f, -1e6f, NAN}});
    ASSERT_TRUE(write_exr(fb, dir / "c.exr").ok());
    auto r = read_exr(dir / "c.exr");
    ASSERT_TRUE(r.ok());
    EXPECT_FLOAT_EQ(r->channels[0].data[0], 65504.0f);
    EXPECT_FLOAT_EQ(r->channels[0].data[1], -65504.0f);
    EXPECT_FLOAT_EQ(r->channels[0].data[2], 0.0f);
}

TEST(OutputExr, InvalidFramesAreRefusedWithoutWritingAFile) {
    const auto dir = test::scratch_dir("output_exr_invalid");
    FrameImage fb = make_frame(4, 4);
    fb.channels[2].data.pop_back();
    EXPECT_FALSE(write_exr(fb, dir / "bad.exr").ok());
    FrameImage dup = make_frame(4, 4);
    dup.channels[1].name = "R";
    EXPECT_FALSE(write_exr(dup, dir / "bad.exr").ok());
    FrameImage none;
    EXPECT_FALSE(write_exr(none, dir / "bad.exr").ok());
    EXPECT_FALSE(std::filesystem::exists(dir / "bad.exr"));
    EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(OutputExr, ReadingGarbageOrMissingIsAnError) {
    const auto dir = test::scratch_dir("output_exr_garbage");
    EXPECT_FALSE(read_exr(dir / "missing.exr").ok());
    {
        std::FILE* f = std::fopen((dir / "junk.exr").c_str(), "wb");
        ASSERT_NE(f, nullptr);
        const unsigned char magic[8] = {0x76, 0x2f, 0x31, 0x01, 2, 0, 0, 0};
        std::fwrite(magic, 1, sizeof magic, f);
        for (int i = 0; i < 100; ++i) std::fputc(i * 7, f);
        std::fclose(f);
    }
    EXPECT_FALSE(read_exr(dir / "junk.exr").ok());
}

TEST(OutputExr, ReadingOnlySomeChannelsBudgetsOnlyThose) {
    // 4 beauty channels + 60 AOV-like ones: reading the beauty for a thumbnail budgets 4 channels.
    FrameImage fb = make_frame(32, 16);
    for (int i = 0; i < 60; ++i) fb.channels.push_back({"aov" + std::to_string(100 + i), false, std::vector<float>(32 * 16, 1.0f)});
    const auto dir = test::scratch_dir("output_exr_some");
    ASSERT_TRUE(write_exr(fb, dir / "many.exr").ok());
    ExrReadOptions beauty;
    beauty.channels = {"R", "G", "B", "A", "not-there"};
    beauty.max_samples = 4 * 32 * 16;
    auto some = read_exr(dir / "many.exr", beauty);
    ASSERT_TRUE(some.ok()) << some.error().str();
    ASSERT_EQ(some->channels.size(), 4u);
    auto full = read_exr(dir / "many.exr");
    ASSERT_TRUE(full.ok());
    EXPECT_EQ(some->find("R")->data, full->find("R")->data);
    EXPECT_EQ(some->find("aov100"), nullptr);
    ExrReadOptions all;
    all.max_samples = 4 * 32 * 16;  // the same budget for every channel: refused from the header
    auto everything = read_exr(dir / "many.exr", all);
    ASSERT_FALSE(everything.ok());
    EXPECT_NE(everything.error().str().find("EXR too large to read"), std::string::npos);
}

}  // namespace
}  // namespace md3r
