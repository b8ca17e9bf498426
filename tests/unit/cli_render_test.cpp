// End-to-end tests of `md3render render` on the example scenes (tiny resolutions and spp), and of
// the shot assembly: timelines, look-at tags, motion-blur stills.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "loaders/scene/scene_parser.h"
#include "renderer/anim/character_frame.h"
#include "renderer/shot/shot.h"
#include "renderer/output/exr_writer.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

using namespace md3r;

namespace {
std::string exe() { return MD3R_EXE; }
std::string scenes() { return std::string(MD3R_SOURCE_DIR) + "/scenes/"; }

const OutputChannel& channel(const FrameImage& img, const std::string& name) {
    const OutputChannel* c = img.find(name);
    EXPECT_NE(c, nullptr) << name;
    static OutputChannel empty;
    return c ? *c : empty;
}
// Mean of a channel over the central quarter of the image.
float centre_mean(const FrameImage& img, const std::string& name) {
    const auto& c = channel(img, name);
    double sum = 0;
    int n = 0;
    for (int y = img.height / 4; y < 3 * img.height / 4; ++y)
        for (int x = img.width / 4; x < 3 * img.width / 4; ++x, ++n) sum += c.data[y * img.width + x];
    return n ? static_cast<float>(sum / n) : 0.0f;
}
}  // namespace

TEST(CliRender, TurntableRendersEveryFrameAndTheCharacterStaysInFrame) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_turntable");
    auto r = test::run_command(exe() + " render " + scenes() + "turntable.toml --res 40x30 --spp 1 --set render.max_depth=2 --out " +
                               (dir / "tt.####.exr").string());
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("48 rendered"), std::string::npos) << r.out;
    std::vector<FrameImage> frames;
    for (int f = 1; f <= 48; ++f) {
        char name[32];
        std::snprintf(name, sizeof name, "tt.%04d.exr", f);
        auto img = read_exr(dir / name);
        ASSERT_TRUE(img.ok()) << img.error().str();
        EXPECT_EQ(img->width, 40);
        EXPECT_GT(centre_mean(*img, "A"), 0.05f) << "character left the frame at " << f;
        ASSERT_NE(img->find("Z"), nullptr);
        ASSERT_NE(img->find("forward.u"), nullptr);
        ASSERT_NE(img->find("backward.v"), nullptr);
        EXPECT_TRUE(std::filesystem::exists(dir / (std::string(name).substr(0, 7) + ".png")));
        frames.push_back(std::move(*img));
    }
    for (int f = 1; f < 48; ++f) EXPECT_NE(channel(frames[f], "R").data, channel(frames[f - 1], "R").data) << f;
}

TEST(CliRender, MotionBlurStillHasIntermediateAlphaAndAClosedShutterMatchesK1) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_mblur");
    auto render = [&](const std::string& name, const std::string& sets) {
        auto r = test::run_command(exe() + " render " + scenes() + "motion-blur-still.toml --res 160x120 --spp 16 --no-preview " +
                                   "--set render.max_depth=1 --set render.filter=box --set render.filter_radius=0.5 " +
                                   "--set ground.enabled=false " + sets + " --out " + (dir / (name + ".####.exr")).string());
        EXPECT_EQ(r.status, 0) << r.err;
        auto img = read_exr(dir / (name + ".0012.exr"));
        EXPECT_TRUE(img.ok());
        return img.ok() ? std::move(*img) : FrameImage{};
    };
    FrameImage k1 = render("k1", "--set camera.time_samples=1");
    FrameImage k9 = render("k9", "--set camera.time_samples=9");
    FrameImage closed = render("closed", "--set camera.time_samples=9 --set 'camera.shutter=[0.0, 0.0]'");
    auto partial = [&](const FrameImage& img) {
        int n = 0;
        for (float a : channel(img, "A").data) n += a > 0.1f && a < 0.9f;
        return n;
    };
    const int p1 = partial(k1), p9 = partial(k9);
    std::printf("pixels with partial alpha: K=1 %d, K=9 %d\n", p1, p9);
    // Measured 2.2x at this size; the silhouette edges alone give K = 1 its partial pixels.
    EXPECT_GT(p9, p1 + p1 / 3);
    // A zero-length shutter samples the frame centre only: the same pixels as K = 1.
    EXPECT_EQ(channel(closed, "A").data, channel(k1, "A").data);
    EXPECT_EQ(channel(closed, "R").data, channel(k1, "R").data);
    // Motion vectors are non-zero where the limbs move.
    float max_motion = 0;
    for (float m : channel(k9, "forward.u").data) max_motion = std::max(max_motion, std::abs(m));
    EXPECT_GT(max_motion, 0.5f);
}

