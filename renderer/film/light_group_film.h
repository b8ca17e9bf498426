// renderer/film/light_group_film.h — light group AOVs (docs/aovs.md, "Light groups").
//
// A camera sample's radiance split by the group of the light each part came from (FilmSample::
// groups, filled by the path tracer only when the scene has groups), accumulated with the same
// filter weights as the beauty and divided by the same total weight, so the groups of a pixel sum
// to its beauty RGB up to float rounding. Shadow-catcher samples add nothing (as to the beauty).
// Channels lightgroup_<name>.R/G/B, float. Memory: 12 bytes per pixel and group, only when on.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "loaders/base/math.h"
#include "renderer/core/frame_image.h"

namespace md3r {

inline constexpr int kMaxLightGroups = 8;  // "default" + 7 named groups
using GroupRadiance = std::array<vec3, kMaxLightGroups>;

class LightGroupFilm {
public:
    // groups = 0: disabled (no memory, no channels); else 1..kMaxLightGroups.
    LightGroupFilm(int width, int height, int groups);
    bool enabled() const { return n_ > 0; }
    // Adds weight * radiance of each group (x, y inside the film; the caller skips catcher samples).
    void add(int x, int y, const GroupRadiance& radiance, float weight);
    // Appends lightgroup_<names[g]>.R/G/B, each pixel divided by weights[pixel] (the film's total
    // filter weight per pixel; 0 gives 0).
    void append_channels(FrameImage& image, const std::vector<std::string>& names, const std::vector<float>& weights) const;

private:
    int w_, h_, n_;
    std::vector<vec3> sums_;  // per pixel, per group
};

}  // namespace md3r
