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
