// renderer/integrator/adaptive_passes.h — adaptive sampling's passes and stopping rule
// (docs/sampling.md, "Adaptive sampling"): which camera samples each pass renders, and which pixels
// are still sampled in the next one.
//
// Without adaptive sampling there is one pass, [0, spp). With it the passes end at checkpoints
// c = min_spp, 2·min_spp, 4·min_spp, … (the last one at spp, the cap). At a checkpoint each active
// pixel compares its estimate I over samples [0, c) with its estimate P over the first half [0, c/2):
//     err = Σ_c |I_c − P_c| / (1e-4 + √Σ_c I_c)
// (the relative error Cycles also uses). Both halves are well-spread runs of the pixel's Owen-scrambled
// Sobol sequence, so their difference is noise, not the difference between two parts of the pixel's
// footprint, which an even/odd split of that sequence measures. A pixel stops when it and its eight
// neighbours that are still active all pass (err < noise_threshold): a pixel whose samples agree by
// chance beside noisy neighbours keeps sampling. At a coverage edge (the pixel's samples saw more
// than one object) the halves can agree by chance too, as when the few samples that hit a
// silhouette split evenly between them; there the test also takes the error the mix of objects
// would have with independent samples (coverage_error), and the larger of the two must pass. And a
// pixel at a coverage edge — its samples saw more than one object, or a neighbour's first sample saw
// another object than its own — fails the first checkpoint's test whatever its error: a sliver of
// an object (the horizon's last few percent of ground) can be missed by every one of the first
// min_spp samples, whose halves then agree exactly; the neighbours show the edge is there.
// Decisions are taken between passes from the pixels' own sums, so a frame is bit-identical for
// any thread count and tile size.
#pragma once

#include <cstdint>
#include <vector>

#include "renderer/integrator/render_scene.h"

namespace md3r {

struct SampleRange {
    int begin = 0, end = 0;  // camera sample indices [begin, end)
};

class AdaptivePasses {
public:
    AdaptivePasses(const RenderSettings& settings, int width, int height);

    bool on() const { return on_; }
    int width() const { return width_; }
    int height() const { return height_; }
    const std::vector<SampleRange>& passes() const { return passes_; }
    bool active(int x, int y) const { return !on_ || active_[index(x, y)] != 0; }
    bool last_pass(size_t k) const { return k + 1 >= passes_.size(); }

    // Camera sample s of pixel (x, y): its filter-weighted radiance and weight, in sample order, and
    // the object it saw first (FilmSample::ids[0]: the object id + 1, 0 for none).
    void add(int x, int y, int s, const vec3& weighted, float weight, float object = 0.0f);
    // After pass k (not the last): tests the active pixels at the pass's end and keeps active those
    // that failed and their neighbours; the sums so far become the next test's first half.
    void end_pass(size_t k);

private:
    struct Sums {
        vec3 whole{0.0f};
        float whole_weight = 0.0f;
        vec3 half{0.0f};
        float half_weight = 0.0f;
        float first_object = 0.0f;  // the object the pixel's first sample saw
        vec3 first{0.0f};           // the samples that saw it: weighted radiance and weight
        float first_weight = 0.0f;
        int count = 0;              // samples
    };
    size_t index(int x, int y) const { return static_cast<size_t>(y) * static_cast<size_t>(width_) + x; }
    static vec3 coverage_error(const Sums& p);
    bool at_coverage_edge(int x, int y) const;
    bool passes_test(const Sums& p) const;

    bool on_;
    float threshold_;
    int width_, height_;
    int first_half_ = 0;  // samples in the first test's first half (min_spp / 2)
    std::vector<SampleRange> passes_;
    std::vector<Sums> sums_;
    std::vector<uint8_t> active_;
};

}  // namespace md3r
