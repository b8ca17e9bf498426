// Tests for renderer/anim/character_pose and surface_vertices: the tag chain and world vertices,
// on small models built by hand (plain Md3Model data, no files).
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/anim/character_pose.h"
#include "renderer/anim/surface_vertices.h"

using namespace md3r;

namespace {
Md3Tag make_tag(const char* name, vec3 origin, vec3 x, vec3 y, vec3 z) {
    Md3Tag t;
    t.name = name;
    t.origin = origin;
    t.axis[0] = x;
    t.axis[1] = y;
    t.axis[2] = z;
    return t;
}
// A model with `frames` frames and one tag per frame given by f(frame).
template <class F>
Md3Model tag_model(int frames, const char* name, F f) {
    Md3Model m;
    m.num_frames = frames;
    m.num_tags = 1;
    m.frames.resize(frames);
    for (int i = 0; i < frames; ++i) {
        Md3Tag t = f(i);
        t.name = name;
        m.tags.push_back(t);
    }
    return m;
}
Md3Tag identity_tag() { return make_tag("", vec3(0), {1, 0, 0}, {0, 1, 0}, {0, 0, 1}); }
void expect_vec(const vec3& a, const vec3& b, float eps = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}
void expect_orthonormal(const Orientation& o, float eps = 1e-5f) {
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(glm::length(o.axis[i]), 1.0f, eps);
        for (int j = i + 1; j < 3; ++j) EXPECT_NEAR(glm::dot(o.axis[i], o.axis[j]), 0.0f, eps);
    }
    EXPECT_NEAR(glm::dot(glm::cross(o.axis[0], o.axis[1]), o.axis[2]), 1.0f, eps);
}
}  // namespace

TEST(CharacterPose, IdentityTagsMakePartsCoincide) {
    Md3Model lower = tag_model(1, "tag_torso", [](int) { return identity_tag(); });
    Md3Model upper = tag_model(1, "tag_head", [](int) { return identity_tag(); });
    Md3Model head;
    head.num_frames = 1;
    CharacterPose p = evaluate_pose({&lower, &upper, &head}, {}, {});
    for (PartId id : {PartId::Lower, PartId::Upper, PartId::Head}) {
        ASSERT_TRUE(p[id].present);
        expect_vec(p[id].orient.origin, vec3(0));
        expect_vec(p[id].orient.apply(vec3(1, 2, 3)), vec3(1, 2, 3));
    }
}

TEST(CharacterPose, RotatedTorsoTagPlacesHeadAsComputedByHand) {
    // tag_torso: 10 units up, rotated +90 deg about Z (forward -> +Y, left -> -X).
    Md3Model lower = tag_model(1, "tag_torso", [](int) {
        return make_tag("", {0, 0, 10}, {0, 1, 0}, {-1, 0, 0}, {0, 0, 1});
    });
    // tag_head: 5 units forward of the torso origin.
    Md3Model upper = tag_model(1, "tag_head", [](int) { return make_tag("", {5, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}); });
    Md3Model head;
    head.num_frames = 1;
    CharacterPose p = evaluate_pose({&lower, &upper, &head}, {}, {});
    expect_vec(p[PartId::Head].orient.origin, vec3(0, 5, 10));
    // A point 1 unit forward of the head lands 6 units along +Y.
    expect_vec(p[PartId::Head].orient.apply(vec3(1, 0, 0)), vec3(0, 6, 10));
}

TEST(CharacterPose, InterpolatedTagAxesAreOrthonormal) {
    // Frame 0: identity; frame 1: 90 deg about Z. Half-way the raw lerp is not orthonormal.
    Md3Model lower = tag_model(2, "tag_torso", [](int f) {
        return f == 0 ? identity_tag() : make_tag("", {0, 0, 4}, {0, 1, 0}, {-1, 0, 0}, {0, 0, 1});
    });
    Md3Model upper = tag_model(1, "tag_head", [](int) { return identity_tag(); });
    for (float a : {0.1f, 0.5f, 0.9f}) {
        CharacterPose p = evaluate_pose({&lower, &upper, nullptr}, {0, 1, a}, {});
        expect_orthonormal(p[PartId::Upper].orient);
        EXPECT_NEAR(p[PartId::Upper].orient.origin.z, 4.0f * a, 1e-5f);
    }
}

TEST(CharacterPose, ScaledTagDoesNotScaleTheHead) {
    Md3Model lower = tag_model(1, "tag_torso", [](int) { return identity_tag(); });
    Md3Model upper = tag_model(1, "tag_head", [](int) {
        return make_tag("", {0, 0, 20}, {30.193f, 0, 0}, {0, 30.193f, 0}, {0, 0, 30.193f});
    });
    Md3Model head;
    head.num_frames = 1;
    CharacterPose p = evaluate_pose({&lower, &upper, &head}, {}, {});
    expect_orthonormal(p[PartId::Head].orient);
    expect_vec(p[PartId::Head].orient.apply(vec3(0, 0, 1)), vec3(0, 0, 21));
}

