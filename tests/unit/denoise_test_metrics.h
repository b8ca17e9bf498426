// tests/unit/denoise_test_metrics.h — the error measures the denoiser's synthetic tests share
// (denoise_synthetic_test.cpp, denoise_temporal_test.cpp): RMSE over a column range, finiteness.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace md3r::test {

// RMSE between two RGB buffers (3 floats per pixel, width w) over the pixels with x in [x0, x1).
inline double rmse(const std::vector<float>& a, const std::vector<float>& b, int w, int x0 = 0, int x1 = -1) {
    if (x1 < 0) x1 = w;
    double s = 0.0;
    size_t n = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        const int x = static_cast<int>((i / 3) % w);
        if (x < x0 || x >= x1) continue;
        s += (a[i] - b[i]) * (a[i] - b[i]);
        ++n;
    }
    return std::sqrt(s / n);
}

inline bool all_finite(const std::vector<float>& v) {
    for (float x : v)
        if (!std::isfinite(x)) return false;
    return true;
}

}  // namespace md3r::test
