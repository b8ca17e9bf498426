// renderer/shot/shot_clock.h — the one clock of a shot. Scene time is counted in frames (a double:
// frame f's shutter samples sit at fractional frames around f); seconds = frames / fps, and the
// animation clock (renderer/anim) counts milliseconds. Every conversion between the three is here.
#pragma once

#include <vector>

namespace md3r {

struct ShotClock {
    double fps = 24.0;
    float shutter_open = 0.0f, shutter_close = 0.0f;  // frames, relative to the frame
    int time_samples = 1;                             // K >= 1 poses across the shutter

    double seconds(double frame) const { return frame / fps; }
    double ms(double frame) const { return seconds(frame) * 1000.0; }
    double frame_at_ms(double ms) const { return ms * fps / 1000.0; }
    static double ms_of_seconds(double s) { return s * 1000.0; }

    // The shutter centre of frame f (where the camera's focus, aperture and metadata are taken).
    double shutter_centre(int frame) const { return frame + 0.5 * (shutter_open + shutter_close); }
    // Shutter length in frames as the motion AOV divides by it; 0 with one time sample.
    float shutter_frames() const { return time_samples > 1 ? shutter_close - shutter_open : 0.0f; }
    // Frame times of the K shutter samples of frame f (the centre when K = 1).
    std::vector<double> sample_frames(int frame) const;
    // The same times on the animation clock.
    std::vector<double> sample_ms(int frame) const;
};

// The clock of a scene's frames and camera shutter: K = camera.time_samples, 1 when the shutter is
// closed (close <= open).
struct SceneDesc;
ShotClock scene_clock(const SceneDesc& desc);

}  // namespace md3r
