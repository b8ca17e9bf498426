// renderer/camera/camera.cpp — pose interpolation, thin-lens ray generation, projection matrices.
#include "renderer/camera/camera.h"

#include <algorithm>
#include <cmath>

#include "renderer/core/sampling.h"

namespace md3r {

namespace {

using Basis = CameraFrame;

bool same_pose(const CameraPose& a, const CameraPose& b) {
    return a.position == b.position && a.look_at == b.look_at && a.up == b.up && a.fov_y_deg == b.fov_y_deg;
}

Basis basis_of(const CameraPose& p) {
    Basis b;
    b.pos = p.position;
    vec3 f = p.look_at - p.position;
    if (glm::dot(f, f) < 1e-20f) f = vec3(0, 0, -1);
    b.fwd = glm::normalize(f);
    vec3 r = glm::cross(b.fwd, p.up);
    if (glm::dot(r, r) < 1e-12f) r = glm::cross(b.fwd, std::fabs(b.fwd.y) < 0.9f ? vec3(0, 1, 0) : vec3(1, 0, 0));
    b.right = glm::normalize(r);
    b.up = glm::cross(b.right, b.fwd);
    const float fov = std::clamp(p.fov_y_deg, 1e-3f, 179.0f);
    b.tan_half = std::tan(glm::radians(fov) * 0.5f);
    return b;
}

}  // namespace

float fov_from_focal_length(float focal_mm, float sensor_height_mm) {
    if (focal_mm <= 0.0f) return 40.0f;
    return glm::degrees(2.0f * std::atan(0.5f * sensor_height_mm / focal_mm));
}

float aperture_radius_from_fstop(float focal_mm, float fstop) {
    if (fstop <= 0.0f) return 0.0f;
    return 0.5f * (focal_mm / fstop) * 0.001f;
}

CameraPose Camera::pose_at(float time) const {
    if (poses.empty()) return CameraPose{};
    const int k = static_cast<int>(poses.size());
    if (k == 1) return poses[0];
    const float s = std::clamp(time, 0.0f, 1.0f) * static_cast<float>(k - 1);
    const int i = std::min(static_cast<int>(s), k - 2);
    const float f = s - static_cast<float>(i);
    const CameraPose& a = poses[i];
    const CameraPose& b = poses[i + 1];
    CameraPose r;
    r.position = glm::mix(a.position, b.position, f);
    r.look_at = glm::mix(a.look_at, b.look_at, f);
    r.up = glm::mix(a.up, b.up, f);
    r.fov_y_deg = a.fov_y_deg + (b.fov_y_deg - a.fov_y_deg) * f;
    return r;
}

void Camera::prepare() {
    cached_neighbours_ = neighbour_poses.has_value();
    if (cached_neighbours_)
        for (size_t i = 0; i < 2; ++i) {
            cached_neighbour_poses_[i] = (*neighbour_poses)[i];
            cached_neighbour_frames_[i] = basis_of(cached_neighbour_poses_[i]);
        }
    cached_ = poses.size() == 1;
    if (!cached_) return;
    cached_pose_ = poses[0];
    cached_frame_ = basis_of(cached_pose_);
}

bool Camera::still_between_frames() const {
    if (!is_static()) return false;
    if (!neighbour_poses || poses.empty()) return true;
    return same_pose((*neighbour_poses)[0], poses[0]) && same_pose((*neighbour_poses)[1], poses[0]);
}

bool Camera::prepared_for(int w, int h) const {
    if (width != w || height != h) return false;
    return poses.size() == 1 ? cached_ && same_pose(poses[0], cached_pose_) : !cached_;
}

CameraFrame Camera::frame_at(float time) const {
    if (cached_ && poses.size() == 1 && same_pose(poses[0], cached_pose_)) return cached_frame_;
    return basis_of(pose_at(time));
}

float Camera::view_depth(const vec3& p, float time) const {
    const Basis b = frame_at(time);
    return glm::dot(p - b.pos, b.fwd);
}

namespace {

// The ray through film position f from lens point `lens` (camera space; 0 for a pinhole).
void make_ray(const Basis& b, float w, float h, float aperture, float focus_distance, vec2 f, const vec3& lens, vec3& o,
              vec3& d) {
    const float sx = (2.0f * f.x / w - 1.0f) * b.tan_half * (w / h);
    const float sy = (1.0f - 2.0f * f.y / h) * b.tan_half;
    const vec3 c(sx, sy, 1.0f);  // (right, up, forward) with forward distance 1
    vec3 oc(0.0f), dc = c;
    if (aperture > 0.0f) {
        const vec3 focus = c * std::max(focus_distance, 1e-4f);
        oc = lens;
        dc = focus - lens;
    }
    o = b.pos + oc.x * b.right + oc.y * b.up + oc.z * b.fwd;
    d = glm::normalize(dc.x * b.right + dc.y * b.up + dc.z * b.fwd);
}

}  // namespace

CameraRay Camera::generate_ray(vec2 film, vec2 lens_u, float time, bool differentials) const {
    CameraRay cr;
    cr.ray.time = std::clamp(time, 0.0f, 1.0f);
    cr.ray.tmin = 0.0f;
    cr.film = film;
    if (aperture_radius > 0.0f) {
        const vec2 d = sample_concentric_disk(lens_u) * aperture_radius;
        cr.lens = vec3(d.x, d.y, 0.0f);
    }
    const Basis b = frame_at(time);
    const float w = static_cast<float>(std::max(width, 1)), h = static_cast<float>(std::max(height, 1));
    make_ray(b, w, h, aperture_radius, focus_distance, film, cr.lens, cr.ray.origin, cr.ray.dir);
    cr.differentials = false;
    if (differentials) add_differentials(cr);
    return cr;
}

void Camera::add_differentials(CameraRay& cr) const {
    if (cr.differentials) return;
    // frame_at of the unclamped time generate_ray was given and of the clamped one agree: the
    // pose is looked up at the clamped time either way.
    const Basis b = frame_at(cr.ray.time);
    const float w = static_cast<float>(std::max(width, 1)), h = static_cast<float>(std::max(height, 1));
    make_ray(b, w, h, aperture_radius, focus_distance, cr.film + vec2(1.0f, 0.0f), cr.lens, cr.dx_origin, cr.dx_dir);
    make_ray(b, w, h, aperture_radius, focus_distance, cr.film + vec2(0.0f, 1.0f), cr.lens, cr.dy_origin, cr.dy_dir);
    cr.differentials = true;
}

mat4 Camera::world_to_camera(float time) const {
    const Basis b = frame_at(time);
    return glm::lookAt(b.pos, b.pos + b.fwd, b.up);
}

mat4 Camera::world_to_ndc(float time) const {
    const CameraPose p = pose_at(time);
    const float fov = glm::radians(std::clamp(p.fov_y_deg, 1e-3f, 179.0f));
    return glm::perspective(fov, aspect(), near_clip, far_clip) * world_to_camera(time);
}

bool Camera::project(const vec3& p, float time, vec2& film) const { return project_in(frame_at(time), p, film); }

bool Camera::project_at_neighbour(const vec3& p, int which, vec2& film) const {
    if (!neighbour_poses) return false;
    const size_t i = static_cast<size_t>(which);
    const CameraPose& pose = (*neighbour_poses)[i];
    if (cached_neighbours_ && same_pose(pose, cached_neighbour_poses_[i])) return project_in(cached_neighbour_frames_[i], p, film);
    return project_in(basis_of(pose), p, film);
}

bool Camera::project_in(const CameraFrame& b, const vec3& p, vec2& film) const {
    const vec3 d = p - b.pos;
    const float z = glm::dot(d, b.fwd);
    if (z <= 1e-8f) return false;
    const float w = static_cast<float>(std::max(width, 1)), h = static_cast<float>(std::max(height, 1));
    const float sx = glm::dot(d, b.right) / (z * b.tan_half * (w / h));
    const float sy = glm::dot(d, b.up) / (z * b.tan_half);
    film = vec2((sx + 1.0f) * 0.5f * w, (1.0f - sy) * 0.5f * h);
    return true;
}

}  // namespace md3r
