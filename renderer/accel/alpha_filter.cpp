// renderer/accel/alpha_filter.cpp — alpha cut-out filter: UV at (u, v) → AlphaMask::passes.
#include "renderer/accel/alpha_filter.h"

namespace md3r {

bool alpha_keeps(const TriangleMesh& mesh, uint32_t prim, float u, float v) {
    const uint32_t* tri = mesh.indices.data() + 3 * static_cast<size_t>(prim);
    const vec2 uv = (1.0f - u - v) * mesh.uvs[tri[0]] + u * mesh.uvs[tri[1]] + v * mesh.uvs[tri[2]];
    return mesh.alpha->passes(uv.x, uv.y);
}

void alpha_filter(const RTCFilterFunctionNArguments* args) {
    const auto* data = static_cast<const AlphaFilterData*>(args->geometryUserPtr);
    const unsigned n = args->N;
    for (unsigned i = 0; i < n; ++i) {
        if (args->valid[i] != -1) continue;
        const uint32_t prim = RTCHitN_primID(args->hit, n, i);
        const float u = RTCHitN_u(args->hit, n, i);
        const float v = RTCHitN_v(args->hit, n, i);
        if (!alpha_keeps(*data->mesh, prim, u, v)) args->valid[i] = 0;
    }
}

}  // namespace md3r
