// renderer/camera/camera_path.cpp — keyframed, static and turntable camera motion.
#include "renderer/camera/camera_path.h"

#include <algorithm>
#include <cmath>

namespace md3r {

vec3 catmull_rom(const vec3& p0, const vec3& p1, const vec3& p2, const vec3& p3, float s) {
    const float s2 = s * s, s3 = s2 * s;
    return 0.5f * ((2.0f * p1) + (-p0 + p2) * s + (2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3) * s2 +
                   (-p0 + 3.0f * p1 - 3.0f * p2 + p3) * s3);
}

namespace {

vec3 resolve(const AimPoint& a, double frame, const AimSources* sources) {
    if (a.source < 0) return a.point;
    return sources ? sources->aim_position(a.source, frame) : vec3(0.0f);
}

vec3 look_at_of(const std::optional<AimPoint>& a, const vec3& position, double frame, const AimSources* sources) {
    return a ? resolve(*a, frame, sources) : position + vec3(0, 0, -1);
}

}  // namespace

double Turntable::angle_deg(double frame) const {
    const double span = std::max(1.0, end_frame - start_frame + 1.0);
    return start_angle_deg + 360.0 * turns * (frame - start_frame) / span;
}

CameraPath CameraPath::fixed(vec3 position, std::optional<AimPoint> look_at, float fov_deg) {
    CameraPath p;
    p.mode_ = Mode::Static;
    p.position_ = position;
    p.look_at_ = look_at;
    p.fov_deg_ = fov_deg;
    return p;
}

CameraPath CameraPath::keyed(std::vector<CameraKey> keys, Interp interp) {
    CameraPath p;
    p.mode_ = Mode::Keys;
    std::stable_sort(keys.begin(), keys.end(), [](const CameraKey& a, const CameraKey& b) { return a.frame < b.frame; });
    p.keys_ = std::move(keys);
    p.interp_ = interp;
    return p;
}

CameraPath CameraPath::orbit(Turntable t, float fov_deg) {
    CameraPath p;
    p.mode_ = Mode::Turntable;
    p.turntable_ = std::move(t);
    p.fov_deg_ = fov_deg;
    return p;
}

CameraState CameraPath::at(double frame, const AimSources* sources) const {
    CameraState st;
    st.pose.up = up;
    st.aperture_radius = aperture_radius;
    float focus = focus_distance;
    switch (mode_) {
        case Mode::Static:
            st.pose.position = position_;
            st.pose.look_at = look_at_of(look_at_, position_, frame, sources);
            st.pose.fov_y_deg = fov_deg_;
            break;
        case Mode::Turntable: {
            const Turntable& t = turntable_;
            const vec3 c = resolve(t.target, frame, sources);
            const double a = glm::radians(t.angle_deg(frame));
            vec3 offset(static_cast<float>(std::sin(a)) * t.radius, t.height, static_cast<float>(std::cos(a)) * t.radius);
            if (t.tilt_deg != 0.0f) {
                const float ct = std::cos(glm::radians(t.tilt_deg)), sn = std::sin(glm::radians(t.tilt_deg));
                offset = vec3(offset.x, offset.y * ct - offset.z * sn, offset.y * sn + offset.z * ct);
            }
            st.pose.position = c + offset;
            st.pose.look_at = c;
            st.pose.fov_y_deg = fov_deg_;
            break;
        }
        case Mode::Keys: {
            if (keys_.empty()) break;
            auto it = std::upper_bound(keys_.begin(), keys_.end(), frame,
                                       [](double f, const CameraKey& k) { return f < k.frame; });
            size_t i1 = static_cast<size_t>(it - keys_.begin());
            if (i1 == 0 || i1 >= keys_.size()) {
                const CameraKey& k = i1 == 0 ? keys_.front() : keys_.back();
                st.pose.position = k.position;
                st.pose.look_at = look_at_of(k.look_at, k.position, frame, sources);
                st.pose.fov_y_deg = k.fov_deg;
                focus = k.focus_distance;
                st.aperture_radius = k.aperture_radius;
                break;
            }
            size_t i0 = i1 - 1;
            const CameraKey& a = keys_[i0];
            const CameraKey& b = keys_[i1];
            const float s = static_cast<float>((frame - a.frame) / std::max(1e-9, b.frame - a.frame));
            if (interp_ == Interp::CatmullRom) {
                const vec3& p0 = keys_[i0 > 0 ? i0 - 1 : i0].position;
                const vec3& p3 = keys_[std::min(i1 + 1, keys_.size() - 1)].position;
                st.pose.position = catmull_rom(p0, a.position, b.position, p3, s);
            } else {
                st.pose.position = glm::mix(a.position, b.position, s);
            }
            const float w = smooth01(s);
            const vec3 la = look_at_of(a.look_at, a.position, frame, sources);
            const vec3 lb = look_at_of(b.look_at, b.position, frame, sources);
            st.pose.look_at = glm::mix(la, lb, w);
            st.pose.fov_y_deg = glm::mix(a.fov_deg, b.fov_deg, w);
            focus = glm::mix(a.focus_distance, b.focus_distance, w);
            st.aperture_radius = glm::mix(a.aperture_radius, b.aperture_radius, w);
            break;
        }
    }
    st.focus_distance = focus > 0.0f ? focus : std::max(1e-3f, glm::distance(st.pose.position, st.pose.look_at));
    return st;
}

}  // namespace md3r
