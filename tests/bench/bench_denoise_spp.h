// tests/bench/bench_denoise_spp.h — bench_denoise's per-sample-count diagnosis (--by-spp): the raw and
// denoised RMSE of each region binned by the pixel's spp AOV (adaptive frames), and the error a
// per-pixel oracle would reach that keeps, per pixel, whichever of raw and denoised is closer to the
// reference (the headroom of any blend between the two).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "renderer/core/frame_image.h"

namespace md3r::bench {

struct SppBin {
    double raw = 0.0, den = 0.0, oracle = 0.0;
    size_t n = 0, worse = 0;  // pixels; pixels whose denoised error exceeds their raw one
};

// Region of pixel i: 0 silhouette, 1 character interior, 2 rest edges, 3 rest interior.
inline int region_of(const std::vector<bool>& character, const std::vector<bool>& edge, size_t i) {
    return (character[i] ? 0 : 2) + (edge[i] ? 0 : 1);
}

// spp bins: <= 8, <= 16, <= 32, <= 64, <= 128, more.
inline int spp_bin(float spp) {
    const float edges[] = {8.5f, 16.5f, 32.5f, 64.5f, 128.5f};
    int b = 0;
    while (b < 5 && spp > edges[b]) ++b;
    return b;
}

// Prints, per region and spp bin, pixels, raw / denoised / oracle RMSE and the share of pixels the
// denoiser made worse. img holds R/G/B (denoised), noisy.R/G/B and spp; ref R/G/B.
inline void print_by_spp(const FrameImage& img, const FrameImage& ref, const std::vector<bool>& character,
                         const std::vector<bool>& edge) {
    const OutputChannel* spp = img.find("spp");
    if (!spp) {
        std::printf("  by spp: the frame has no spp channel (not adaptive)\n");
        return;
    }
    const char* rgb[] = {"R", "G", "B"};
    const OutputChannel *d[3], *r[3], *t[3];
    for (int c = 0; c < 3; ++c)
        d[c] = img.find(rgb[c]), r[c] = img.find(std::string("noisy.") + rgb[c]), t[c] = ref.find(rgb[c]);
    SppBin bins[4][6];
    for (size_t i = 0; i < spp->data.size(); ++i) {
        double er = 0.0, ed = 0.0;
        for (int c = 0; c < 3; ++c) {
            er += std::pow(static_cast<double>(r[c]->data[i]) - t[c]->data[i], 2);
            ed += std::pow(static_cast<double>(d[c]->data[i]) - t[c]->data[i], 2);
        }
        SppBin& b = bins[region_of(character, edge, i)][spp_bin(spp->data[i])];
        b.raw += er, b.den += ed, b.oracle += std::min(er, ed), ++b.n, b.worse += ed > er;
    }
    const char* names[] = {"silhouette", "character interior", "rest edges", "rest interior"};
    const char* bin_names[] = {"<=8", "9-16", "17-32", "33-64", "65-128", ">128"};
    for (int g = 0; g < 4; ++g) {
        SppBin all;
        for (const SppBin& b : bins[g])
            all.raw += b.raw, all.den += b.den, all.oracle += b.oracle, all.n += b.n, all.worse += b.worse;
        auto rms = [](double s, size_t n) { return n ? std::sqrt(s / (3.0 * n)) : 0.0; };
        std::printf("  by spp: %s (%zu px) raw %.5f denoised %.5f oracle %.5f, worse than raw %.0f%%\n", names[g],
                    all.n, rms(all.raw, all.n), rms(all.den, all.n), rms(all.oracle, all.n),
                    all.n ? 100.0 * all.worse / all.n : 0.0);
        for (int k = 0; k < 6; ++k) {
            const SppBin& b = bins[g][k];
            if (!b.n) continue;
            std::printf("    spp %-6s %7zu px  raw %.5f denoised %.5f oracle %.5f  worse %3.0f%%  share of sq err %3.0f%%\n",
                        bin_names[k], b.n, rms(b.raw, b.n), rms(b.den, b.n), rms(b.oracle, b.n), 100.0 * b.worse / b.n,
                        all.den > 0 ? 100.0 * b.den / all.den : 0.0);
        }
    }
}

}  // namespace md3r::bench
