// renderer/shot/frame_metadata.h — what a shot's frame records about itself in its EXR header
// (docs/aovs.md, "Metadata"): software (standard attribute, "md3render <version>"), the camera at
// the shutter centre as render:camera:* floats (fov_deg, focal_length_mm, sensor_height_mm, near,
// far, focus_distance, fstop), the scene file's name, SHA-256 and --set overrides
// (render:scene, render:scene_sha256, render:scene_overrides). The EXR writer adds chromaticities.
#pragma once

#include "renderer/camera/camera_path.h"
#include "renderer/shot/shot.h"

namespace md3r {

void add_frame_metadata(const Shot& shot, const CameraState& mid, const Camera& camera, FrameImage& image);

}  // namespace md3r
