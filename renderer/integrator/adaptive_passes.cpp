// renderer/integrator/adaptive_passes.cpp — checkpoints, the per-pixel test and its neighbourhood.
#include "renderer/integrator/adaptive_passes.h"

#include <algorithm>
#include <cmath>

namespace md3r {

AdaptivePasses::AdaptivePasses(const RenderSettings& s, int width, int height)
    : on_(s.adaptive && s.spp > 1), threshold_(s.noise_threshold), width_(width), height_(height) {
    if (!on_) {
        passes_.push_back({0, s.spp});
        return;
    }
    const int first = std::clamp(s.min_spp > 0 ? s.min_spp : std::max(16, s.spp / 16), 2, s.spp);
    first_half_ = first / 2;
    for (int begin = 0, end = first; begin < s.spp; begin = end, end = std::min(s.spp, end * 2))
        passes_.push_back({begin, end});
    const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
    sums_.assign(n, Sums{});
    active_.assign(n, 1);
}

void AdaptivePasses::add(int x, int y, int s, const vec3& weighted, float weight) {
    if (!on_) return;
    Sums& p = sums_[index(x, y)];
    p.whole += weighted;
    p.whole_weight += weight;
    if (s + 1 == first_half_) {
        p.half = p.whole;
        p.half_weight = p.whole_weight;
    }
}

bool AdaptivePasses::passes_test(const Sums& p) const {
    if (!(p.whole_weight > 0.0f) || !(p.half_weight > 0.0f)) return false;
    const vec3 whole = p.whole / p.whole_weight, half = p.half / p.half_weight;
    const vec3 d = glm::abs(whole - half);
    const float err = (d.r + d.g + d.b) / (1e-4f + std::sqrt(std::max(0.0f, whole.r + whole.g + whole.b)));
    return err < threshold_;
}

void AdaptivePasses::end_pass(size_t k) {
    if (!on_ || last_pass(k)) return;
    std::vector<uint8_t> failed(active_.size(), 0);
    for (size_t i = 0; i < sums_.size(); ++i) failed[i] = active_[i] && !passes_test(sums_[i]);
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
            uint8_t& a = active_[index(x, y)];
            if (!a) continue;
            bool keep = false;
            for (int dy = -1; dy <= 1 && !keep; ++dy)
                for (int dx = -1; dx <= 1 && !keep; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    keep = nx >= 0 && ny >= 0 && nx < width_ && ny < height_ && failed[index(nx, ny)];
                }
            a = keep ? 1 : 0;
        }
    for (Sums& p : sums_) {  // the next checkpoint (twice this one) compares with the sums so far
        p.half = p.whole;
        p.half_weight = p.whole_weight;
    }
}

}  // namespace md3r
