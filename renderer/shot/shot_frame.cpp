// renderer/shot/shot_frame.cpp — the per-frame step: shutter sample times → character poses (and the
// neighbour frames' poses, for the motion vectors) → BVH commit → camera poses (prepare_frame); then
// render, metadata, denoise, AOV selection.
#include <algorithm>
#include <array>
#include <cmath>

#include "renderer/denoise/frame_denoise.h"
#include "renderer/shot/frame_metadata.h"
#include "renderer/shot/shot.h"

namespace md3r {

namespace {

// SceneCameraMode::Framed: a three-quarter view from the characters' front left, slightly above,
// at the distance where the sphere around their bounds [lo, hi] (as posed at time step 0) fills the fov.
CameraState framed_camera(vec3 lo, vec3 hi, const SceneCamera& cam, float aperture_radius) {
    const vec3 centre = 0.5f * (lo + hi);
    const float radius = 0.5f * glm::length(hi - lo);
    const float fov = cam.fov_deg;
    const float dist = radius / std::sin(glm::radians(fov) * 0.5f) * 1.05f;
    const float azimuth = glm::radians(35.0f);
    const vec3 dir = glm::normalize(vec3(std::sin(azimuth), 0.25f, std::cos(azimuth)));
    CameraState s;
    s.pose = CameraPose{centre + dir * dist, centre, cam.up, fov};
    s.focus_distance = dist;
    s.aperture_radius = aperture_radius;
    return s;
}

}  // namespace

Expected<PreparedFrame> prepare_frame(Shot& shot, int frame) {
    const ShotClock& clock = shot.clock;
    const double centre = clock.shutter_centre(frame);
    // The previous and the next frame's shutter centres: the motion vectors' ends (docs/aovs.md).
    const std::array<double, 2> neighbours{centre - 1.0, centre + 1.0};
    if (auto r = shot.state->update(clock.sample_ms(frame), {clock.ms(neighbours[0]), clock.ms(neighbours[1])}); !r)
        return fail(r.error());
    PreparedFrame out;
    RenderScene& scene = shot.state->scene();
    scene.camera.poses.clear();
    if (shot.desc.camera.mode == SceneCameraMode::Framed) {
        // Framed on this frame's pose, still within the frame; framed on theirs at the neighbours,
        // so the motion vectors hold the camera's own move between frames.
        vec3 lo, hi;
        shot.state->character_bounds(lo, hi);
        out.mid = framed_camera(lo, hi, shot.desc.camera, shot.camera.aperture_radius);
        scene.camera.poses.assign(static_cast<size_t>(clock.time_samples), out.mid.pose);
        std::array<CameraPose, 2> around{out.mid.pose, out.mid.pose};
        for (int i = 0; i < 2; ++i)
            if (shot.state->character_bounds_at_neighbour(i, lo, hi))
                around[static_cast<size_t>(i)] = framed_camera(lo, hi, shot.desc.camera, shot.camera.aperture_radius).pose;
        scene.camera.neighbour_poses = around;
    } else {
        for (double f : clock.sample_frames(frame)) scene.camera.poses.push_back(shot.camera_at(f).pose);
        out.mid = shot.camera_at(centre);
        scene.camera.neighbour_poses =
            std::array<CameraPose, 2>{shot.camera_at(neighbours[0]).pose, shot.camera_at(neighbours[1]).pose};
    }
    scene.camera.width = shot.settings.width;
    scene.camera.height = shot.settings.height;
    scene.camera.focus_distance = out.mid.focus_distance;
    scene.camera.shutter_frames = clock.shutter_frames();
    scene.camera.aperture_radius = out.mid.aperture_radius;
    scene.camera.prepare();
    out.scene = &scene;
    out.settings = shot.settings;
    out.settings.frame = frame;
    return out;
}

Expected<FrameImage> render_shot_frame(Shot& shot, int frame, RenderProgress* progress, RenderStats* stats) {
    MD3R_TRY(PreparedFrame pf, prepare_frame(shot, frame));
    auto img = render_frame(*pf.scene, pf.settings, progress, stats);
    if (!img) return img;
    img->frames_per_second = shot.clock.fps;
    if (pf.settings.cryptomatte_levels > 0) shot.state->mattes().add_metadata(*img, pf.scene->crypto_layers);
    add_frame_metadata(shot, pf.mid, pf.scene->camera, *img);
    if (shot.desc.render.denoise) {
        DenoiseOptions opt;
        opt.threads = pf.settings.threads;
        if (auto r = denoise_frame(*img, opt, "frame " + std::to_string(frame)); !r) return fail(r.error());
    }
    select_aovs(shot.desc.output, *img, shot.desc.render.denoise);
    return img;
}

void select_aovs(const SceneOutput& out, FrameImage& image, bool denoised) {
    auto wanted = [&](const std::string& name) {
        if (name == "R" || name == "G" || name == "B" || name == "A") return true;
        // A denoised frame keeps the features the denoiser used, so `md3render denoise` can redo it,
        // and the motion (0 when nothing moves), so `md3render denoise --temporal` can reproject.
        if (denoised && (name.rfind("albedo.", 0) == 0 || name.rfind("N.", 0) == 0 || name == "Z")) return true;
        if (denoised && (name.rfind("forward.", 0) == 0 || name.rfind("backward.", 0) == 0)) return true;
        auto has = [&](SceneAov a) { return std::find(out.aovs.begin(), out.aovs.end(), a) != out.aovs.end(); };
        if (name.rfind("albedo.", 0) == 0) return has(SceneAov::Albedo);
        if (name.rfind("N.", 0) == 0) return has(SceneAov::Normal);
        if (name == "Z") return has(SceneAov::Depth);
        if (name.rfind("id.", 0) == 0) return has(SceneAov::Id);
        if (name.rfind("forward.", 0) == 0 || name.rfind("backward.", 0) == 0) return has(SceneAov::Motion);
        return true;
    };
    std::vector<OutputChannel> kept;
    for (auto& c : image.channels)
        if (wanted(c.name)) kept.push_back(std::move(c));
    image.channels = std::move(kept);
}

}  // namespace md3r
