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

void AdaptivePasses::add(int x, int y, int s, const vec3& weighted, float weight, float object) {
    if (!on_) return;
    Sums& p = sums_[index(x, y)];
    if (s == 0) p.first_object = object;
    if (object == p.first_object) {
        p.first += weighted;
        p.first_weight += weight;
    }
    ++p.count;
    p.whole += weighted;
    p.whole_weight += weight;
    if (s + 1 == first_half_) {
        p.half = p.whole;
        p.half_weight = p.whole_weight;
    }
}

// The error of a coverage edge's mean if its samples were independent: the difference between the
// mean of the samples that saw the first sample's object and the mean of the others, times the
// standard deviation of the fraction a that saw it, sqrt(a (1 - a) / n); 0 where every sample saw
// one object. Stratified samples do better, so this over-estimates, on the pixels the denoiser
// cannot help.
vec3 AdaptivePasses::coverage_error(const Sums& p) {
    const float rest_weight = p.whole_weight - p.first_weight;
    if (!(p.first_weight > 0.0f) || !(rest_weight > 0.0f)) return vec3(0.0f);  // one object (and count >= 1)
    const float a = p.first_weight / p.whole_weight;
    const vec3 between = glm::abs(p.first / p.first_weight - (p.whole - p.first) / rest_weight);
    return between * std::sqrt(a * (1.0f - a) / static_cast<float>(p.count));
}

bool AdaptivePasses::passes_test(const Sums& p) const {
    if (!(p.whole_weight > 0.0f) || !(p.half_weight > 0.0f)) return false;
    const vec3 whole = p.whole / p.whole_weight, half = p.half / p.half_weight;
    const vec3 d = glm::abs(whole - half), c = coverage_error(p);
    const float scale = 1e-4f + std::sqrt(std::max(0.0f, whole.r + whole.g + whole.b));
    return std::max(d.r + d.g + d.b, c.r + c.g + c.b) / scale < threshold_;
}

bool AdaptivePasses::at_coverage_edge(int x, int y) const {
    const Sums& p = sums_[index(x, y)];
    if (p.first_weight < p.whole_weight) return true;  // its own samples saw more than one object
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if (nx >= 0 && ny >= 0 && nx < width_ && ny < height_ && sums_[index(nx, ny)].first_object != p.first_object)
                return true;
        }
    return false;
}

void AdaptivePasses::end_pass(size_t k) {
    if (!on_ || last_pass(k)) return;
    std::vector<uint8_t> failed(active_.size(), 0);
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
            const size_t i = index(x, y);
            failed[i] = active_[i] && ((k == 0 && at_coverage_edge(x, y)) || !passes_test(sums_[i]));
        }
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
