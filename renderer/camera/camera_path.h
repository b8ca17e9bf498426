// renderer/camera/camera_path.h — camera motion over time: a static pose, keyframes (linear or
// Catmull-Rom positions, smooth look-at / fov / focus), or a turntable orbit. Aim points are data: a
// world point, or a moving source (a character's tag) that the path's owner numbers and resolves
// through AimSources at the same time.
#pragma once

#include <optional>
#include <vector>

#include "renderer/camera/camera.h"

namespace md3r {

// An aim point: the world point `point`, or, with source >= 0, the moving point number `source`
// of the AimSources passed to CameraPath::at (e.g. a character's tag_head).
struct AimPoint {
    vec3 point{0.0f};
    int source = -1;
    static AimPoint fixed(vec3 p) { return AimPoint{p, -1}; }
    static AimPoint moving(int source) { return AimPoint{vec3(0.0f), source}; }
};

// Where moving aim points are at a time in frames.
class AimSources {
public:
    virtual vec3 aim_position(int source, double frame) const = 0;

protected:
    ~AimSources() = default;
};

struct CameraKey {
    double frame = 0.0;
    vec3 position{0.0f};
    std::optional<AimPoint> look_at;  // none: straight ahead (-Z)
    float fov_deg = 40.0f;
    float focus_distance = 0.0f;  // 0 = distance to the look-at point
    float aperture_radius = 0.0f;
};

struct Turntable {
    AimPoint target;
    float radius = 3.0f;
    float height = 0.0f;          // above the target
    float turns = 1.0f;           // over [start_frame, end_frame + 1)
    float start_angle_deg = 0.0f; // 0 = on the +Z side of the target (in front of a yaw-0 character)
    float tilt_deg = 0.0f;        // tilts the orbit plane about the X axis
    double start_frame = 1.0, end_frame = 1.0;
    // Angle of the orbit at a frame (degrees); the whole range makes `turns` full turns, so a
    // looping turntable's last frame is one step short of the first.
    double angle_deg(double frame) const;
};

struct CameraState {
    CameraPose pose;
    float focus_distance = 1.0f;
    float aperture_radius = 0.0f;
};

class CameraPath {
public:
    enum class Mode { Static, Keys, Turntable };
    enum class Interp { Linear, CatmullRom };

    static CameraPath fixed(vec3 position, std::optional<AimPoint> look_at, float fov_deg);
    static CameraPath keyed(std::vector<CameraKey> keys, Interp interp);
    static CameraPath orbit(Turntable t, float fov_deg);

    vec3 up{0.0f, 1.0f, 0.0f};
    float focus_distance = 0.0f;    // static / turntable; 0 = distance to target
    float aperture_radius = 0.0f;

    // The camera at a time in frames; moving aim points come from `sources` (at the origin without).
    CameraState at(double frame, const AimSources* sources = nullptr) const;

private:
    Mode mode_ = Mode::Static;
    Interp interp_ = Interp::Linear;
    std::vector<CameraKey> keys_;
    Turntable turntable_;
    vec3 position_{0.0f};
    std::optional<AimPoint> look_at_;
    float fov_deg_ = 40.0f;
};

// Centripetal-free uniform Catmull-Rom through p1..p2 at s in [0,1] (p0, p3 neighbours).
vec3 catmull_rom(const vec3& p0, const vec3& p1, const vec3& p2, const vec3& p3, float s);
inline float smooth01(float s) { return s * s * (3.0f - 2.0f * s); }

}  // namespace md3r
