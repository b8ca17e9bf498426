// Tests for renderer/camera/camera_path: keyed paths pass through their keys, turntables stay on
// their circle at the right angles, moving targets are followed.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/camera/camera_path.h"

using namespace md3r;

namespace {
AimPoint point(vec3 p) { return AimPoint::fixed(p); }
// Source 0 moves along +X, one metre per frame.
struct MovingSource final : AimSources {
    vec3 aim_position(int, double f) const override { return vec3(static_cast<float>(f), 1, 0); }
};
void expect_vec(const vec3& a, const vec3& b, float eps = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}
}  // namespace

TEST(CameraPath, KeyedPathPassesThroughEveryKeyForBothInterpolations) {
    std::vector<CameraKey> keys = {{1, {0, 1, 5}, point({0, 1, 0}), 40, 0, 0},
                                   {10, {4, 2, 3}, point({0, 1, 0}), 30, 0, 0},
                                   {20, {-3, 1, 4}, point({1, 1, 0}), 50, 0, 0}};
    for (auto interp : {CameraPath::Interp::Linear, CameraPath::Interp::CatmullRom}) {
        CameraPath p = CameraPath::keyed(keys, interp);
        for (const auto& k : keys) {
            CameraState s = p.at(k.frame);
            expect_vec(s.pose.position, k.position);
            EXPECT_NEAR(s.pose.fov_y_deg, k.fov_deg, 1e-4f);
            expect_vec(s.pose.look_at, k.look_at->point);
        }
        // Outside the keys the path holds the end keys.
        expect_vec(p.at(-5).pose.position, keys.front().position);
        expect_vec(p.at(99).pose.position, keys.back().position);
    }
    // Linear: half-way between keys 1 and 2 is the midpoint; Catmull-Rom bends away from it.
    CameraPath lin = CameraPath::keyed(keys, CameraPath::Interp::Linear);
    expect_vec(lin.at(5.5).pose.position, vec3(2, 1.5f, 4));
    CameraPath cr = CameraPath::keyed(keys, CameraPath::Interp::CatmullRom);
    EXPECT_GT(glm::distance(cr.at(15).pose.position, lin.at(15).pose.position), 1e-3f);
}

TEST(CameraPath, SmoothFovHasZeroSlopeAtKeys) {
    std::vector<CameraKey> keys = {{0, {0, 0, 5}, point({0, 0, 0}), 30, 0, 0}, {10, {0, 0, 5}, point({0, 0, 0}), 50, 0, 0}};
    CameraPath p = CameraPath::keyed(keys, CameraPath::Interp::Linear);
    EXPECT_NEAR(p.at(5).pose.fov_y_deg, 40.0f, 1e-4f);
    EXPECT_LT(p.at(0.1).pose.fov_y_deg - 30.0f, 0.01f);  // smoothstep: slope 0 at the key
}

TEST(Turntable, PositionsLieOnTheCircleAtTheRightAngles) {
    Turntable t;
    t.target = point({1, 2, 3});
    t.radius = 4;
    t.height = 0.5f;
    t.turns = 1;
    t.start_angle_deg = 0;
    t.start_frame = 1;
    t.end_frame = 48;
    CameraPath p = CameraPath::orbit(t, 35);
    for (int f = 1; f <= 48; ++f) {
        CameraState s = p.at(f);
        vec3 d = s.pose.position - vec3(1, 2, 3);
        EXPECT_NEAR(std::hypot(d.x, d.z), 4.0f, 1e-4f);
        EXPECT_NEAR(d.y, 0.5f, 1e-5f);
        double expected = 360.0 * (f - 1) / 48.0;
        double got = glm::degrees(std::atan2(d.x, d.z));
        if (got < 0) got += 360.0;
        EXPECT_NEAR(got, expected, 1e-3) << f;
        expect_vec(s.pose.look_at, vec3(1, 2, 3));
    }
    // 48 frames make exactly one turn: frame 49 would be frame 1 again.
    expect_vec(p.at(49).pose.position, p.at(1).pose.position, 1e-4f);
}

TEST(CameraPath, LookAtAMovingTargetFollowsItAtEachTime) {
    const MovingSource sources;
    CameraPath p = CameraPath::fixed({0, 1, 5}, AimPoint::moving(0), 40);
    for (double f : {0.0, 2.5, 7.0}) expect_vec(p.at(f, &sources).pose.look_at, vec3(static_cast<float>(f), 1, 0));
    // Auto focus: distance to the look-at point.
    EXPECT_NEAR(p.at(0, &sources).focus_distance, 5.0f, 1e-5f);
}
