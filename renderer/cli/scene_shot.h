// renderer/cli/scene_shot.h — a parsed scene file turned into a renderable shot: characters with
// their animation timelines, camera path, lights, ground and props; then one frame at a time:
// shutter sample times → poses → vertices → commit → render.
#pragma once

#include <memory>
#include <vector>

#include "loaders/scene/scene_desc.h"
#include "renderer/camera/camera_path.h"
#include "renderer/cli/shot_state.h"
#include "renderer/integrator/render_frame.h"

namespace md3r::cli {

struct Shot {
    SceneDesc desc;
    std::unique_ptr<ShotState> state;
    CameraPath camera;
    RenderSettings settings;
    int time_samples = 1;

    // Frame times (in frames) of the K shutter samples of frame f.
    std::vector<double> sample_frames(int frame) const;
    // Seconds → ms helper for the animation clock.
    double frame_to_ms(double frame) const { return frame / desc.frames.fps * 1000.0; }
};

// Loads every asset the scene names and checks what the parser could not (animation names,
// tags, weapons). All errors are gathered (file:line:col located) into `errors`.
std::unique_ptr<Shot> build_shot(const SceneDesc& desc, std::vector<Error>& errors);

// Poses, commits and renders frame `frame`.
Expected<FrameImage> render_shot_frame(Shot& shot, int frame, RenderProgress* progress, RenderStats* stats);

// Keeps only the channels the scene asked for (beauty always; other channels such as noisy.* and
// half*.* always; with `denoised` also albedo, N and Z, the denoiser's features).
void select_aovs(const SceneOutput& out, FrameImage& image, bool denoised = false);

}  // namespace md3r::cli
