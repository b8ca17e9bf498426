// renderer/output/view_transform.h — scene-linear → display-encoded values for the 8-bit previews
// and contact sheets (the EXR stays linear): the standard sRGB view and a built-in filmic curve.
#pragma once

#include <optional>
#include <string>

namespace md3r {

enum class ViewTransform {
    Standard,  // clamp to [0,1], sRGB encoding: what the EXR holds, clipped
    Filmic,    // a filmic tone curve (soft shoulder, white at 12), then sRGB encoding
};

// One channel, scene-linear (after exposure) → display-encoded [0,1]. NaN and negatives give 0.
float view_encode(float linear, ViewTransform view);

// "standard" / "filmic" (the names the scene file and the CLI take).
std::optional<ViewTransform> parse_view(const std::string& name);
const char* view_name(ViewTransform view);

}  // namespace md3r
