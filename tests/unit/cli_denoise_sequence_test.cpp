// End-to-end tests of `md3render denoise 'in.####.exr' --temporal --out 'out.####.exr'`: a sequence
// with a missing middle frame (the frames around it use the neighbour that exists, the missing one is
// reported and skipped), the ends of the range, the same output for a frame denoised alone (a farm's
// split), and exit status 2 naming the file for a frame of another size or without motion channels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "renderer/output/exr_writer.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

using namespace md3r;

namespace {

namespace fs = std::filesystem;

std::string exe() { return MD3R_EXE; }
std::string bench_still() { return std::string(MD3R_SOURCE_DIR) + "/scenes/bench-still.toml"; }

// Renders bench-still with --denoise at `res` into dir/name.0001.exr and returns its path.
fs::path render(const fs::path& dir, const std::string& name, const std::string& res) {
    auto r = test::run_command(exe() + " render " + bench_still() + " --res " + res +
                               " --spp 4 --denoise --no-report --no-preview --out " +
                               test::shell_quote(dir / (name + ".####.exr")));
    EXPECT_EQ(r.status, 0) << r.err << r.out;
    return dir / (name + ".0001.exr");
}

// A static shot's "sequence" dir/seq.0001.exr ... seq.000<count>.exr: bench-still rendered with
// --denoise, frame f with seed f (different noise, the same image).
bool render_seed_sequence(const fs::path& dir, int count, const std::string& res, int spp) {
    for (int f = 1; f <= count; ++f) {
        auto r = test::run_command(exe() + " render " + bench_still() + " --res " + res + " --spp " + std::to_string(spp) +
                                   " --denoise --no-report --no-preview --set render.seed=" + std::to_string(f) +
                                   " --out " + test::shell_quote(dir / ("s" + std::to_string(f) + ".####.exr")));
        EXPECT_EQ(r.status, 0) << r.err;
        if (r.status != 0) return false;
        fs::rename(dir / ("s" + std::to_string(f) + ".0001.exr"), dir / ("seq.000" + std::to_string(f) + ".exr"));
    }
    return true;
}

test::CommandResult denoise(const fs::path& dir, const std::string& in, const std::string& frames) {
    return test::run_command(exe() + " denoise " + test::shell_quote(dir / in) + " --frames " + frames +
                             " --temporal --threads 2 --out " + test::shell_quote(dir / "dn" / in));
}

std::vector<float> channel(const fs::path& p, const std::string& name) {
    auto img = read_exr(p);
    EXPECT_TRUE(img.ok()) << p;
    if (!img.ok() || !img->find(name)) return {};
    return img->find(name)->data;
}

}  // namespace

