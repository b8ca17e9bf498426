// renderer/anim/surface_vertices.cpp — per-surface vertex lerp and world transform.
#include "renderer/anim/surface_vertices.h"

#include <algorithm>
#include <vector>

namespace md3r {

mat4 orientation_matrix(const Orientation& o) {
    mat4 m(1.0f);
    m[0] = vec4(o.axis[0], 0.0f);
    m[1] = vec4(o.axis[1], 0.0f);
    m[2] = vec4(o.axis[2], 0.0f);
    m[3] = vec4(o.origin, 1.0f);
    return m;
}

void init_surface_mesh(const Md3Surface& surface, int time_steps, TriangleMesh& mesh) {
    mesh.indices.clear();
    mesh.indices.reserve(surface.triangles.size() * 3);
    for (const auto& t : surface.triangles) mesh.indices.insert(mesh.indices.end(), t.begin(), t.end());
    mesh.uvs = surface.st;
    mesh.allocate(static_cast<uint32_t>(surface.num_verts), std::max(1, time_steps), true);
}

namespace {

// The pose's vertices of `s` into `positions` (3 floats each) and, if given, unit `normals`.
void write_vertices(const Md3Surface& s, const FrameBlend& blend, const mat4& to_world, float* positions,
                    std::vector<vec3>* normals, bool cubic) {
    const int n = s.num_verts;
    const int fa = std::clamp(blend.frame_a, 0, s.num_frames - 1);
    const int fb = std::clamp(blend.frame_b, 0, s.num_frames - 1);
    const float w = blend.alpha;
    const int f0 = std::clamp(blend.frame_before < 0 ? fa : blend.frame_before, 0, s.num_frames - 1);
    const int f3 = std::clamp(blend.frame_after < 0 ? fb : blend.frame_after, 0, s.num_frames - 1);
    const bool spline = cubic && w != 0.0f && fa != fb;
    const float w2 = w * w, w3 = w2 * w;
    // Uniform Catmull-Rom weights of p0..p3 at w.
    const float c0 = 0.5f * (-w3 + 2.0f * w2 - w), c1 = 0.5f * (3.0f * w3 - 5.0f * w2 + 2.0f);
    const float c2 = 0.5f * (-3.0f * w3 + 4.0f * w2 + w), c3 = 0.5f * (w3 - w2);
    const mat3 normal_m = glm::transpose(glm::inverse(mat3(to_world)));
    for (int v = 0; v < n; ++v) {
        vec3 p = s.position(fa, v);
        vec3 nrm = s.normal(fa, v);
        if (spline) {
            p = c0 * s.position(f0, v) + c1 * p + c2 * s.position(fb, v) + c3 * s.position(f3, v);
            nrm = nrm * (1.0f - w) + s.normal(fb, v) * w;
        } else if (w != 0.0f && fa != fb) {
            p = p * (1.0f - w) + s.position(fb, v) * w;
            nrm = nrm * (1.0f - w) + s.normal(fb, v) * w;
        }
        const vec3 wp = vec3(to_world * vec4(p, 1.0f));
        positions[3 * v] = wp.x;
        positions[3 * v + 1] = wp.y;
        positions[3 * v + 2] = wp.z;
        if (normals) {
            vec3 wn = normal_m * nrm;
            float len = glm::length(wn);
            (*normals)[v] = len > 0.0f ? wn / len : vec3(0, 1, 0);
        }
    }
}

}  // namespace

void write_surface_vertices(const Md3Surface& s, const FrameBlend& blend, const mat4& to_world, int step,
                            TriangleMesh& mesh, bool cubic) {
    if (s.num_verts == 0 || s.num_frames == 0) return;
    std::vector<vec3>* normals = step < static_cast<int>(mesh.normals.size()) ? &mesh.normals[step] : nullptr;
    write_vertices(s, blend, to_world, mesh.positions[step].data(), normals, cubic);
}

void write_surface_frame_positions(const Md3Surface& s, const FrameBlend& blend, const mat4& to_world, int which,
                                   TriangleMesh& mesh, bool cubic) {
    if (s.num_verts == 0 || s.num_frames == 0) return;
    std::vector<float>& dst = mesh.frame_positions[static_cast<size_t>(which)];
    dst.resize(3 * static_cast<size_t>(mesh.num_vertices) + 1, 0.0f);
    write_vertices(s, blend, to_world, dst.data(), nullptr, cubic);
}

}  // namespace md3r
