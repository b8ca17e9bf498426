// The temporal denoiser (renderer/denoise denoise_temporal) on synthetic sequences with known
// noise: a static flat field of three frames (the neighbours cut the noise further than the
// spatial filter), a moving step edge with correct and with zeroed (mis-registered) motion, an
// occluder that only the neighbour frames show, bit-identical results for any thread count, black
// and zero-variance input, and bad neighbours. Each half-buffer gets independent Gaussian noise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <iostream>
#include <random>

#include "renderer/denoise/denoise.h"
#include "tests/unit/denoise_test_metrics.h"

namespace md3r {
namespace {

using test::all_finite;
using test::rmse;

using Fn = std::function<float(int, int)>;

struct Frame {
    DenoiseInput in;
    std::vector<float> truth;  // 3/pixel
};

// colour(x, y) on all three channels plus N(0, sigma^2) per half; albedo 1 (no texture), normal
// normal_y(x, y) in y (x otherwise), depth depth(x, y).
Frame make(int w, int h, const Fn& colour, float sigma, unsigned seed, const Fn& depth = [](int, int) { return 1.0f; },
           const Fn& normal_y = [](int, int) { return 1.0f; }) {
    Frame f;
    f.in.width = w;
    f.in.height = h;
    const size_t n = static_cast<size_t>(w) * h;
    std::mt19937 rng(seed);
    std::normal_distribution<float> noise(0.0f, sigma);
    for (int k = 0; k < 2; ++k) {
        f.in.color[k].resize(n * 3);
        f.in.albedo[k].assign(n * 3, 1.0f);
        f.in.normal[k].resize(n * 3);
    }
    f.truth.resize(n * 3);
    f.in.depth.resize(n);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t i = static_cast<size_t>(y) * w + x;
            f.in.depth[i] = depth(x, y);
            const float ny = normal_y(x, y), nx = std::sqrt(std::max(0.0f, 1.0f - ny * ny));
            for (int c = 0; c < 3; ++c) {
                f.truth[i * 3 + c] = colour(x, y);
                for (int k = 0; k < 2; ++k) {
                    f.in.color[k][i * 3 + c] = f.truth[i * 3 + c] + (sigma > 0.0f ? noise(rng) : 0.0f);
                    f.in.normal[k][i * 3 + c] = c == 0 ? nx : (c == 1 ? ny : 0.0f);
                }
            }
        }
    return f;
}

// The temporal candidates at one scale (the mechanism these tests check, on images too small for
// coarse scales to matter); the last test runs the default three.
DenoiseOptions one_scale() {
    DenoiseOptions o;
    o.scales = 1;
    return o;
}

PreparedDenoiseFrame prepared(const Frame& f, const DenoiseOptions& o = one_scale()) {
    auto p = prepare_denoise(f.in, o);
    EXPECT_TRUE(p.ok());
    return p.ok() ? std::move(*p) : PreparedDenoiseFrame{};
}

// Every pixel's offset to the neighbour: (dx, dy).
std::vector<float> uniform_offset(const Frame& f, float dx, float dy = 0.0f) {
    std::vector<float> o(2 * static_cast<size_t>(f.in.width) * f.in.height);
    for (size_t i = 0; i < o.size(); i += 2) o[i] = dx, o[i + 1] = dy;
    return o;
}

// Frames t = -1, 0, +1 of `at(t)`, each with its own noise; the middle one denoised spatially and
// temporally (neighbours with offsets step * motion).
struct Triple {
    Frame f[3];
    PreparedDenoiseFrame p[3];
};

Triple triple(const std::function<Frame(int t)>& at, const DenoiseOptions& o = one_scale()) {
    Triple s;
    for (int t = 0; t < 3; ++t) s.f[t] = at(t - 1), s.p[t] = prepared(s.f[t], o);
    return s;
}

std::vector<float> temporal(const Triple& s, float motion, const DenoiseOptions& o = one_scale()) {
    std::vector<TemporalNeighbour> nbs = {{&s.p[0], uniform_offset(s.f[1], -motion)},
                                          {&s.p[2], uniform_offset(s.f[1], motion)}};
    auto out = denoise_temporal(s.p[1], nbs, o);
    EXPECT_TRUE(out.ok()) << (out.ok() ? "" : out.error().str());
    return out.ok() ? out->color : std::vector<float>{};
}

std::vector<float> spatial(const Frame& f, const DenoiseOptions& o = one_scale()) {
    auto out = denoise(f.in, o);
    EXPECT_TRUE(out.ok());
    return out.ok() ? out->color : std::vector<float>{};
}

}  // namespace