TEST(CliDenoiseSequence, MissingMiddleFrameAndRangeEnds) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_denoise_sequence");
    const fs::path one = render(dir, "one", "48x27");
    for (int f : {1, 2, 4}) fs::copy_file(one, dir / ("seq.000" + std::to_string(f) + ".exr"));
    auto r = denoise(dir, "seq.####.exr", "1-4");
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    for (int f : {1, 2, 4}) EXPECT_TRUE(fs::exists(dir / "dn" / ("seq.000" + std::to_string(f) + ".exr"))) << f;
    EXPECT_FALSE(fs::exists(dir / "dn" / "seq.0003.exr"));
    EXPECT_NE(r.err.find("frame 3: " + (dir / "seq.0003.exr").string() + " not on disk, skipped"), std::string::npos)
        << r.err;
    EXPECT_NE(r.out.find("(frame 1, 1 neighbour frame(s): frame 0 not on disk"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("(frame 2, 1 neighbour frame(s): frame 3 not on disk"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("(frame 4, 0 neighbour frame(s): frame 3 not on disk, frame 5 not on disk"),
              std::string::npos) << r.out;
    EXPECT_NE(r.out.find("denoised 3 frame(s) (temporal), 1 missing"), std::string::npos) << r.out;
    const std::vector<float> d2 = channel(dir / "dn" / "seq.0002.exr", "R");
    ASSERT_FALSE(d2.empty());
    for (float v : d2) ASSERT_TRUE(std::isfinite(v));
    EXPECT_EQ(channel(dir / "dn" / "seq.0002.exr", "noisy.R"), channel(one, "noisy.R"));

    // Frame 2 alone (as a farm task would run it) reads the same neighbours: the same output.
    fs::rename(dir / "dn" / "seq.0002.exr", dir / "all.0002.exr");
    auto alone = denoise(dir, "seq.####.exr", "2");
    ASSERT_EQ(alone.status, 0) << alone.err;
    const std::vector<float> a2 = channel(dir / "dn" / "seq.0002.exr", "R");
    ASSERT_EQ(a2.size(), d2.size());
    EXPECT_EQ(0, std::memcmp(a2.data(), d2.data(), a2.size() * sizeof(float)));
}

TEST(CliDenoiseSequence, MismatchedSizeAndMissingMotionAreExitStatus2NamingTheFile) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_denoise_sequence_bad");
    const fs::path big = render(dir, "big", "48x27"), small = render(dir, "small", "32x18");
    fs::copy_file(big, dir / "mix.0001.exr");
    fs::copy_file(small, dir / "mix.0002.exr");
    auto r = denoise(dir, "mix.####.exr", "1-2");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find((dir / "mix.0002.exr").string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("32x18"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "dn" / "mix.0001.exr"));

    auto img = read_exr(big);
    ASSERT_TRUE(img.ok());
    std::erase_if(img->channels, [](const OutputChannel& c) {
        return c.name.rfind("forward.", 0) == 0 || c.name.rfind("backward.", 0) == 0;
    });
    ASSERT_TRUE(write_exr(*img, dir / "still.0001.exr").ok());
    fs::copy_file(dir / "still.0001.exr", dir / "still.0002.exr");
    auto m = denoise(dir, "still.####.exr", "1-2");
    EXPECT_EQ(m.status, 2) << m.err;
    EXPECT_NE(m.err.find((dir / "still.0001.exr").string()), std::string::npos) << m.err;
    EXPECT_NE(m.err.find("missing channel 'forward.u'"), std::string::npos) << m.err;

    auto single = test::run_command(exe() + " denoise " + test::shell_quote(big) + " --temporal --out " +
                                    test::shell_quote(dir / "x.exr"));
    EXPECT_EQ(single.status, 2) << single.err;
    EXPECT_NE(single.err.find("frame pattern"), std::string::npos) << single.err;
}