TEST(CliRender, SceneErrorsAreLocatedAndExitTwo) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_scene_errors");
    std::ofstream(dir / "shot.toml") << "[camera]\nposition = [0, 1, 3]\nlook_at = [0, 1, 0]\n\n[[character]]\nname = \"a\"\n"
                                        "model = \"sergei\"\n  [[character.track]]\n  at = 0.0\n  legs = \"LEGS_RUNN\"\n";
    auto r = test::run_command(exe() + " render " + (dir / "shot.toml").string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("shot.toml:10:10: unknown animation 'LEGS_RUNN' (did you mean LEGS_RUN?)"), std::string::npos) << r.err;
}

TEST(ShotAssembly, LookAtATagAimsAtTheTagsWorldPositionAtThatTime) {
    MD3R_REQUIRE_BASEOA();
    std::string text =
        "[frames]\nrange = \"1-24\"\n[camera]\nposition = [2, 1, 3]\nlook_at = \"s:tag_head\"\n"
        "[[character]]\nname = \"s\"\nmodel = \"sergei\"\n  [[character.track]]\n  at = 0.0\n  legs = \"LEGS_RUN\"\n"
        "  torso = \"TORSO_STAND\"\n";
    auto desc = parse_scene(text, "t.toml", std::filesystem::temp_directory_path());
    ASSERT_TRUE(desc.ok()) << desc.error().str();
    std::vector<Error> errors;
    auto shot = build_shot(*desc, errors);
    ASSERT_TRUE(errors.empty()) << errors.front().str();
    const CharacterRig& rig = shot->state->characters().front()->rig;
    vec3 prev(0.0f);
    for (double f : {1.0, 5.5, 12.0}) {
        vec3 tag;
        ASSERT_TRUE(tag_world_position(rig, "tag_head", shot->clock.ms(f), tag));
        vec3 aim = shot->camera_at(f).pose.look_at;
        EXPECT_LT(glm::distance(aim, tag), 1e-5f);
        EXPECT_GT(tag.y, 1.0f);  // a head is above a metre
        if (f > 1.0) {
            EXPECT_GT(glm::distance(tag, prev), 1e-4f);  // running: the head moves
        }
        prev = tag;
    }
}

TEST(CliRender, DuelWithWeaponsPropKeyedCameraAndDepthOfFieldRenders) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_duel");
    // The scene's prop path is relative to the scene folder: render a copy of the scene next to the prop.
    std::filesystem::create_directories(dir / "props");
    std::filesystem::copy_file(scenes() + "duel.toml", dir / "duel.toml");
    auto p = test::run_command(exe() + " make-prop crate " + (dir / "props" / "crate.glb").string());
    ASSERT_EQ(p.status, 0) << p.err;
    auto r = test::run_command(exe() + " render " + (dir / "duel.toml").string() +
                               " --frames 1,12,24 --res 64x36 --spp 2 --set render.max_depth=2 --out " +
                               (dir / "d.####.exr").string());
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    for (int f : {1, 12, 24}) {
        char name[32];
        std::snprintf(name, sizeof name, "d.%04d.exr", f);
        auto img = read_exr(dir / name);
        ASSERT_TRUE(img.ok()) << img.error().str();
        // Objects: two characters (ids 1, 2), the ground (1001) and the crate (2001) are all visible somewhere.
        std::set<int> ids;
        for (float v : channel(*img, "id.object").data) ids.insert(static_cast<int>(v));
        EXPECT_TRUE(ids.count(1) && ids.count(2)) << "frame " << f;
        if (f == 1) {
            EXPECT_TRUE(ids.count(2001)) << "the crate is in view at frame 1";
        }
    }
}
