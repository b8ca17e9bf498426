// renderer/accel/ray_filter.cpp — the visibility filters: back faces, alpha mask, shadowless meshes.
#include "renderer/accel/ray_filter.h"

namespace md3r {

bool needs_intersect_filter(const TriangleMesh& m) { return m.alpha || m.visibility.one_sided; }
bool needs_occluded_filter(const TriangleMesh& m) { return needs_intersect_filter(m) || !m.visibility.occludes; }

bool alpha_keeps(const TriangleMesh& mesh, uint32_t prim, float u, float v) {
    if (!mesh.alpha) return true;
    const uint32_t* tri = mesh.indices.data() + 3 * static_cast<size_t>(prim);
    const vec2 uv = (1.0f - u - v) * mesh.uvs[tri[0]] + u * mesh.uvs[tri[1]] + v * mesh.uvs[tri[2]];
    return mesh.alpha->passes(uv.x, uv.y);
}

bool side_is_drawn(const TriangleMesh& mesh, const vec3& d, const vec3& ng) {
    // Front = the side ng points to (CCW winding); a ray sees it when it travels against ng.
    return !mesh.visibility.one_sided || glm::dot(d, ng) < 0.0f;
}

namespace {

void apply(const RTCFilterFunctionNArguments* args, bool shadow) {
    const auto* data = static_cast<const RayFilterData*>(args->geometryUserPtr);
    const TriangleMesh& mesh = *data->mesh;
    const unsigned n = args->N;
    for (unsigned i = 0; i < n; ++i) {
        if (args->valid[i] != -1) continue;
        if (shadow && !mesh.visibility.occludes) {
            args->valid[i] = 0;
            continue;
        }
        const vec3 d(RTCRayN_dir_x(args->ray, n, i), RTCRayN_dir_y(args->ray, n, i), RTCRayN_dir_z(args->ray, n, i));
        const vec3 ng(RTCHitN_Ng_x(args->hit, n, i), RTCHitN_Ng_y(args->hit, n, i), RTCHitN_Ng_z(args->hit, n, i));
        const uint32_t prim = RTCHitN_primID(args->hit, n, i);
        if (!side_is_drawn(mesh, d, ng) ||
            !alpha_keeps(mesh, prim, RTCHitN_u(args->hit, n, i), RTCHitN_v(args->hit, n, i)))
            args->valid[i] = 0;
    }
}

}  // namespace

void intersect_filter(const RTCFilterFunctionNArguments* args) { apply(args, false); }
void occluded_filter(const RTCFilterFunctionNArguments* args) { apply(args, true); }

}  // namespace md3r
