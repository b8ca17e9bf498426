// renderer/shot/shot.h — the one home of the per-frame step. A scene description (parsed from a
// scene file by `render`, or built by `preview` and `export`) becomes a Shot: loaded assets,
// character rigs with their timelines, lights, ground, props, camera path and render settings
// (build_shot). prepare_frame(f) then gives the render-ready scene of frame f: every character posed
// at each shutter sample, the BVH committed, the camera pointed — in place, no copies.
// render_shot_frame adds the render, the frame's metadata, the denoiser and the AOV selection.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "loaders/scene/scene_desc.h"
#include "renderer/camera/camera_path.h"
#include "renderer/integrator/render_frame.h"
#include "renderer/shot/shot_clock.h"
#include "renderer/shot/shot_state.h"

namespace md3r {

// A moving aim point of the camera path (AimPoint::source indexes Shot::aims): a character's chest
// (tag_torso, else its placement) when `tag` is empty, else that tag of the character.
struct ShotAim {
    size_t character = 0;  // index into ShotState::characters()
    std::string tag;
};

struct Shot final : AimSources {
    SceneDesc desc;
    std::unique_ptr<ShotState> state;
    CameraPath camera;
    std::vector<ShotAim> aims;
    RenderSettings settings;
    ShotClock clock;

    vec3 aim_position(int source, double frame) const override;
    CameraState camera_at(double frame) const { return camera.at(frame, this); }
};

// The render-ready scene of one frame: `scene` is the shot's own (valid until the next
// prepare_frame), `settings` the shot's with the frame number, `mid` the camera at the shutter centre.
struct PreparedFrame {
    const RenderScene* scene = nullptr;
    RenderSettings settings;
    CameraState mid;
};

// Loads every asset the scene names and checks what the parser could not (animation names,
// tags, weapons). All errors are gathered (file:line:col located) into `errors`.
std::unique_ptr<Shot> build_shot(const SceneDesc& desc, std::vector<Error>& errors);

// Poses every character at the shutter samples of `frame`, commits the BVH, points the camera.
Expected<PreparedFrame> prepare_frame(Shot& shot, int frame);

// prepare_frame, render_frame, the frame's metadata, the denoiser (render.denoise) and select_aovs.
Expected<FrameImage> render_shot_frame(Shot& shot, int frame, RenderProgress* progress, RenderStats* stats);

// Keeps only the channels the scene asked for (beauty always; other channels such as noisy.* and
// half*.* always; with `denoised` also albedo, N and Z, the denoiser's features, and the motion
// forward.*/backward.* the temporal pass reprojects with).
void select_aovs(const SceneOutput& out, FrameImage& image, bool denoised = false);

}  // namespace md3r
