// Tests for loaders/md3/tag_lerp: lerp, per-row normalisation and Gram-Schmidt of scaled tags.
#include <gtest/gtest.h>

#include <cmath>

#include "loaders/md3/tag_lerp.h"

using namespace md3r;

namespace {

Md3Tag make_tag(vec3 origin, float yaw_deg, float scale) {
    const float a = glm::radians(yaw_deg);
    Md3Tag t;
    t.name = "tag_torso";
    t.origin = origin;
    t.axis[0] = vec3(std::cos(a), std::sin(a), 0) * scale;
    t.axis[1] = vec3(-std::sin(a), std::cos(a), 0) * scale;
    t.axis[2] = vec3(0, 0, 1) * scale;
    return t;
}

void expect_orthonormal_right_handed(const Orientation& o) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(glm::length(o.axis[i]), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(o.axis[0], o.axis[1]), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(o.axis[0], o.axis[2]), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(o.axis[1], o.axis[2]), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(glm::cross(o.axis[0], o.axis[1]), o.axis[2]), 1.0f, 1e-5f);
}

}  // namespace

TEST(TagLerp, RemovesUniformScaleOfScaledTags) {
    // sergei upper tag_weapon is scaled x30.19 in the corpus.
    const Md3Tag a = make_tag({1, 2, 3}, 0, 30.193f), b = make_tag({3, 2, 1}, 0, 30.193f);
    const Orientation o = normalized_tag_lerp(a, b, 0.25f);
    EXPECT_NEAR(o.origin.x, 1.5f, 1e-6f);
    EXPECT_NEAR(o.origin.z, 2.5f, 1e-6f);
    expect_orthonormal_right_handed(o);
    EXPECT_NEAR(o.axis[0].x, 1.0f, 1e-6f);
    // A unit point of the child stays at unit distance: the tag no longer scales the part.
    EXPECT_NEAR(glm::length(o.apply({1, 0, 0}) - o.origin), 1.0f, 1e-5f);
}

TEST(TagLerp, LerpOfRotatedFramesIsReorthonormalised) {
    // Halfway between yaw 0 and yaw 90 with different scales: plain row lerp gives rows of length
    // ~0.707*s that are still orthogonal; normalising must give the 45 deg frame.
    const Orientation o = normalized_tag_lerp(make_tag({}, 0, 0.8f), make_tag({}, 90, 8.1f), 0.5f);
    expect_orthonormal_right_handed(o);
    // Weighted: row0 = 0.5*0.8*(1,0,0) + 0.5*8.1*(0,1,0) -> direction atan2(8.1, 0.8).
    const float expect = std::atan2(8.1f, 0.8f);
    EXPECT_NEAR(std::atan2(o.axis[0].y, o.axis[0].x), expect, 1e-5f);
}

TEST(TagLerp, KeepsXAndOrthogonalisesShearedY) {
    Md3Tag t;
    t.axis[0] = {2, 0, 0};
    t.axis[1] = {1, 1, 0};  // sheared toward x
    t.axis[2] = {0, 0, 5};
    const Orientation o = normalized_tag_lerp(t, t, 0.0f);
    expect_orthonormal_right_handed(o);
    EXPECT_NEAR(o.axis[0].x, 1.0f, 1e-6f);
    EXPECT_NEAR(o.axis[1].y, 1.0f, 1e-6f);
    EXPECT_NEAR(o.axis[2].z, 1.0f, 1e-6f);
}

TEST(TagLerp, KeepsHandednessOfMirroredTags) {
    Md3Tag t;
    t.axis[2] = {0, 0, -3};
    const Orientation o = normalized_tag_lerp(t, t, 1.0f);
    EXPECT_NEAR(glm::dot(glm::cross(o.axis[0], o.axis[1]), o.axis[2]), -1.0f, 1e-6f);
}
