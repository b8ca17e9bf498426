// renderer/light/distribution.h — piecewise-constant 1D and 2D distributions (importance sampling).
#pragma once

#include <vector>

#include "loaders/base/math.h"

namespace md3r {

class Distribution1D {
public:
    Distribution1D() = default;
    explicit Distribution1D(const std::vector<float>& f);
    // Continuous sample in [0,1); pdf is the density over [0,1); index = the bucket.
    float sample(float u, float& pdf, int& index) const;
    float pdf(float x) const;  // density at x in [0,1)
    float integral() const { return integral_; }
    int size() const { return static_cast<int>(f_.size()); }
    float value(int i) const { return f_[i]; }

private:
    std::vector<float> f_, cdf_;
    float integral_ = 0.0f;
};

class Distribution2D {
public:
    Distribution2D() = default;
    // f: nu * nv values, row-major (v rows of nu entries).
    Distribution2D(const std::vector<float>& f, int nu, int nv);
    vec2 sample(vec2 u, float& pdf) const;  // pdf over [0,1)^2
    float pdf(vec2 uv) const;
    bool empty() const { return rows_.empty(); }

private:
    std::vector<Distribution1D> rows_;
    Distribution1D marginal_;
};

}  // namespace md3r
