// renderer/output/view_transform.cpp — the sRGB encoding and the filmic tone curve (docs/aovs.md,
// "Previews").
#include "renderer/output/view_transform.h"

#include <algorithm>
#include <cmath>

namespace md3r {
namespace {

float encode_srgb(float v) {
    if (!(v > 0.0f)) return 0.0f;  // also NaN
    if (v >= 1.0f) return 1.0f;
    return v <= 0.0031308f ? v * 12.92f : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

// Scene-linear → display-linear: Narkowicz's rational fit (2015) of the ACES reference tone curve,
// with his 0.6 pre-exposure, so that middle grey (0.18) shows at 0.14 display-linear (sRGB 105) and
// highlights roll off to white, reached at 12.07 (six stops above grey), instead of clipping at 1.
float filmic_curve(float x) {
    if (!(x > 0.0f)) return 0.0f;
    if (x > 1.0e6f) return 1.0f;  // beyond the curve's reach (and keeps Inf out of the ratio)
    x *= 0.6f;
    const float y = x * (2.51f * x + 0.03f) / (x * (2.43f * x + 0.59f) + 0.14f);
    return std::clamp(y, 0.0f, 1.0f);
}

}  // namespace

float view_encode(float linear, ViewTransform view) {
    return encode_srgb(view == ViewTransform::Filmic ? filmic_curve(linear) : linear);
}

std::optional<ViewTransform> parse_view(const std::string& name) {
    if (name == "standard") return ViewTransform::Standard;
    if (name == "filmic") return ViewTransform::Filmic;
    return std::nullopt;
}

const char* view_name(ViewTransform view) { return view == ViewTransform::Filmic ? "filmic" : "standard"; }

}  // namespace md3r
