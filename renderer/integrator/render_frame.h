// renderer/integrator/render_frame.h — render one frame of a RenderScene into a FrameImage.
#pragma once

#include "loaders/base/expected.h"
#include "renderer/core/frame_image.h"
#include "renderer/integrator/render_scene.h"

namespace md3r {

// Tiles run in parallel (TBB inside a task_arena of settings.threads); every random number is
// keyed by (seed, frame, pixel, sample, dimension), so the image is bit-identical for any thread
// count and tile size. Fails on invalid settings / no accel / cancellation. The FrameImage carries
// frame, spp, render_seconds, camera matrices (shutter centre) and extra["rays"],
// extra["mrays_per_s"]; `stats` (optional) gets the same counts.
Expected<FrameImage> render_frame(const RenderScene& scene, const RenderSettings& settings,
                                  RenderProgress* progress = nullptr, RenderStats* stats = nullptr);

}  // namespace md3r