TEST(DenoiseTemporal, StaticSequenceCutsTheNoiseFurtherThanSpatial) {
    const Triple s = triple([](int t) { return make(64, 48, [](int, int) { return 0.5f; }, 0.1f, 11 + t); });
    const double raw = rmse(s.f[1].in.color[0], s.f[1].truth, 64) / std::sqrt(2.0);
    DenoiseOptions wide = one_scale();
    wide.temporal_radius = 2;
    const double sp = rmse(spatial(s.f[1]), s.f[1].truth, 64), tp = rmse(temporal(s, 0.0f), s.f[1].truth, 64),
                 tp2 = rmse(temporal(s, 0.0f, wide), s.f[1].truth, 64);
    std::cout << "static flat field: raw " << raw << " spatial " << sp << " temporal " << tp << " (" << sp / tp
              << "x), with a 5x5 temporal window " << tp2 << " (" << sp / tp2 << "x)\n";
    // Measured 1.08x with the default 3x3 window per neighbour (81 + 2 x 9 candidates: at most
    // 1.11x) and 1.18x with 5x5 (81 + 2 x 25: at most 1.27x).
    EXPECT_LT(tp, sp / 1.04) << "spatial " << sp << " temporal " << tp;
    EXPECT_LT(tp2, sp / 1.12) << "spatial " << sp << " temporal, 5x5 " << tp2;
}

TEST(DenoiseTemporal, AtThreeScalesAStaticSequenceStillGainsOnSpatial) {
    const DenoiseOptions three;  // the default: coarse scales take their neighbours' coarse frames
    const Triple s = triple([](int t) { return make(96, 64, [](int, int) { return 0.5f; }, 0.1f, 31 + t); }, three);
    const double sp = rmse(spatial(s.f[1], three), s.f[1].truth, 96), tp = rmse(temporal(s, 0.0f, three), s.f[1].truth, 96);
    const double sp1 = rmse(spatial(s.f[1]), s.f[1].truth, 96);
    std::cout << "static flat field, 3 scales: spatial " << sp << " temporal " << tp << " (" << sp / tp
              << "x); spatial at one scale " << sp1 << "\n";
    // Measured: three scales 0.75x one scale's spatial error, and temporal 1.04x less than spatial
    // (one scale: 1.07x); demand 1.02x.
    EXPECT_LT(sp, sp1);
    EXPECT_LT(tp, sp / 1.02);
}

TEST(DenoiseTemporal, WithoutNeighboursItIsTheSpatialDenoiser) {
    const Frame f = make(40, 30, [](int x, int) { return x < 20 ? 0.2f : 0.7f; }, 0.1f, 3);
    const PreparedDenoiseFrame p = prepared(f, DenoiseOptions{});  // three scales, as denoise's default
    auto a = denoise_temporal(p, {});
    auto b = denoise(f.in);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(0, std::memcmp(a->color.data(), b->color.data(), a->color.size() * sizeof(float)));
}

// A step edge (0.2 | 0.8 in colour only: the features do not see it) moving 3 px per frame.
Frame moving_edge(int t) {
    return make(64, 32, [t](int x, int) { return x < 30 + 3 * t ? 0.2f : 0.8f; }, 0.08f, 21 + t);
}

TEST(DenoiseTemporal, MovingEdgeSurvivesWithCorrectMotion) {
    const Triple s = triple(moving_edge);
    const std::vector<float>& truth = s.f[1].truth;
    const double sp = rmse(spatial(s.f[1]), truth, 64, 26, 34), tp = rmse(temporal(s, 3.0f), truth, 64, 26, 34);
    const double sp_flat = rmse(spatial(s.f[1]), truth, 64, 4, 22), tp_flat = rmse(temporal(s, 3.0f), truth, 64, 4, 22);
    std::cout << "moving edge, edge columns: spatial " << sp << " temporal " << tp << "; flat: spatial " << sp_flat
              << " temporal " << tp_flat << "\n";
    // Measured: edge 0.81x spatial's error, flat part 0.92x.
    EXPECT_LT(tp, sp * 0.9) << "the edge must not get worse";
    EXPECT_LT(tp_flat, sp_flat / 1.05) << "away from the edge the neighbours must help";
}

TEST(DenoiseTemporal, MisregisteredNeighboursDoNotSmearTheEdge) {
    const Triple s = triple(moving_edge);
    const std::vector<float>& truth = s.f[1].truth;
    const double sp = rmse(spatial(s.f[1]), truth, 64, 26, 34), wrong = rmse(temporal(s, 0.0f), truth, 64, 26, 34);
    // Without the patch distance the zeroed motion would put 3 columns of the other side into each
    // window: an error of ~0.6 * (share of those weights) on them.
    std::cout << "moving edge, motion zeroed: spatial " << sp << " temporal " << wrong << "\n";
    // Measured 0.98x spatial's error: the patch distance keeps the other side's candidates out
    // (with the patch distance left out of the neighbours' weights it is 2.8x).
    EXPECT_LT(wrong, sp * 1.1) << "spatial " << sp << " mis-registered temporal " << wrong;
}