// --temporal-radius 2 takes a 5x5 window of each neighbour instead of 3x3: it changes the output,
// and on a static shot with different noise per frame the middle frame's denoised output moves less
// against its neighbours' than the frames denoised one by one (by render --denoise) do. Without
// --temporal it is a usage error.
TEST(CliDenoiseSequence, WiderTemporalRadiusTakesEffectAndFlickersLessThanPerFrame) {
    MD3R_REQUIRE_BASEOA();
    constexpr int kW = 128, kH = 72;
    auto dir = test::scratch_dir("cli_denoise_radius");
    ASSERT_TRUE(render_seed_sequence(dir, 3, "128x72", 16));
    auto flicker = [&](const std::string& radius) {  // radius "": the input frames, denoised one by one
        const fs::path out = radius.empty() ? dir : dir / ("r" + radius);
        if (!radius.empty()) {
            auto r = test::run_command(exe() + " denoise " + test::shell_quote(dir / "seq.####.exr") + " --temporal" +
                                       " --temporal-radius " + radius + " --threads 2 --out " +
                                       test::shell_quote(out / "seq.####.exr"));
            EXPECT_EQ(r.status, 0) << r.err;
        }
        const auto a = channel(out / "seq.0001.exr", "G"), b = channel(out / "seq.0002.exr", "G"),
                   c = channel(out / "seq.0003.exr", "G");
        // Over the ground's interior (albedo exactly the ground's 0.5 at the pixel and its four
        // neighbours): the edges keep their noise whatever the radius (docs/decisions/denoiser.md).
        const auto albedo = channel(dir / "seq.0002.exr", "albedo.G");
        double sum = 0.0;
        size_t n = 0;
        for (int y = 1; y + 1 < kH; ++y)
            for (int x = 1; x + 1 < kW; ++x) {
                const size_t i = static_cast<size_t>(y) * kW + x;
                bool ground = true;
                for (size_t j : {i, i - 1, i + 1, i - kW, i + kW}) ground = ground && j < albedo.size() && albedo[j] == 0.5f;
                if (!ground || i >= b.size()) continue;
                sum += (b[i] - a[i]) * (b[i] - a[i]) + (c[i] - b[i]) * (c[i] - b[i]);
                n += 2;
            }
        EXPECT_GT(n, static_cast<size_t>(kW * kH));  // the ground is most of the frame
        return n ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
    };
    const double alone = flicker(""), r1 = flicker("1"), r2 = flicker("2");
    std::printf("consecutive-frame RMS: frames alone %.5f, radius 1 %.5f, radius 2 %.5f (%.2fx alone)\n", alone, r1,
                r2, r2 / alone);
    EXPECT_GT(r1, 0.0);
    EXPECT_NE(r1, r2) << "the radius must change the output";
    EXPECT_LT(r2, 0.75 * alone);  // measured 0.56x
    auto bad = test::run_command(exe() + " denoise " + test::shell_quote(dir / "seq.####.exr") +
                                 " --temporal-radius 2 --out " + test::shell_quote(dir / "x.####.exr"));
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("--temporal-radius needs --temporal"), std::string::npos) << bad.err;
}

// --temporal-frames 2 takes the two frames on each side: the middle frame of five uses four
// neighbours and its output changes; at the ends the frames that exist are used, the others named.
// Without --temporal it is a usage error.
TEST(CliDenoiseSequence, MoreTemporalFramesTakeEffect) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_denoise_frames");
    ASSERT_TRUE(render_seed_sequence(dir, 5, "48x27", 4));
    auto run = [&](const std::string& frames, const std::string& sub) {
        return test::run_command(exe() + " denoise " + test::shell_quote(dir / "seq.####.exr") + " --frames 1-5" +
                                 " --temporal --temporal-frames " + frames + " --threads 2 --out " +
                                 test::shell_quote(dir / sub / "seq.####.exr"));
    };
    auto one = run("1", "f1"), two = run("2", "f2");
    ASSERT_EQ(one.status, 0) << one.err;
    ASSERT_EQ(two.status, 0) << two.err;
    EXPECT_NE(two.out.find("(frame 3, 4 neighbour frame(s)"), std::string::npos) << two.out;
    EXPECT_NE(two.out.find("(frame 1, 2 neighbour frame(s): frame 0 not on disk"), std::string::npos) << two.out;
    EXPECT_NE(one.out.find("(frame 3, 2 neighbour frame(s)"), std::string::npos) << one.out;
    const auto a = channel(dir / "f1" / "seq.0003.exr", "R"), b = channel(dir / "f2" / "seq.0003.exr", "R");
    ASSERT_EQ(a.size(), b.size());
    ASSERT_FALSE(a.empty());
    EXPECT_NE(a, b) << "the further neighbours must change the output";
    for (float v : b) ASSERT_TRUE(std::isfinite(v));
    auto bad = test::run_command(exe() + " denoise " + test::shell_quote(dir / "seq.####.exr") +
                                 " --temporal-frames 2 --out " + test::shell_quote(dir / "x.####.exr"));
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("--temporal-frames needs --temporal"), std::string::npos) << bad.err;
}
