// Motion vectors of whole shots (docs/aovs.md): the per-frame step gives every frame the previous
// and the next frame's camera and character poses, and the rendered forward / backward vectors of
// consecutive frames lead to each other's pixels, with an instantaneous shutter too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <vector>

#include "loaders/scene/scene_parser.h"
#include "renderer/output/exr_writer.h"
#include "renderer/shot/shot.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

using namespace md3r;

namespace {

// A running character on an orbiting camera with an instantaneous shutter.
const char* kOrbitScene =
    "[render]\nresolution = [80, 60]\nspp = 1\nmax_depth = 1\n"
    "[frames]\nrange = \"1-12\"\nfps = 24\n"
    "[camera]\nfov = 40\nshutter = [0.0, 0.0]\ntime_samples = 1\n"
    "[camera.turntable]\ntarget = [0.0, 0.8, 0.0]\nradius = 3.6\nheight = 0.5\nturns = 1\n"
    "[[character]]\nname = \"s\"\nmodel = \"sergei\"\n  [[character.track]]\n  at = 0.0\n  legs = \"LEGS_RUN\"\n"
    "  torso = \"TORSO_STAND\"\n";

bool same(const CameraPose& a, const CameraPose& b) {
    return a.position == b.position && a.look_at == b.look_at && a.up == b.up && a.fov_y_deg == b.fov_y_deg;
}

}  // namespace

TEST(ShotMotion, FrameNeighboursAreTheAdjacentFramesPoses) {
    MD3R_REQUIRE_BASEOA();
    auto desc = parse_scene(kOrbitScene, "orbit.toml", std::filesystem::temp_directory_path());
    ASSERT_TRUE(desc.ok()) << desc.error().str();
    std::vector<Error> errors;
    auto shot = build_shot(*desc, errors);
    ASSERT_TRUE(errors.empty()) << errors.front().str();
    const auto& surfaces = shot->state->characters().front()->meshes.surfaces;
    // Frame 5's neighbours (camera poses and every mesh's positions) ...
    ASSERT_TRUE(prepare_frame(*shot, 5).ok());
    const Camera& cam = shot->state->scene().camera;
    ASSERT_TRUE(cam.neighbour_poses.has_value());
    const std::array<CameraPose, 2> neighbours = *cam.neighbour_poses;
    std::vector<std::array<std::vector<float>, 2>> frame_positions;
    for (const auto& b : surfaces) {
        ASSERT_TRUE(b.mesh->moves_between_frames());
        frame_positions.push_back(b.mesh->frame_positions);
    }
    // ... are exactly what frames 4 and 6 render.
    for (int which = 0; which < 2; ++which) {
        ASSERT_TRUE(prepare_frame(*shot, which == 0 ? 4 : 6).ok());
        ASSERT_EQ(cam.poses.size(), 1u);
        EXPECT_TRUE(same(cam.poses[0], neighbours[which])) << which;
        size_t moved = 0;
        for (size_t i = 0; i < surfaces.size(); ++i) {
            const std::vector<float>& now = surfaces[i].mesh->positions[0];
            EXPECT_EQ(now, frame_positions[i][which]) << "surface " << i << " neighbour " << which;
            moved += now != frame_positions[i][1 - which];
        }
        EXPECT_GT(moved, 0u) << "the running legs must move between frames";
    }
}

TEST(ShotMotion, AFramedCamerasNeighboursAreTheAdjacentFramesFraming) {
    // The three-quarter view `preview` builds follows the running character's bounds, so it moves
    // between frames; its neighbour poses must be what frames 4 and 6 frame, not this frame's.
    MD3R_REQUIRE_BASEOA();
    auto desc = parse_scene(kOrbitScene, "orbit.toml", std::filesystem::temp_directory_path());
    ASSERT_TRUE(desc.ok()) << desc.error().str();
    desc->camera.mode = SceneCameraMode::Framed;
    std::vector<Error> errors;
    auto shot = build_shot(*desc, errors);
    ASSERT_TRUE(errors.empty()) << errors.front().str();
    ASSERT_TRUE(prepare_frame(*shot, 5).ok());
    const Camera& cam = shot->state->scene().camera;
    ASSERT_TRUE(cam.neighbour_poses.has_value());
    const std::array<CameraPose, 2> neighbours = *cam.neighbour_poses;
    const CameraPose here = cam.poses.at(0);
    for (int which = 0; which < 2; ++which) {
        ASSERT_TRUE(prepare_frame(*shot, which == 0 ? 4 : 6).ok());
        EXPECT_TRUE(same(cam.poses.at(0), neighbours[which])) << which;
        EXPECT_FALSE(same(here, neighbours[which])) << which;  // the framing moved
    }
}

