// renderer/accel/embree_query.cpp — closest-hit and any-hit queries (rtcIntersect1 / rtcOccluded1),
// each handed to the ray recorder when MD3R_RECORD_RAYS is set (ray_recorder.h).
#include "renderer/accel/embree_accel.h"

#include <cassert>
#include <cmath>

namespace md3r {

namespace {

// Embree (asserts on in Debian) aborts on a motion-blur ray outside [0, 1]: assert in debug,
// clamp in release. NaN maps to 0.
float shutter_time(float t) {
    assert(t >= 0.0f && t <= 1.0f && "Ray::time outside [0, 1]");
    if (!(t >= 0.0f)) return 0.0f;
    if (!(t <= 1.0f)) return 1.0f;
    return t;
}

// Fills an Embree ray; false if the ray cannot hit anything (non-finite input, empty interval).
bool to_rtc(const Ray& r, RTCRay& out) {
    if (!std::isfinite(r.origin.x) || !std::isfinite(r.origin.y) || !std::isfinite(r.origin.z) ||
        !std::isfinite(r.dir.x) || !std::isfinite(r.dir.y) || !std::isfinite(r.dir.z))
        return false;
    const float tnear = r.tmin > 0.0f ? r.tmin : 0.0f;   // also maps NaN to 0
    if (std::isnan(r.tmax) || !(r.tmax >= tnear)) return false;
    out.org_x = r.origin.x; out.org_y = r.origin.y; out.org_z = r.origin.z;
    out.dir_x = r.dir.x; out.dir_y = r.dir.y; out.dir_z = r.dir.z;
    out.tnear = tnear;
    out.tfar = r.tmax;
    out.time = shutter_time(r.time);
    out.mask = ~0u;
    out.id = 0;
    out.flags = 0;
    return true;
}

}  // namespace

bool EmbreeAccel::fill_hit(const RTCRayHit& rh, Hit& hit) const {
    vec3 ng(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
    uint32_t mesh_id;
    if (rh.hit.instID[0] != RTC_INVALID_GEOMETRY_ID) {
        // Instance hit: geomID is in the static scene, Ng in instance space.
        mesh_id = static_to_mesh_[rh.hit.geomID];
        ng = instance_normal_ * ng;
    } else {
        mesh_id = top_to_mesh_[rh.hit.geomID];
    }
    const float len = std::sqrt(ng.x * ng.x + ng.y * ng.y + ng.z * ng.z);
    hit.t = rh.ray.tfar;
    hit.mesh = mesh_id;
    hit.prim = rh.hit.primID;
    hit.u = rh.hit.u;
    hit.v = rh.hit.v;
    hit.ng = len > 0.0f ? ng / len : vec3(0.0f);
    return true;
}

bool EmbreeAccel::intersect(const Ray& ray, Hit& hit) const {
    if (!committed_) return false;
    RTCRayHit rh;
    if (!to_rtc(ray, rh.ray)) return false;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    rtcIntersect1(top_, &ctx, &rh);
    if (recorder_) [[unlikely]]
        recorder_->ray(recorder_id_, rh.ray, ray.tmax,
                       rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? kRecIntersectMiss : kRecIntersectHit);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    return fill_hit(rh, hit);
}

bool EmbreeAccel::occluded(const Ray& ray) const {
    if (!committed_) return false;
    RTCRay r;
    if (!to_rtc(ray, r)) return false;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    rtcOccluded1(top_, &ctx, &r);
    const bool blocked = r.tfar == -std::numeric_limits<float>::infinity();
    if (recorder_) [[unlikely]] recorder_->ray(recorder_id_, r, ray.tmax, blocked ? kRecOccludedBlocked : kRecOccludedClear);
    return blocked;
}

}  // namespace md3r
