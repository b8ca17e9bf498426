// renderer/shot/frame_metadata.cpp — software, camera and scene provenance attributes of a frame.
#include "renderer/shot/frame_metadata.h"

#include <cmath>

#include "renderer/core/sha256.h"
#include "renderer/core/version.h"

namespace md3r {

namespace {

constexpr float kDefaultSensorMm = 24.0f;  // what camera.focal_length assumes without sensor_height

std::string join_overrides(const std::vector<std::string>& overrides) {
    std::string out;
    for (const auto& o : overrides) out += (out.empty() ? "" : " ") + o;
    return out;
}

}  // namespace

void add_frame_metadata(const Shot& shot, const CameraState& mid, const Camera& camera, FrameImage& image) {
    const SceneDesc& d = shot.desc;
    image.attributes["software"] = std::string("md3render ") + kVersion;
    const float fov = mid.pose.fov_y_deg;
    const float sensor = d.camera.sensor_height_mm > 0.0f ? d.camera.sensor_height_mm : kDefaultSensorMm;
    const float focal = 0.5f * sensor / std::tan(0.5f * fov * 3.14159265358979f / 180.0f);
    image.extra_floats["camera:fov_deg"] = fov;
    image.extra_floats["camera:focal_length_mm"] = focal;
    image.extra_floats["camera:sensor_height_mm"] = sensor;
    image.extra_floats["camera:near"] = camera.near_clip;
    image.extra_floats["camera:far"] = camera.far_clip;
    image.extra_floats["camera:focus_distance"] = mid.focus_distance;
    // f-stop N = f / (2 r) with f in metres; 0 = pinhole.
    image.extra_floats["camera:fstop"] = mid.aperture_radius > 0.0f ? focal * 1e-3f / (2.0f * mid.aperture_radius) : 0.0f;
    image.extra["scene"] = d.file_name;
    image.extra["scene_sha256"] = sha256_hex(d.source_text);
    image.extra["scene_overrides"] = join_overrides(d.overrides);
}

}  // namespace md3r
