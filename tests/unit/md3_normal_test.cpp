// Tests for loaders/md3/normal_table: the three decoders against their analytic formulas, their
// mutual angular differences (docs/md3-format.md §normals), and the id encoder of the test builder.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

#include "loaders/md3/normal_table.h"
#include "tests/support/md3_builder.h"

using namespace md3r;

namespace {

constexpr long double kPi = 3.141592653589793238462643383279502884L;

vec3 polar(int lat, int lng, long double divisor) {
    const long double a = lat * 2 * kPi / divisor, b = lng * 2 * kPi / divisor;
    return vec3(static_cast<float>(cosl(a) * sinl(b)), static_cast<float>(sinl(a) * sinl(b)),
                static_cast<float>(cosl(b)));
}

// ioq3 written out: sin table entry i = sin(i * 360 deg / 1023), cos = entry (i + 256) & 1023.
vec3 engine(int lat, int lng) {
    auto tab = [](int i) { return static_cast<float>(sinl(i * 2 * kPi / 1023.0L)); };
    const int la = lat * 4, lo = lng * 4;
    return vec3(tab((la + 256) & 1023) * tab(lo), tab(la) * tab(lo), tab((lo + 256) & 1023));
}

double angle_deg(vec3 a, vec3 b) {
    const double d = glm::dot(glm::normalize(glm::dvec3(a)), glm::normalize(glm::dvec3(b)));
    return std::acos(std::clamp(d, -1.0, 1.0)) * 180.0 / static_cast<double>(kPi);
}

void expect_vec_near(vec3 a, vec3 b, float tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

double max_angle(NormalDecode p, NormalDecode q) {
    double worst = 0;
    for (int lat = 0; lat < 256; ++lat)
        for (int lng = 0; lng <= 128; ++lng) {
            const uint16_t code = static_cast<uint16_t>((lat << 8) | lng);
            worst = std::max(worst, angle_deg(decode_normal(code, p), decode_normal(code, q)));
        }
    return worst;
}

}  // namespace

TEST(NormalTable, SeedMatchesDivisor255Formula) {
    for (int code : {0x0000, 0x0040, 0x4040, 0x8020, 0x3f7f, 0xff01, 0x1234, 0xc080}) {
        SCOPED_TRACE(code);
        expect_vec_near(decode_normal(static_cast<uint16_t>(code), NormalDecode::Seed), polar(code >> 8, code & 0xff, 255), 1e-6f);
    }
    EXPECT_EQ(decode_normal(0x0000, NormalDecode::Seed), vec3(0, 0, 1));
}

TEST(NormalTable, Div256HitsExactQuarterTurns) {
    expect_vec_near(decode_normal(0x4040, NormalDecode::Div256), vec3(0, 1, 0), 1e-6f);   // lat 90, lng 90
    expect_vec_near(decode_normal(0x8040, NormalDecode::Div256), vec3(-1, 0, 0), 1e-6f);  // lat 180, lng 90
    expect_vec_near(decode_normal(0x0080, NormalDecode::Div256), vec3(0, 0, -1), 1e-6f);  // lng 180
    for (int code : {0x1234, 0xc07f, 0x0101})
        expect_vec_near(decode_normal(static_cast<uint16_t>(code), NormalDecode::Div256), polar(code >> 8, code & 0xff, 256), 1e-6f);
}

TEST(NormalTable, EngineEmulatesIoq3SineTable) {
    for (int code : {0x0000, 0x4040, 0x8020, 0x3f7f, 0xff01, 0x1234, 0xc080}) {
        SCOPED_TRACE(code);
        expect_vec_near(decode_normal(static_cast<uint16_t>(code), NormalDecode::Engine), engine(code >> 8, code & 0xff), 1e-6f);
    }
    // Not exactly unit: |n| spans about 0.99746 .. 1.00124 (docs/md3-format.md §normals).
    float lo = 2, hi = 0;
    for (int lat = 0; lat < 256; ++lat)
        for (int lng = 0; lng <= 128; ++lng) {
            const float len = glm::length(decode_normal(static_cast<uint16_t>((lat << 8) | lng), NormalDecode::Engine));
            lo = std::min(lo, len);
            hi = std::max(hi, len);
        }
    EXPECT_NEAR(lo, 0.997462f, 2e-5f);
    EXPECT_NEAR(hi, 1.001242f, 2e-5f);
}

TEST(NormalTable, DecoderDifferencesMatchTheDocumentedMaxima) {
    EXPECT_NEAR(max_angle(NormalDecode::Seed, NormalDecode::Engine), 1.101, 0.01);
    EXPECT_NEAR(max_angle(NormalDecode::Seed, NormalDecode::Div256), 1.451, 0.01);
    EXPECT_NEAR(max_angle(NormalDecode::Div256, NormalDecode::Engine), 0.393, 0.01);
}

TEST(NormalTable, IsBuiltOnceAndSharedAcrossThreads) {
    std::vector<const vec3*> seen(4, nullptr);
    std::vector<std::thread> threads;
    for (int i = 0; i < 4; ++i) threads.emplace_back([&seen, i] { seen[static_cast<size_t>(i)] = normal_table(NormalDecode::Engine); });
    for (auto& t : threads) t.join();
    for (const vec3* p : seen) EXPECT_EQ(p, normal_table(NormalDecode::Engine));
    EXPECT_NE(normal_table(NormalDecode::Seed), normal_table(NormalDecode::Div256));
}

TEST(NormalTable, ParsesDecoderNames) {
    for (NormalDecode d : {NormalDecode::Seed, NormalDecode::Engine, NormalDecode::Div256})
        EXPECT_EQ(parse_normal_decode(normal_decode_name(d)), d);
    EXPECT_EQ(parse_normal_decode("256"), NormalDecode::Div256);
    EXPECT_FALSE(parse_normal_decode("Seed").has_value());
    EXPECT_FALSE(parse_normal_decode("").has_value());
}

TEST(NormalEncoder, TruncatesLikeIdToolAndRoundTripsWithinOneBin) {
    EXPECT_EQ(test::encode_normal({0, 0, 1}), 0x0000);
    EXPECT_EQ(test::encode_normal({0, 0, -1}), 0x0080);
    // +Y: lat = 90 deg * 255/360 = 63.75 -> 63, lng = 63.75 -> 63.
    EXPECT_EQ(test::encode_normal({0, 1, 0}), (63 << 8) | 63);
    // -X: atan2 = 180 -> 127.5 -> 127.
    EXPECT_EQ(test::encode_normal({-1, 0, 0}), (127 << 8) | 63);
    // Truncation loses < 1 bin (1.41 deg) per angle; a negative azimuth wraps by 256 bins (& 0xff)
    // while a turn is 255 bins, which costs up to one more azimuth bin: < 3 deg in all.
    for (vec3 n : {vec3(0.3f, -0.5f, 0.8f), vec3(-0.7f, -0.1f, -0.2f), vec3(0.1f, 0.9f, 0.05f)}) {
        n = glm::normalize(n);
        EXPECT_LT(angle_deg(decode_normal(test::encode_normal(n), NormalDecode::Seed), n), 3.0);
    }
}
