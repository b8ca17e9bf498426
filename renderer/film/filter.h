// renderer/film/filter.h — separable pixel reconstruction filters.
//
// Each pixel averages its own samples, drawn uniformly over [-radius, radius]^2 around its centre
// and weighted by the filter (sum w·L / sum w). No sample is shared between pixels, so tiles are
// independent and the result does not depend on the tiling.
#pragma once

namespace md3r {

enum class FilterKind { Box, Gaussian, BlackmanHarris };

struct PixelFilter {
    FilterKind kind = FilterKind::Box;
    float radius = 0.5f;  // pixels

    // 1D weight at offset x (pixels); the 2D weight is eval(x) * eval(y).
    float eval(float x) const;
};

}  // namespace md3r
