// renderer/film/light_group_film.cpp — per-group accumulation and the lightgroup_* channels.
#include "renderer/film/light_group_film.h"

#include <algorithm>

namespace md3r {

LightGroupFilm::LightGroupFilm(int width, int height, int groups)
    : w_(std::max(width, 0)), h_(std::max(height, 0)), n_(std::clamp(groups, 0, kMaxLightGroups)) {
    if (n_ > 0) sums_.assign(static_cast<size_t>(w_) * h_ * n_, vec3(0.0f));
}

void LightGroupFilm::add(int x, int y, const GroupRadiance& radiance, float weight) {
    if (!enabled() || x < 0 || y < 0 || x >= w_ || y >= h_ || !(weight > 0.0f)) return;
    vec3* p = sums_.data() + (static_cast<size_t>(y) * w_ + x) * n_;
    for (int g = 0; g < n_; ++g) p[g] += weight * radiance[g];
}

void LightGroupFilm::append_channels(FrameImage& image, const std::vector<std::string>& names,
                                     const std::vector<float>& weights) const {
    if (!enabled()) return;
    const size_t npix = static_cast<size_t>(w_) * h_;
    const char* comps[3] = {".R", ".G", ".B"};
    for (int g = 0; g < n_ && g < static_cast<int>(names.size()); ++g)
        for (int c = 0; c < 3; ++c) {
            OutputChannel ch;
            ch.name = "lightgroup_" + names[g] + comps[c];
            ch.half = false;
            ch.data.assign(npix, 0.0f);
            for (size_t i = 0; i < npix && i < weights.size(); ++i)
                if (weights[i] > 0.0f) ch.data[i] = sums_[i * n_ + g][c] * (1.0f / weights[i]);
            image.channels.push_back(std::move(ch));
        }
}

}  // namespace md3r
