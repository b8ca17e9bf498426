// renderer/light/light_selection.cpp — light choice by estimated irradiance, mixed with uniform.
#include "renderer/light/light_selection.h"

#include <algorithm>
#include <cmath>

namespace md3r {

float LightSelector::importance(int i, const vec3& p, const vec3& n) const {
    const float w = (*lights_)[static_cast<size_t>(i)]->importance(p, n);
    return std::isfinite(w) && w > 0.0f ? w : 0.0f;
}

float LightSelector::total_importance(const vec3& p, const vec3& n) const {
    if (mode_ == LightSelection::Uniform) return 0.0f;
    float total = 0.0f;
    for (int i = 0; i < static_cast<int>(lights_->size()); ++i) total += importance(i, p, n);
    return std::isfinite(total) ? total : 0.0f;
}

float LightSelector::probability(int i, const vec3& p, const vec3& n) const {
    const int count = static_cast<int>(lights_->size());
    if (i < 0 || i >= count) return 0.0f;
    if (sample_all()) return 1.0f;
    const float uniform = 1.0f / static_cast<float>(count);
    const float total = total_importance(p, n);
    if (!(total > 0.0f)) return uniform;
    return kUniformShare * uniform + (1.0f - kUniformShare) * importance(i, p, n) / total;
}

int LightSelector::share_of_budget(int i, int budget, float total, const vec3& p, const vec3& n) const {
    const float share = importance(i, p, n) / total * (*lights_)[static_cast<size_t>(i)]->hemisphere_share(p);
    return std::clamp(static_cast<int>(std::lround(static_cast<float>(budget) * share)), 1, budget);
}

bool LightSelector::whole_budget_each(int budget) const {
    return budget <= 1 || lights_->size() <= 1 || !sample_all();
}

int LightSelector::samples_of(int i, int budget, const vec3& p, const vec3& n) const {
    if (whole_budget_each(budget)) return std::max(budget, 1);
    const float total = total_importance(p, n);
    return total > 0.0f ? share_of_budget(i, budget, total, p, n) : budget;
}

void LightSelector::samples_of_all(int budget, const vec3& p, const vec3& n, int* out) const {
    const int count = static_cast<int>(lights_->size());
    const bool whole = whole_budget_each(budget);
    const float total = whole ? 0.0f : total_importance(p, n);
    for (int i = 0; i < count; ++i)
        out[i] = whole ? std::max(budget, 1) : total > 0.0f ? share_of_budget(i, budget, total, p, n) : budget;
}

int LightSelector::pick(float u, const vec3& p, const vec3& n, float& prob) const {
    const int count = static_cast<int>(lights_->size());
    prob = 0.0f;
    if (count == 0) return -1;
    const float uniform = 1.0f / static_cast<float>(count);
    const float total = total_importance(p, n);
    if (!(total > 0.0f)) {
        const int i = std::min(static_cast<int>(u * static_cast<float>(count)), count - 1);
        prob = uniform;
        return i;
    }
    // Walk the cumulative distribution; the last light with a non-zero probability takes what
    // rounding leaves (every light has one: the uniform share).
    float cdf = 0.0f;
    for (int i = 0; i < count; ++i) {
        prob = kUniformShare * uniform + (1.0f - kUniformShare) * importance(i, p, n) / total;
        cdf += prob;
        if (u < cdf || i == count - 1) return i;
    }
    return count - 1;
}

}  // namespace md3r
