// renderer/shot/shot_clock.cpp — shutter sample times of a frame, in frames and in milliseconds.
#include "renderer/shot/shot_clock.h"

#include <algorithm>

#include "loaders/scene/scene_desc.h"

namespace md3r {

std::vector<double> ShotClock::sample_frames(int frame) const {
    std::vector<double> out;
    if (time_samples <= 1) {
        out.push_back(shutter_centre(frame));
        return out;
    }
    for (int k = 0; k < time_samples; ++k)
        out.push_back(frame + shutter_open + (shutter_close - shutter_open) * k / double(time_samples - 1));
    return out;
}

std::vector<double> ShotClock::sample_ms(int frame) const {
    std::vector<double> out;
    for (double f : sample_frames(frame)) out.push_back(ms(f));
    return out;
}

ShotClock scene_clock(const SceneDesc& desc) {
    ShotClock c;
    c.fps = desc.frames.fps;
    c.shutter_open = desc.camera.shutter_open;
    c.shutter_close = desc.camera.shutter_close;
    c.time_samples = std::max(1, desc.camera.time_samples);
    if (desc.camera.shutter_close <= desc.camera.shutter_open) c.time_samples = 1;
    return c;
}

}  // namespace md3r
