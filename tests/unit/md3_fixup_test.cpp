// Tests for loaders/md3/normal_fixups and the 0x8000 mapping: each fix-up is detected on synthetic
// data built from an exact sphere (normals rotated 90 deg, the -Z exporter bug, garbage normals),
// is reported as a warning naming the surface, can be switched off, and does not fire on good data.
#include <gtest/gtest.h>

#include <cmath>

#include "loaders/md3/md3_reader.h"
#include "loaders/md3/normal_fixups.h"
#include "tests/support/md3_builder.h"

using namespace md3r;
using test::encode_normal;
using test::Md3Builder;

namespace {

constexpr float kRadius = 20.0f;

// A 2-frame sphere (frame 1 shifted by +1 in x); normals encoded from the exact outward normal.
Md3Builder sphere_builder() {
    Md3Builder b;
    b.add_frame({-21, -21, -21}, {21, 21, 21}, 21);
    b.add_frame({-20, -21, -21}, {22, 21, 21}, 22);
    test::add_sphere_surface(b, "ball", kRadius, 3);
    return b;
}

vec3 exact_normal(const Md3Surface& s, int f, int v) {
    return glm::normalize(s.position(f, v) - vec3(static_cast<float>(f), 0, 0));
}

double mean_error_deg(const Md3Surface& s) {
    double sum = 0;
    int n = 0;
    for (int f = 0; f < s.num_frames; ++f)
        for (int v = 0; v < s.num_verts; ++v, ++n)
            sum += std::acos(std::clamp<double>(glm::dot(s.normal(f, v), exact_normal(s, f, v)), -1, 1)) * 180 / M_PI;
    return sum / n;
}

Md3Model read_ok(const std::vector<std::byte>& bytes, Diagnostics& d, const Md3Options& o = {}) {
    auto r = read_md3(bytes, "ball.md3", o, d);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().str());
    return r.ok() ? std::move(r).value() : Md3Model{};
}

// Re-encode every normal of the sphere through f(true normal).
template <class F>
Md3Builder sphere_with_normals(F f) {
    Md3Builder b = sphere_builder();
    auto& s = b.surface(0);
    for (size_t i = 0; i < s.xyz.size(); ++i) {
        const int frame = static_cast<int>(i / static_cast<size_t>(s.num_verts));
        const vec3 p = vec3(s.xyz[i][0], s.xyz[i][1], s.xyz[i][2]) / 64.0f - vec3(static_cast<float>(frame), 0, 0);
        s.normals[i] = f(glm::normalize(p), i);
    }
    return b;
}

}  // namespace

TEST(Md3Fixups, SphereTrianglesFaceOutwardAfterWindingSwap) {
    Diagnostics d;
    const Md3Model m = read_ok(sphere_builder().build(), d);
    const Md3Surface& s = m.surfaces[0];
    for (const auto& t : s.triangles) {
        const vec3 a = s.position(0, t[0]), b = s.position(0, t[1]), c = s.position(0, t[2]);
        ASSERT_GT(glm::dot(glm::cross(b - a, c - a), a + b + c), 0.0f);
    }
    std::vector<vec3> geo;
    geometric_vertex_normals(s, 0, geo);
    for (int v = 0; v < s.num_verts; ++v) EXPECT_GT(glm::dot(geo[static_cast<size_t>(v)], exact_normal(s, 0, v)), 0.99f);
}

TEST(Md3Fixups, NotTriggeredOnCorrectNormals) {
    Diagnostics d;
    const Md3Model m = read_ok(sphere_builder().build(), d);
    const Md3Surface& s = m.surfaces[0];
    EXPECT_TRUE(s.normal_report.fitted);
    EXPECT_LT(s.normal_report.fit_error_deg[0], 3.0f);
    EXPECT_GT(s.normal_report.fit_error_deg[1], 30.0f);
    EXPECT_EQ(s.normal_report.rotation_deg, 0);
    EXPECT_FALSE(s.normal_report.recomputed);
    EXPECT_EQ(s.normal_report.minus_z_fixed, 0);
    EXPECT_EQ(d.warning_count(), 0u) << (d.items().empty() ? "" : d.items()[0].str());
    EXPECT_LT(mean_error_deg(s), 2.0);
}

TEST(Md3Fixups, CorrectsNormalsStoredRotatedMinus90AboutZ) {
    // Stored = true rotated -90 deg about Z: (x, y, z) -> (y, -x, z); the fix applies +90.
    auto b = sphere_with_normals([](vec3 n, size_t) { return encode_normal({n.y, -n.x, n.z}); });
    Diagnostics d;
    const Md3Model m = read_ok(b.build(), d);
    const Md3Surface& s = m.surfaces[0];
    EXPECT_EQ(s.normal_report.rotation_deg, 90);
    EXPECT_FALSE(s.normal_report.recomputed);
    EXPECT_GT(s.normal_report.fit_error_deg[0], 30.0f);
    EXPECT_TRUE(d.contains("surface 'ball': normals rotated 90 deg about Z - corrected (applied +90"));
    EXPECT_LT(mean_error_deg(s), 2.0);  // every frame, not only the fitted frame 0
}

