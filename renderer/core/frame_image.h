// renderer/core/frame_image.h — one finished frame as named channels + metadata: plain data that
// the film produces (renderer/film) and the writers consume (renderer/output: EXR via OpenEXR,
// previews via OIIO). It lives in core so neither of those modules depends on the other.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "loaders/base/math.h"

namespace md3r {

struct OutputChannel {
    std::string name;          // EXR channel name: "R","G","B","A","albedo.R","N.x","Z","id.object",...
    bool half = true;          // stored as half (beauty/colour) or float (depth, ids, vectors)
    std::vector<float> data;   // width * height values, row 0 = top
};

struct FrameImage {
    int width = 0, height = 0;
    std::vector<OutputChannel> channels;
    // Standard attributes.
    mat4 world_to_camera{1.0f};
    mat4 world_to_ndc{1.0f};
    double frames_per_second = 24.0;
    // Custom attributes (written as render:frame, render:spp, render:seconds, ...).
    int frame = 0;
    int spp = 0;
    double render_seconds = 0.0;
    std::map<std::string, std::string> extra;  // render:<key> string attributes
    // String attributes written under exactly these names (cryptomatte/<key>/manifest, software, ...).
    std::map<std::string, std::string> attributes;
    // Float attributes written as render:<key> (render:camera:fov_deg, ...).
    std::map<std::string, float> extra_floats;

    const OutputChannel* find(const std::string& name) const {
        for (const auto& c : channels)
            if (c.name == name) return &c;
        return nullptr;
    }
};

}  // namespace md3r