namespace {

// Renders frames 5 and 6 of the orbit (with `sets`) and checks that on the static ground frame 5's
// forward vectors and frame 6's backward vectors lead to each other's pixels: the median round-trip
// error below rt_limit and its mean below mean_limit, both as fractions of the median motion.
void check_round_trip(const std::string& name, const std::string& sets, float rt_limit, float mean_limit) {
    auto dir = test::scratch_dir("shot_motion_" + name);
    std::ofstream(dir / "orbit.toml") << kOrbitScene;
    auto r = test::run_command(std::string(MD3R_EXE) + " render " + (dir / "orbit.toml").string() +
                               " --frames 5-6 --no-preview --set 'output.aovs=[\"depth\", \"id\", \"motion\"]' " + sets +
                               " --out " + (dir / "o.####.exr").string());
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    auto f5 = read_exr(dir / "o.0005.exr"), f6 = read_exr(dir / "o.0006.exr");
    ASSERT_TRUE(f5.ok() && f6.ok());
    const int W = f5->width, H = f5->height;
    auto ch = [](const FrameImage& img, const char* c) { return img.find(c)->data; };
    const auto fu = ch(*f5, "forward.u"), fv = ch(*f5, "forward.v"), bu = ch(*f6, "backward.u"), bv = ch(*f6, "backward.v");
    const auto id5 = ch(*f5, "id.object"), id6 = ch(*f6, "id.object");
    // Ground pixels (id 1000 + 1): the point under pixel p of frame 5 is at p + forward in frame 6,
    // whose backward vector leads back. The round trip is exact up to where in their pixels the
    // two frames' nearest-centre samples fell (1 spp) times the field's gradient.
    std::vector<float> moved, round_trip;
    double mean_u = 0.0, mean_v = 0.0;  // of the round trip: no systematic offset
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const size_t i = static_cast<size_t>(y) * W + x;
            if (id5[i] != 1001.0f) continue;
            const int x6 = static_cast<int>(std::floor(x + 0.5f + fu[i])), y6 = static_cast<int>(std::floor(y + 0.5f - fv[i]));
            if (x6 < 0 || y6 < 0 || x6 >= W || y6 >= H) continue;
            const size_t j = static_cast<size_t>(y6) * W + x6;
            if (id6[j] != 1001.0f) continue;
            moved.push_back(std::hypot(fu[i], fv[i]));
            round_trip.push_back(std::hypot(fu[i] + bu[j], fv[i] + bv[j]));
            mean_u += fu[i] + bu[j];
            mean_v += fv[i] + bv[j];
        }
    ASSERT_GT(moved.size(), static_cast<size_t>(W * H / 10));
    auto median = [](std::vector<float> v) {
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        return v[v.size() / 2];
    };
    const float m = median(moved), rt = median(round_trip);
    mean_u /= static_cast<double>(moved.size());
    mean_v /= static_cast<double>(moved.size());
    std::printf("%s: ground pixels %zu, median motion %.3f px, median round-trip error %.4f px, mean (%.4f, %.4f)\n",
                name.c_str(), moved.size(), m, rt, mean_u, mean_v);
    EXPECT_GT(m, 1.0f) << "the orbiting camera moves the ground on film";
    EXPECT_LT(rt, rt_limit * m) << name;
    EXPECT_LT(std::abs(mean_u), mean_limit * m) << name;
    EXPECT_LT(std::abs(mean_v), mean_limit * m) << name;
}

}  // namespace

TEST(ShotMotion, ForwardOfOneFrameAndBackwardOfTheNextCancel) {
    MD3R_REQUIRE_BASEOA();
    // Measured: 0.77 px of 11.5 px, mean (0.069, 0.010) px (at 64 spp 0.39 px, mean (0.013, 0.000)).
    check_round_trip("instantaneous", "", 0.1f, 0.02f);
    // With a blurring shutter a pixel's nearest-centre sample sees a point that is up to a quarter
    // frame's motion away from the pixel at the shutter centre, so the fields are compared at points
    // further apart. Measured: 1.17 px of 11.4 px, mean (-0.004, 0.201) px; vectors taken from the
    // sample's own time instead of the shutter centre: 1.95 px.
    check_round_trip("shutter", "--set 'camera.shutter=[-0.25, 0.25]' --set camera.time_samples=2", 0.14f, 0.03f);
}