TEST(Md3Fixups, CorrectsNormalsStoredRotatedPlus90AboutZ) {
    auto b = sphere_with_normals([](vec3 n, size_t) { return encode_normal({-n.y, n.x, n.z}); });
    Diagnostics d;
    const Md3Model m = read_ok(b.build(), d);
    EXPECT_EQ(m.surfaces[0].normal_report.rotation_deg, -90);
    EXPECT_TRUE(d.contains("(applied -90"));
    EXPECT_LT(mean_error_deg(m.surfaces[0]), 2.0);
}

TEST(Md3Fixups, RotationFixCanBeSwitchedOff) {
    auto b = sphere_with_normals([](vec3 n, size_t) { return encode_normal({n.y, -n.x, n.z}); });
    Md3Options o;
    o.fix_rotated = false;
    o.fix_recompute = false;
    Diagnostics d;
    const Md3Model m = read_ok(b.build(), d, o);
    EXPECT_EQ(m.surfaces[0].normal_report.rotation_deg, 0);
    EXPECT_FALSE(d.contains("normals"));
    EXPECT_GT(mean_error_deg(m.surfaces[0]), 30.0);
}

TEST(Md3Fixups, MapsExporterMinusZCodeToMinusZ) {
    // The exporter writes 0x8000 for -Z (which decodes to +Z); put it on the lower cap.
    auto b = sphere_with_normals([](vec3 n, size_t) { return n.z < -0.9f ? uint16_t{0x8000} : encode_normal(n); });
    Diagnostics d;
    const Md3Model m = read_ok(b.build(), d);
    const Md3Surface& s = m.surfaces[0];
    int expected = 0;
    for (int f = 0; f < s.num_frames; ++f)
        for (int v = 0; v < s.num_verts; ++v) {
            if (s.normal_codes[static_cast<size_t>(f) * s.num_verts + v] != 0x8000) continue;
            ++expected;
            EXPECT_EQ(s.normal(f, v), vec3(0, 0, -1));
        }
    ASSERT_GT(expected, 0);
    EXPECT_EQ(s.normal_report.minus_z_fixed, expected);
    EXPECT_TRUE(d.contains("surface 'ball': " + std::to_string(expected) + " normal code(s) 0x8000"));
    EXPECT_EQ(s.normal_report.rotation_deg, 0);
    EXPECT_FALSE(s.normal_report.recomputed);

    Md3Options off;
    off.fix_minus_z = false;
    Diagnostics d2;
    const Md3Model m2 = read_ok(b.build(), d2, off);
    EXPECT_FALSE(d2.contains("0x8000"));
    for (size_t i = 0; i < m2.surfaces[0].normal_codes.size(); ++i)
        if (m2.surfaces[0].normal_codes[i] == 0x8000) {
            EXPECT_NEAR(m2.surfaces[0].normals[i].z, 1.0f, 1e-6f);
        }
}

TEST(Md3Fixups, RecomputesGarbageNormalsInEveryFrame) {
    uint32_t rng = 12345;
    auto b = sphere_with_normals([&rng](vec3, size_t) {
        rng = rng * 1664525u + 1013904223u;
        return static_cast<uint16_t>(rng >> 16);
    });
    Diagnostics d;
    const Md3Model m = read_ok(b.build(), d);
    const Md3Surface& s = m.surfaces[0];
    EXPECT_TRUE(s.normal_report.recomputed);
    EXPECT_GT(s.normal_report.fit_error_deg[0], 45.0f);
    EXPECT_TRUE(d.contains("surface 'ball': normals inconsistent - recomputing"));
    EXPECT_LT(mean_error_deg(s), 2.0);

    Md3Options o;
    o.fix_recompute = false;
    Diagnostics d2;
    const Md3Model m2 = read_ok(b.build(), d2, o);
    EXPECT_FALSE(m2.surfaces[0].normal_report.recomputed);
    EXPECT_GT(mean_error_deg(m2.surfaces[0]), 45.0);
}

TEST(Md3Fixups, GeometricNormalsWeldSeamVertices) {
    // Two triangles forming a roof ridge, with the ridge vertices duplicated (a UV seam): welding
    // by identical position gives both copies the averaged normal.
    Md3Surface s;
    s.num_frames = 1;
    s.num_verts = 6;
    s.xyz = {{0, 0, 64}, {0, 64, 64}, {64, 0, 0}, {0, 0, 64}, {0, 64, 64}, {-64, 0, 0}};
    // Ridge along y at z = 1; faces CCW seen from outside (normals (1,0,1)/sqrt2 and (-1,0,1)/sqrt2).
    s.triangles = {{0, 2, 1}, {3, 4, 5}};
    std::vector<vec3> geo;
    geometric_vertex_normals(s, 0, geo);
    EXPECT_NEAR(geo[0].x, 0.0f, 1e-6f);
    EXPECT_NEAR(geo[0].z, 1.0f, 1e-6f);
    EXPECT_EQ(geo[0], geo[3]);
    EXPECT_NEAR(geo[2].x, std::sqrt(0.5f), 1e-6f);
}