TEST(DenoiseTemporal, OccludedCandidatesAreRejectedByTheFeatures) {
    // The current frame sees a flat 0.5 surface; both neighbours, registered as static, show a
    // brighter occluder (0.9) in the middle columns at half the depth with another normal.
    auto at = [](int t) {
        const bool occluded = t != 0;
        auto in_mid = [occluded](int x) { return occluded && x >= 24 && x < 40; };
        return make(
            64, 32, [in_mid](int x, int) { return in_mid(x) ? 0.9f : 0.5f; }, 0.1f, 31 + t,
            [in_mid](int x, int) { return in_mid(x) ? 0.5f : 1.0f; },
            [in_mid](int x, int) { return in_mid(x) ? 0.0f : 1.0f; });
    };
    const Triple s = triple(at);
    const std::vector<float> out = temporal(s, 0.0f);
    double mean = 0.0;
    size_t n = 0;
    for (size_t i = 0; i < out.size(); ++i)
        if (const int x = static_cast<int>((i / 3) % 64); x >= 24 && x < 40) mean += out[i], ++n;
    mean /= n;
    const double sp = rmse(spatial(s.f[1]), s.f[1].truth, 64, 24, 40), tp = rmse(out, s.f[1].truth, 64, 24, 40);
    std::cout << "occluded neighbours: mean " << mean << " (truth 0.5), spatial " << sp << " temporal " << tp << "\n";
    EXPECT_NEAR(mean, 0.5, 0.01);
    EXPECT_LT(tp, sp * 1.1);
}

TEST(DenoiseTemporal, BitIdenticalForAnyThreadCount) {
    const Triple s = triple(moving_edge, DenoiseOptions{});  // three scales
    std::vector<float> first;
    for (int threads : {1, 2, 4}) {
        DenoiseOptions o;
        o.threads = threads;
        const std::vector<float> out = temporal(s, 3.0f, o);
        if (first.empty()) first = out;
        else EXPECT_EQ(0, std::memcmp(first.data(), out.data(), first.size() * sizeof(float))) << threads;
    }
}

TEST(DenoiseTemporal, BlackAndZeroVarianceInputStayFinite) {
    const Triple black = triple([](int) { return make(16, 12, [](int, int) { return 0.0f; }, 0.0f, 1); });
    const std::vector<float> out = temporal(black, 1.5f);
    EXPECT_TRUE(all_finite(out));
    for (float v : out) EXPECT_EQ(v, 0.0f);
    const Triple flat = triple([](int) { return make(16, 12, [](int, int) { return 0.3f; }, 0.0f, 1); });
    const std::vector<float> f = temporal(flat, -2.0f);
    EXPECT_TRUE(all_finite(f));
    EXPECT_EQ(0, std::memcmp(f.data(), flat.f[1].truth.data(), f.size() * sizeof(float)));
}

TEST(DenoiseTemporal, BadNeighboursAreLocatedErrors) {
    const Frame a = make(16, 12, [](int, int) { return 0.3f; }, 0.1f, 1), b = make(8, 12, [](int, int) { return 0.3f; }, 0.1f, 2);
    const PreparedDenoiseFrame pa = prepared(a), pb = prepared(b);
    auto size = denoise_temporal(pa, {{&pb, uniform_offset(a, 0.0f)}}, {}, "shot.0002.exr");
    ASSERT_FALSE(size.ok());
    EXPECT_NE(size.error().str().find("shot.0002.exr"), std::string::npos) << size.error().str();
    std::vector<float> off = uniform_offset(a, 0.0f);
    off[7] = std::nanf("");
    auto nan = denoise_temporal(pa, {{&pa, off}}, {}, "shot.0002.exr");
    ASSERT_FALSE(nan.ok());
    EXPECT_NE(nan.error().str().find("not finite"), std::string::npos) << nan.error().str();
    const Frame c = make(16, 12, [](int, int) { return 0.3f; }, 0.1f, 3);
    const PreparedDenoiseFrame three = prepared(c, DenoiseOptions{});
    auto fewer = denoise_temporal(three, {{&pa, uniform_offset(a, 0.0f)}}, {}, "shot.0002.exr");
    ASSERT_FALSE(fewer.ok());
    EXPECT_NE(fewer.error().str().find("fewer scales"), std::string::npos) << fewer.error().str();
    auto huge = denoise_temporal(pa, {{&pa, uniform_offset(a, 1e30f, -1e30f)}});
    ASSERT_TRUE(huge.ok());  // no candidate inside: the spatial result
    EXPECT_TRUE(all_finite(huge->color));
}

}  // namespace md3r
