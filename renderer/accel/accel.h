// renderer/accel/accel.h — ray queries over the scene's triangle meshes. The only module that
// includes Embree. It knows TriangleMesh and AlphaMask, nothing about MD3 or textures.
//
// Dynamic meshes (characters) are registered once and re-committed every frame after their vertex
// arrays were rewritten (commit_frame). Static meshes (props, ground) go into their own scene,
// built once at high quality and instanced into the top level.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "loaders/base/expected.h"
#include "renderer/core/mesh.h"
#include "renderer/core/ray.h"

namespace md3r {

enum class BvhPolicy { Refit, Rebuild, Auto };

struct AccelStats {
    double last_commit_ms = 0.0;
    bool last_commit_refit = false;   // true when the refit builder was used for this commit
    // Refit or Rebuild: the settings the last commit applied (Auto resolved, see bvh_policy.h).
    BvhPolicy last_commit_policy = BvhPolicy::Rebuild;
    uint64_t commits = 0;             // successful commit_frame calls so far
};

struct Hit {
    float t = 0.0f;
    uint32_t mesh = 0;    // index returned by add_*_mesh
    uint32_t prim = 0;    // triangle index inside that mesh
    float u = 0.0f, v = 0.0f;  // barycentrics: p = (1-u-v) p0 + u p1 + v p2
    vec3 ng{0.0f};        // geometric normal, world space, unit, (p1-p0)x(p2-p0) direction
};

class Accel {
public:
    static Expected<std::unique_ptr<Accel>> create(BvhPolicy policy = BvhPolicy::Auto);
    virtual ~Accel() = default;

    // The mesh must outlive the Accel and keep its array addresses (sizes fixed after adding).
    virtual uint32_t add_dynamic_mesh(const TriangleMesh& mesh) = 0;
    virtual uint32_t add_static_mesh(const TriangleMesh& mesh) = 0;
    // After rewriting the vertex arrays of dynamic meshes: update buffers, commit geometries and
    // the scene. Must be called before the first query and after every change.
    virtual Expected<void> commit_frame() = 0;

    // Closest hit in (ray.tmin, ray.tmax); thread-safe after commit_frame.
    virtual bool intersect(const Ray& ray, Hit& hit) const = 0;
    // Any hit in (ray.tmin, ray.tmax).
    virtual bool occluded(const Ray& ray) const = 0;

    virtual const TriangleMesh& mesh(uint32_t id) const = 0;
    virtual AccelStats stats() const = 0;
    virtual BvhPolicy policy() const = 0;   // as requested at create (may be Auto)

    // Auto policy input: rays the caller expects to trace per frame (0 = unknown → Rebuild).
    // Auto picks Refit only for single-step dynamic geometry and at most
    // kAutoRefitMaxRaysPerFrame rays (renderer/accel/bvh_policy.h, docs/decisions/bvh-update.md).
    virtual void set_expected_rays(uint64_t rays_per_frame) = 0;
    // Refit settings only: make every n-th commit a full rebuild (n <= 0: never, the default).
    virtual void force_rebuild_every(int n) = 0;
};

}  // namespace md3r