TEST(CharacterPose, MissingTagFallsBackToParentOriginAndOutOfRangeFramesToZero) {
    Md3Model lower = tag_model(3, "tag_other", [](int) { return make_tag("", {1, 2, 3}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}); });
    Md3Model upper;
    upper.num_frames = 1;
    CharacterPose p = evaluate_pose({&lower, &upper, nullptr}, {1, 7, 0.5f}, {});
    expect_vec(p[PartId::Upper].orient.origin, vec3(0));
    EXPECT_EQ(p[PartId::Lower].blend, (FrameBlend{0, 0, 0.0f}));
}

TEST(Placement, FeetOnTheFloorFacingWorldPlusZAtYawZero) {
    mat4 m = placement_matrix({vec3(1, 0, 2), 0.0f, 1.0f});
    // The entity origin is 24 units above the floor; a point 24 units below it is at the floor.
    expect_vec(vec3(m * vec4(0, 0, -24, 1)), vec3(1, 0, 2));
    expect_vec(vec3(m * vec4(0, 0, 0, 1)), vec3(1, 24 * kQuakeUnit, 2));
    expect_vec(vec3(m * vec4(10, 0, 0, 0)), vec3(0, 0, 10 * kQuakeUnit));
    // Yaw 90: forward turns to the character's old left, world +X.
    mat4 r = placement_matrix({vec3(0), 90.0f, 2.0f});
    expect_vec(vec3(r * vec4(10, 0, 0, 0)), vec3(20 * kQuakeUnit, 0, 0));
}

TEST(SurfaceVertices, LerpsPositionsAndNormalsThenTransforms) {
    Md3Surface s;
    s.name = "s";
    s.num_frames = 2;
    s.num_verts = 3;
    s.triangles = {{0, 1, 2}};
    s.st = {{0, 0}, {1, 0}, {0, 1}};
    s.xyz = {{{0, 0, 0}}, {{64, 0, 0}}, {{0, 64, 0}}, {{0, 0, 128}}, {{64, 0, 128}}, {{0, 64, 128}}};
    s.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}};
    TriangleMesh mesh;
    init_surface_mesh(s, 2, mesh);
    ASSERT_EQ(mesh.num_triangles(), 1u);
    ASSERT_EQ(mesh.positions[0].size(), 3u * 3u + 1u);  // padded by one float
    mat4 to_world = glm::translate(mat4(1.0f), vec3(0, 0, 5));
    write_surface_vertices(s, {0, 1, 0.5f}, to_world, 1, mesh);
    expect_vec(mesh.position(1, 1), vec3(1, 0, 6));  // x = 64/64, z = lerp(0, 2) + 5
    expect_vec(mesh.normals[1][0], glm::normalize(vec3(0.5f, 0, 0.5f)));
}

TEST(SurfaceVertices, CubicInterpolationHitsKeyframesExactlyAndCurvesBetween) {
    Md3Surface s;
    s.num_frames = 4;
    s.num_verts = 1;
    s.triangles = {};
    // x = 0, 1, 4, 9 units (a parabola in time): linear lerp cuts the corner, Catmull-Rom does not.
    s.xyz = {{{0, 0, 0}}, {{64, 0, 0}}, {{256, 0, 0}}, {{576, 0, 0}}};
    s.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    TriangleMesh mesh;
    init_surface_mesh(s, 1, mesh);
    auto x_at = [&](float alpha, bool cubic) {
        FrameBlend b{1, 2, alpha};
        b.frame_before = 0;
        b.frame_after = 3;
        write_surface_vertices(s, b, mat4(1.0f), 0, mesh, cubic);
        return mesh.position(0, 0).x;
    };
    EXPECT_FLOAT_EQ(x_at(0.0f, true), 1.0f);
    EXPECT_FLOAT_EQ(x_at(1.0f, true), 4.0f);
    EXPECT_FLOAT_EQ(x_at(0.5f, false), 2.5f);
    // Uniform Catmull-Rom of a parabola at the midpoint: exactly 2.25 = 1.5^2.
    EXPECT_NEAR(x_at(0.5f, true), 2.25f, 1e-5f);
}

TEST(AnimClock, BlendCarriesSequenceNeighboursForCubic) {
    AnimTiming t;
    t.first_frame = 10;
    t.num_frames = 5;
    t.loop_frames = 5;
    t.frame_lerp_ms = 100;
    t.initial_lerp_ms = 100;
    FrameBlend b = evaluate_animation({t, 0.0, 1.0}, 550.0, std::nullopt);  // 14 -> 10 (wrap)
    EXPECT_EQ(b.frame_before, 13);
    EXPECT_EQ(b.frame_after, 11);
}
