// renderer/light/distribution.cpp — piecewise-constant distributions.
#include "renderer/light/distribution.h"

#include <algorithm>
#include <cmath>

namespace md3r {

Distribution1D::Distribution1D(const std::vector<float>& f) : f_(f), cdf_(f.size() + 1, 0.0f) {
    const size_t n = f_.size();
    if (n == 0) return;
    for (auto& v : f_) v = std::isfinite(v) ? std::max(0.0f, v) : 0.0f;
    double acc = 0.0;
    std::vector<double> c(n + 1, 0.0);
    for (size_t i = 0; i < n; ++i) {
        acc += f_[i] / static_cast<double>(n);
        c[i + 1] = acc;
    }
    integral_ = static_cast<float>(acc);
    for (size_t i = 0; i <= n; ++i)
        cdf_[i] = acc > 0.0 ? static_cast<float>(c[i] / acc) : static_cast<float>(i) / static_cast<float>(n);
    cdf_[n] = 1.0f;
}

float Distribution1D::sample(float u, float& pdf, int& index) const {
    const int n = size();
    if (n == 0) { pdf = 0.0f; index = 0; return 0.0f; }
    auto it = std::upper_bound(cdf_.begin(), cdf_.end(), u);
    int i = std::clamp(static_cast<int>(it - cdf_.begin()) - 1, 0, n - 1);
    while (i < n - 1 && cdf_[i + 1] <= cdf_[i] && f_[i] <= 0.0f) ++i;  // skip empty buckets
    index = i;
    const float w = cdf_[i + 1] - cdf_[i];
    float du = w > 0.0f ? (u - cdf_[i]) / w : 0.5f;
    du = std::clamp(du, 0.0f, 0.99999994f);
    pdf = integral_ > 0.0f ? f_[i] / integral_ : 1.0f;
    return std::min((static_cast<float>(i) + du) / static_cast<float>(n), 0.99999994f);
}

float Distribution1D::pdf(float x) const {
    const int n = size();
    if (n == 0) return 0.0f;
    const int i = std::clamp(static_cast<int>(x * static_cast<float>(n)), 0, n - 1);
    return integral_ > 0.0f ? f_[i] / integral_ : 1.0f;
}

Distribution2D::Distribution2D(const std::vector<float>& f, int nu, int nv) {
    if (nu <= 0 || nv <= 0 || f.size() < static_cast<size_t>(nu) * static_cast<size_t>(nv)) return;
    std::vector<float> marg(nv);
    rows_.reserve(nv);
    for (int v = 0; v < nv; ++v) {
        rows_.emplace_back(std::vector<float>(f.begin() + static_cast<size_t>(v) * nu, f.begin() + static_cast<size_t>(v + 1) * nu));
        marg[v] = rows_.back().integral();
    }
    marginal_ = Distribution1D(marg);
}

vec2 Distribution2D::sample(vec2 u, float& pdf) const {
    if (rows_.empty()) { pdf = 0.0f; return vec2(0.0f); }
    float pv, pu;
    int iv, iu;
    const float v = marginal_.sample(u.y, pv, iv);
    const float uu = rows_[iv].sample(u.x, pu, iu);
    pdf = pv * pu;
    return {uu, v};
}

float Distribution2D::pdf(vec2 uv) const {
    if (rows_.empty()) return 0.0f;
    const int nv = static_cast<int>(rows_.size());
    const int iv = std::clamp(static_cast<int>(uv.y * static_cast<float>(nv)), 0, nv - 1);
    return marginal_.pdf(uv.y) * rows_[iv].pdf(uv.x);
}

}  // namespace md3r
