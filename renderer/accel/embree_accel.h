// renderer/accel/embree_accel.h — the Embree 3 implementation of Accel.
//
// Layout: one top-level scene holding one triangle geometry per dynamic mesh and per small static
// mesh (at most kInlineStaticMaxTriangles: a ground, small props; committed once, HIGH quality),
// plus (once a larger static mesh exists) one identity instance of a separate static scene (HIGH
// quality, committed only when a static mesh was added), so that big props are not rebuilt with
// the characters every frame while small ones cost their rays no instance traversal. One RTCDevice per Accel, created with the default config,
// so each Accel's error callback reports only its own errors.
#pragma once

#include <embree3/rtcore.h>

#include <memory>
#include <vector>

#include "renderer/accel/accel.h"
#include "renderer/accel/ray_filter.h"
#include "renderer/accel/embree_device.h"
#include "renderer/accel/ray_recorder.h"

namespace md3r {

class EmbreeAccel final : public Accel {
public:
    // Static meshes up to this size live in the top-level scene (rebuilding them with the dynamic
    // ones costs well under a millisecond); larger ones in the instanced static scene.
    static constexpr uint32_t kInlineStaticMaxTriangles = 4096;

    explicit EmbreeAccel(BvhPolicy policy);
    ~EmbreeAccel() override;
    Expected<void> init();

    uint32_t add_dynamic_mesh(const TriangleMesh& mesh) override;
    uint32_t add_static_mesh(const TriangleMesh& mesh) override;
    Expected<void> commit_frame() override;
    bool intersect(const Ray& ray, Hit& hit) const override;
    bool occluded(const Ray& ray) const override;
    const TriangleMesh& mesh(uint32_t id) const override { return *meshes_[id]; }
    AccelStats stats() const override { return stats_; }
    BvhPolicy policy() const override { return policy_; }
    void set_expected_rays(uint64_t rays_per_frame) override { expected_rays_ = rays_per_frame; }
    void force_rebuild_every(int n) override { rebuild_every_ = n; }

private:
    struct Geom {
        RTCGeometry g = nullptr;
        uint32_t mesh_id = 0;
        int steps = 1;
        std::unique_ptr<RayFilterData> filter;
    };
    uint32_t add_mesh(const TriangleMesh& mesh, bool dynamic);
    // Commits a static geometry once (HIGH quality), attaches it to `scene` and maps its geomID.
    void attach_static(Geom rec, RTCScene scene, std::vector<uint32_t>& geom_to_mesh);
    RTCGeometry make_geometry(const TriangleMesh& mesh, Geom& rec);
    void apply_settings(BvhPolicy eff);
    bool fill_hit(const RTCRayHit& rh, Hit& hit) const;

    BvhPolicy policy_;
    EmbreeDevice device_;
    RTCScene top_ = nullptr;
    RTCScene static_ = nullptr;
    RTCGeometry instance_ = nullptr;
    unsigned instance_geom_id_ = RTC_INVALID_GEOMETRY_ID;
    mat3 instance_normal_{1.0f};   // inverse transpose of the static instance (identity)

    std::vector<const TriangleMesh*> meshes_;
    std::vector<Geom> dynamic_, static_geoms_;
    std::vector<uint32_t> top_to_mesh_, static_to_mesh_;   // geomID → mesh id

    std::string pending_error_;
    bool static_dirty_ = false;
    bool geometry_set_changed_ = true;
    bool committed_ = false;
    bool settings_applied_ = false;
    BvhPolicy applied_ = BvhPolicy::Rebuild;
    uint64_t expected_rays_ = 0;
    int rebuild_every_ = 0;
    int commits_since_build_ = 0;
    AccelStats stats_;
    RayRecorder* recorder_ = nullptr;   // MD3R_RECORD_RAYS (ray_recorder.h); nullptr: off
    uint32_t recorder_id_ = 0;
};

}  // namespace md3r
