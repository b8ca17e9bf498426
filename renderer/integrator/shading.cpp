// renderer/integrator/shading.cpp — surface interpolation and texture-footprint derivatives.
#include "renderer/integrator/shading.h"

#include <algorithm>
#include <cmath>

#include "renderer/core/grid_lerp.h"

namespace md3r {

vec3 mesh_point_at_step(const TriangleMesh& m, uint32_t prim, float b1, float b2, int step) {
    return mesh_point_in(m, m.positions[static_cast<size_t>(step)], prim, b1, b2);
}

vec3 mesh_point_at_time(const TriangleMesh& m, uint32_t prim, float b1, float b2, float t) {
    const GridLerp s = grid_lerp(t, std::max(m.time_steps(), 1));  // the steps make_surface_hit lerps
    return glm::mix(mesh_point_at_step(m, prim, b1, b2, s.i0), mesh_point_at_step(m, prim, b1, b2, s.i1), s.f);
}

vec3 mesh_point_in(const TriangleMesh& m, const std::vector<float>& positions, uint32_t prim, float b1, float b2) {
    auto at = [&](uint32_t v) { return vec3(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]); };
    const uint32_t i0 = m.indices[3 * prim], i1 = m.indices[3 * prim + 1], i2 = m.indices[3 * prim + 2];
    return (1.0f - b1 - b2) * at(i0) + b1 * at(i1) + b2 * at(i2);
}

SurfaceHit make_surface_hit(const TriangleMesh& m, const Hit& hit, const Ray& ray) {
    SurfaceHit sh;
    sh.mesh = hit.mesh;
    sh.prim = hit.prim;
    sh.material = m.material;
    sh.t = hit.t;
    sh.b1 = hit.u;
    sh.b2 = hit.v;
    const uint32_t idx[3] = {m.indices[3 * hit.prim], m.indices[3 * hit.prim + 1], m.indices[3 * hit.prim + 2]};
    const float w[3] = {1.0f - hit.u - hit.v, hit.u, hit.v};
    const int K = std::max(m.time_steps(), 1);
    const GridLerp s = grid_lerp(ray.time, K);
    vec3 P[3];
    for (int i = 0; i < 3; ++i) P[i] = glm::mix(m.position(s.i0, idx[i]), m.position(s.i1, idx[i]), s.f);
    sh.p = w[0] * P[0] + w[1] * P[1] + w[2] * P[2];

    vec3 ng = hit.ng;
    if (!(glm::dot(ng, ng) > 0.0f)) ng = glm::cross(P[1] - P[0], P[2] - P[0]);
    const float ngl = glm::length(ng);
    ng = ngl > 0.0f ? ng / ngl : -ray.dir;
    vec3 n = ng;
    if (static_cast<int>(m.normals.size()) >= K && !m.normals.empty() && m.normals[s.i0].size() >= m.num_vertices &&
        m.normals[s.i1].size() >= m.num_vertices) {
        vec3 acc(0.0f);
        for (int i = 0; i < 3; ++i) acc += w[i] * glm::mix(m.normals[s.i0][idx[i]], m.normals[s.i1][idx[i]], s.f);
        const float l = glm::length(acc);
        if (l > 0.0f && std::isfinite(l)) n = acc / l;
    }
    sh.back_face = glm::dot(ray.dir, ng) > 0.0f;
    if (sh.back_face) {
        ng = -ng;
        n = -n;
    }
    if (glm::dot(n, ng) <= 0.0f) n = ng;  // inconsistent shading normal: fall back to the face
    sh.ng = ng;
    sh.n = n;

    if (m.uvs.size() >= m.num_vertices && m.num_vertices > 0) {
        const vec2 uv[3] = {m.uvs[idx[0]], m.uvs[idx[1]], m.uvs[idx[2]]};
        sh.uv = w[0] * uv[0] + w[1] * uv[1] + w[2] * uv[2];
        const vec2 d02 = uv[0] - uv[2], d12 = uv[1] - uv[2];
        const vec3 p02 = P[0] - P[2], p12 = P[1] - P[2];
        const float det = d02.x * d12.y - d02.y * d12.x;
        if (std::fabs(det) > 1e-12f) {
            const float inv = 1.0f / det;
            sh.dpdu = (d12.y * p02 - d02.y * p12) * inv;
            sh.dpdv = (-d12.x * p02 + d02.x * p12) * inv;
        }
    }
    return sh;
}

void compute_st_derivatives(SurfaceHit& sh, const CameraRay& cr, float scale) {
    sh.dst_dx = sh.dst_dy = vec2(0.0f);
    const float a = glm::dot(sh.dpdu, sh.dpdu), b = glm::dot(sh.dpdu, sh.dpdv), c = glm::dot(sh.dpdv, sh.dpdv);
    const float det = a * c - b * b;
    if (!(std::fabs(det) > 1e-20f)) return;
    auto solve = [&](const vec3& o, const vec3& d) -> vec2 {
        const float dn = glm::dot(sh.ng, d);
        if (std::fabs(dn) < 1e-8f) return vec2(0.0f);
        const float t = glm::dot(sh.ng, sh.p - o) / dn;
        const vec3 dp = (o + t * d - sh.p) * scale;
        const float r0 = glm::dot(sh.dpdu, dp), r1 = glm::dot(sh.dpdv, dp);
        vec2 st((c * r0 - b * r1) / det, (a * r1 - b * r0) / det);
        if (!std::isfinite(st.x) || !std::isfinite(st.y)) return vec2(0.0f);
        return st;
    };
    sh.dst_dx = solve(cr.dx_origin, cr.dx_dir);
    sh.dst_dy = solve(cr.dy_origin, cr.dy_dir);
}

}  // namespace md3r
