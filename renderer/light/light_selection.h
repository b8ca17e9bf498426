// renderer/light/light_selection.h — which lights next-event estimation samples.
// With few lights (<= kSampleAllMax) every light is sampled at every vertex (probability 1 each):
// a sun + sky scene then has no light-selection noise. With more, one light is picked per light
// sample, by the irradiance each is estimated to give the receiving point (Light::importance:
// power, distance and orientation, no occlusion), mixed with a uniform share so that every light
// keeps a probability of at least kUniformShare / N wherever the estimate is poor (docs/sampling.md).
#pragma once

#include "renderer/light/light.h"

namespace md3r {

enum class LightSelection : uint8_t {
    Importance,  // by Light::importance at the receiving point (default)
    Uniform,     // 1 / N each (for tests and comparisons)
};

class LightSelector {
public:
    static constexpr int kSampleAllMax = 4;
    static constexpr float kUniformShare = 0.1f;

    explicit LightSelector(const LightList& lights, LightSelection mode = LightSelection::Importance)
        : lights_(&lights), mode_(mode) {}
    // True when NEE loops over every light with probability 1.
    bool sample_all() const { return !lights_->empty() && static_cast<int>(lights_->size()) <= kSampleAllMax; }
    // Index of the light chosen for u in [0,1) at receiving point p with normal n, and its
    // probability; -1 when there are no lights.
    int pick(float u, const vec3& p, const vec3& n, float& prob) const;
    // Probability that pick() at (p, n) chooses light i (1 when every light is sampled).
    float probability(int i, const vec3& p, const vec3& n) const;
    // When every light is sampled, light i's part of a vertex's `budget` samples per light: the
    // budget times its share of the lights' importance at (p, n) times the share of the hemisphere
    // it covers (Light::hemisphere_share: several samples only pay where they average a visibility
    // over a wide light), rounded, at least 1 and at most the budget. A lone light takes the whole
    // budget, as does every light where none has an importance (or with uniform selection).
    // Deterministic in (p, n), so the BSDF sample's MIS weight at the next vertex finds the same count.
    int samples_of(int i, int budget, const vec3& p, const vec3& n) const;
    // samples_of for every light at once (out[i], i < lights.size() <= kSampleAllMax), the lights'
    // importances summed once.
    void samples_of_all(int budget, const vec3& p, const vec3& n, int* out) const;

private:
    const LightList* lights_;
    LightSelection mode_;
    // Sum of the lights' importances at (p, n); 0 when selection is uniform there.
    float total_importance(const vec3& p, const vec3& n) const;
    float importance(int i, const vec3& p, const vec3& n) const;
    // True when every light takes the whole budget (one light, a budget of 1, or picking among many).
    bool whole_budget_each(int budget) const;
    // samples_of's count for light i, given the lights' total importance at (p, n) (> 0).
    int share_of_budget(int i, int budget, float total, const vec3& p, const vec3& n) const;
};

}  // namespace md3r
