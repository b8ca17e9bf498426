// renderer/denoise/multiscale.cpp — the denoiser's coarse scales: the inputs averaged over 2x2 pixel
// blocks, and the fine result's low frequencies replaced by the coarse result's (see multiscale.h).
#include "renderer/denoise/multiscale.h"

#include <algorithm>
#include <cmath>

namespace md3r::denoise_detail {

namespace {

bool hit_depth(float z) { return z > 0.0f && z < 1e9f; }  // the film writes 1e10 where no sample hit, tests 0

}  // namespace

std::vector<float> block_means(const std::vector<float>& v, int w, int h, int c) {
    const int cw = (w + 1) / 2, ch = (h + 1) / 2;
    std::vector<float> out(static_cast<size_t>(cw) * ch * c, 0.0f);
    for (int y = 0; y < ch; ++y)
        for (int x = 0; x < cw; ++x) {
            float* o = &out[(static_cast<size_t>(y) * cw + x) * c];
            int n = 0;
            for (int qy = 2 * y; qy < std::min(h, 2 * y + 2); ++qy)
                for (int qx = 2 * x; qx < std::min(w, 2 * x + 2); ++qx, ++n)
                    for (int k = 0; k < c; ++k) o[k] += v[(static_cast<size_t>(qy) * w + qx) * c + k];
            for (int k = 0; k < c; ++k) o[k] /= static_cast<float>(n);
        }
    return out;
}

namespace {

// The nearest surface of each 2x2 block (the film's depth is the nearest sample's); a block with no
// surface keeps its first pixel's background value.
std::vector<float> depth_down(const std::vector<float>& z, int w, int h) {
    const int cw = (w + 1) / 2, ch = (h + 1) / 2;
    std::vector<float> out(static_cast<size_t>(cw) * ch);
    for (int y = 0; y < ch; ++y)
        for (int x = 0; x < cw; ++x) {
            float best = z[static_cast<size_t>(2 * y) * w + 2 * x];
            bool found = hit_depth(best);
            for (int qy = 2 * y; qy < std::min(h, 2 * y + 2); ++qy)
                for (int qx = 2 * x; qx < std::min(w, 2 * x + 2); ++qx) {
                    const float q = z[static_cast<size_t>(qy) * w + qx];
                    if (hit_depth(q) && (!found || q < best)) best = q, found = true;
                }
            out[static_cast<size_t>(y) * cw + x] = best;
        }
    return out;
}

// Bilinear sample of a (cw x ch) RGB buffer at the fine pixel (x, y): the coarse pixel j covers fine
// pixels 2j and 2j + 1, so its centre sits at fine coordinate 2j + 0.5.
void bilinear_up(const std::vector<float>& v, int cw, int ch, int x, int y, float out[3]) {
    const float fx = std::clamp((static_cast<float>(x) - 0.5f) * 0.5f, 0.0f, static_cast<float>(cw - 1));
    const float fy = std::clamp((static_cast<float>(y) - 0.5f) * 0.5f, 0.0f, static_cast<float>(ch - 1));
    const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
    const int x1 = std::min(x0 + 1, cw - 1), y1 = std::min(y0 + 1, ch - 1);
    const float tx = fx - static_cast<float>(x0), ty = fy - static_cast<float>(y0);
    auto at = [&](int px, int py, int k) { return v[(static_cast<size_t>(py) * cw + px) * 3 + k]; };
    for (int k = 0; k < 3; ++k) {
        const float top = at(x0, y0, k) + tx * (at(x1, y0, k) - at(x0, y0, k));
        const float bottom = at(x0, y1, k) + tx * (at(x1, y1, k) - at(x0, y1, k));
        out[k] = top + ty * (bottom - top);
    }
}

}  // namespace

DenoiseInput coarse_input(const DenoiseInput& in) {
    const int w = in.width, h = in.height;
    DenoiseInput c;
    c.width = (w + 1) / 2;
    c.height = (h + 1) / 2;
    if (!in.beauty.empty()) c.beauty = block_means(in.beauty, w, h, 3);
    for (int k = 0; k < 2; ++k) {
        c.color[k] = block_means(in.color[k], w, h, 3);
        c.albedo[k] = block_means(in.albedo[k], w, h, 3);
        c.normal[k] = block_means(in.normal[k], w, h, 3);
    }
    c.depth = depth_down(in.depth, w, h);
    return c;
}

void replace_low_frequencies(std::vector<float>& fine, int w, int h, const std::vector<float>& coarse) {
    const int cw = (w + 1) / 2, ch = (h + 1) / 2;
    std::vector<float> detail = block_means(fine, w, h, 3);  // becomes coarse - down(fine)
    for (size_t i = 0; i < detail.size(); ++i) detail[i] = coarse[i] - detail[i];
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float d[3];
            bilinear_up(detail, cw, ch, x, y, d);
            float* o = &fine[(static_cast<size_t>(y) * w + x) * 3];
            for (int k = 0; k < 3; ++k) {
                const float v = o[k] + d[k];
                o[k] = std::isfinite(v) ? std::max(v, 0.0f) : o[k];
            }
        }
}

}  // namespace md3r::denoise_detail
