// renderer/light/light_selection.h — which lights next-event estimation samples.
// With few lights (<= kSampleAllMax) every light is sampled at every vertex (probability 1 each):
// a sun + sky scene then has no light-selection noise. With more, one light is picked uniformly
// (probability 1 / N; power-based selection is not implemented).
#pragma once

#include "renderer/light/light.h"

namespace md3r {

class LightSelector {
public:
    static constexpr int kSampleAllMax = 4;
    // True when NEE loops over every light with probability 1.
    bool sample_all() const { return !lights_->empty() && static_cast<int>(lights_->size()) <= kSampleAllMax; }
    explicit LightSelector(const LightList& lights) : lights_(&lights) {}
    // Index of the chosen light for u in [0,1), and its probability; -1 when there are no lights.
    int pick(float u, float& prob) const {
        const int n = static_cast<int>(lights_->size());
        if (n == 0) { prob = 0.0f; return -1; }
        int i = static_cast<int>(u * static_cast<float>(n));
        if (i >= n) i = n - 1;
        prob = 1.0f / static_cast<float>(n);
        return i;
    }
    float probability(int) const {
        if (lights_->empty()) return 0.0f;
        return sample_all() ? 1.0f : 1.0f / static_cast<float>(lights_->size());
    }

private:
    const LightList* lights_;
};

}  // namespace md3r
