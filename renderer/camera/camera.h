// renderer/camera/camera.h — thin-lens perspective camera with K poses across the shutter.
//
// Conventions: film coordinates are continuous pixels, x right, y down, (0,0) = top-left corner of
// the image. Camera space is OpenGL-like: right-handed, the camera looks down -Z, +Y up, +X right.
// The ray's time in [0,1] selects a pose: poses are equidistant across the shutter and lerped
// between the two that bracket time * (K - 1), exactly as the meshes' time steps, so camera motion
// blur uses the same time samples as the characters.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "loaders/base/math.h"
#include "renderer/core/ray.h"

namespace md3r {

struct CameraPose {
    vec3 position{0.0f, 0.0f, 0.0f};
    vec3 look_at{0.0f, 0.0f, -1.0f};
    vec3 up{0.0f, 1.0f, 0.0f};
    float fov_y_deg = 40.0f;  // full vertical field of view
};

// A primary ray plus its x/y differential rays (one pixel apart, same lens and time sample).
struct CameraRay {
    Ray ray;
    vec3 dx_origin{0.0f}, dx_dir{0.0f};
    vec3 dy_origin{0.0f}, dy_dir{0.0f};
    // Without differentials (generate_ray(..., false)) the dx/dy rays are left for
    // Camera::add_differentials, which needs the sample's film position and lens point.
    bool differentials = true;
    vec2 film{0.0f};
    vec3 lens{0.0f};
};

// Vertical fov (degrees) of a lens of focal length f (mm) on a sensor of the given height (mm).
float fov_from_focal_length(float focal_mm, float sensor_height_mm);
// Aperture radius in metres of focal length f (mm) at f-stop N: (f / N) / 2.
float aperture_radius_from_fstop(float focal_mm, float fstop);

// The camera's orthonormal frame at one time.
struct CameraFrame {
    vec3 pos{0.0f}, right{1, 0, 0}, up{0, 1, 0}, fwd{0, 0, -1};  // fwd = viewing direction (camera -Z)
    float tan_half = 0.364f;
};

class Camera {
public:
    std::vector<CameraPose> poses{CameraPose{}};  // K >= 1 poses, shutter open .. close
    int width = 64, height = 64;
    float aperture_radius = 0.0f;  // metres; 0 = pinhole
    float focus_distance = 1.0f;   // metres, along the view axis
    float near_clip = 0.01f, far_clip = 1000.0f;  // only for world_to_ndc
    // Length of the shutter in frames (the poses span it). Without neighbour_poses the motion AOV
    // divides the film displacement over the shutter by it to give pixels per frame (0 =
    // instantaneous shutter: no motion measured).
    float shutter_frames = 1.0f;
    // The poses at the previous and the next frame's shutter centres (the per-frame step sets them):
    // the motion AOV is then the film displacement to those frames (docs/aovs.md).
    std::optional<std::array<CameraPose, 2>> neighbour_poses;

    CameraPose pose_at(float time) const;
    // True when the camera has one pose for the whole shutter (its frame does not depend on time).
    bool is_static() const { return poses.size() <= 1; }
    // True when it is static and its neighbour poses (if any) are that pose: the camera does not move
    // between the previous, this and the next frame.
    bool still_between_frames() const;
    // Caches the frame of a single-pose (static) camera, so per-ray calls skip rebuilding it (and
    // the neighbour poses' frames); a cache is used only while its poses are unchanged (render_frame
    // calls this).
    void prepare();
    // True when prepare() has run for the current poses at this resolution (render_frame then
    // renders the scene as it is, without a copy of it).
    bool prepared_for(int w, int h) const;
    CameraFrame frame_at(float time) const;
    // Distance of a world point along the view axis (camera-space -z) at time.
    float view_depth(const vec3& p, float time) const;
    // Ray through film point (pixels), lens sample in [0,1)^2, time in [0,1].
    // differentials = false skips the dx/dy rays (most camera samples never need them: only a
    // textured first hit does); add_differentials adds exactly the rays generate_ray would have.
    CameraRay generate_ray(vec2 film, vec2 lens_u, float time, bool differentials = true) const;
    void add_differentials(CameraRay& cr) const;
    // World → camera (view) matrix at time.
    mat4 world_to_camera(float time) const;
    // World → NDC ([-1,1]^3, OpenGL projection) at time, aspect = width / height.
    mat4 world_to_ndc(float time) const;
    // Film position (pixels) of a world point at time; false when behind the camera.
    bool project(const vec3& p, float time, vec2& film) const;
    // The same at neighbour pose `which` (0 previous, 1 next frame); false without neighbour_poses.
    bool project_at_neighbour(const vec3& p, int which, vec2& film) const;
    float aspect() const { return height > 0 ? static_cast<float>(width) / static_cast<float>(height) : 1.0f; }

private:
    bool project_in(const CameraFrame& frame, const vec3& p, vec2& film) const;
    bool cached_ = false;
    CameraPose cached_pose_;
    CameraFrame cached_frame_;
    // The neighbour poses' frames as of prepare(), used while neighbour_poses still holds them.
    bool cached_neighbours_ = false;
    std::array<CameraPose, 2> cached_neighbour_poses_;
    std::array<CameraFrame, 2> cached_neighbour_frames_;
};

}  // namespace md3r
