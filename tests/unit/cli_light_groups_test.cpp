// tests/unit/cli_light_groups_test.cpp — light groups through `md3render render`: light.group and
// material.group become lightgroup_<name>.R/G/B float channels (default first, then file order)
// that sum to the beauty (here read back from the EXR, so up to the beauty's half rounding).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "renderer/output/exr_writer.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

using namespace md3r;

namespace {
std::string exe() { return MD3R_EXE; }

const char* kScene = R"([render]
resolution = [40, 30]
spp = 4
max_depth = 3

[camera]
position = [0.0, 1.2, 3.2]
look_at = [0.0, 0.9, 0.0]

[[character]]
name = "sergei"
model = "sergei"

[[light]]
type = "environment"
color = [0.4, 0.45, 0.55]

[[light]]
type = "sun"
direction = [0.5, 0.9, 0.6]
intensity = 2.5
group = "key"

[[light]]
type = "sphere"
position = [-2.0, 2.0, -2.0]
radius = 0.4
intensity = 6.0
group = "rim"

[[material]]
character = "sergei"
surface = "*"
emission = [0.05, 0.02, 0.01]
group = "glow"
)";
}  // namespace

TEST(CliLightGroups, GroupChannelsSumToTheBeauty) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_light_groups");
    std::ofstream(dir / "shot.toml") << kScene;
    auto r = test::run_command(exe() + " render " + (dir / "shot.toml").string() + " --no-preview --out " +
                               (dir / "g.####.exr").string());
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    auto img = read_exr(dir / "g.0001.exr");
    ASSERT_TRUE(img.ok()) << img.error().str();
    const char* groups[] = {"default", "key", "rim", "glow"};
    for (const char* c : {"R", "G", "B"}) {
        const OutputChannel* beauty = img->find(c);
        ASSERT_NE(beauty, nullptr);
        std::vector<double> sum(beauty->data.size(), 0.0);
        for (const char* g : groups) {
            const OutputChannel* ch = img->find(std::string("lightgroup_") + g + "." + c);
            ASSERT_NE(ch, nullptr) << g << "." << c;
            EXPECT_FALSE(ch->half);
            double total = 0.0;
            for (size_t i = 0; i < sum.size(); ++i) {
                sum[i] += ch->data[i];
                total += ch->data[i];
            }
            EXPECT_GT(total, 0.0) << g << "." << c << " is empty";
        }
        for (size_t i = 0; i < sum.size(); ++i)
            ASSERT_NEAR(sum[i], beauty->data[i], 1e-3 * std::abs(sum[i]) + 1e-4) << c << " pixel " << i;  // half beauty
    }
}
