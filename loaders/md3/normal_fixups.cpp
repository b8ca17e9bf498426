// loaders/md3/normal_fixups.cpp — geometric normals, the rotation fit and the normal fix-ups.
#include "loaders/md3/normal_fixups.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

namespace md3r {

vec3 rotate_about_z(const vec3& n, ZRotation r) {
    switch (r) {
        case ZRotation::Plus90: return {-n.y, n.x, n.z};
        case ZRotation::Minus90: return {n.y, -n.x, n.z};
        case ZRotation::Half: return {-n.x, -n.y, n.z};
        case ZRotation::None: break;
    }
    return n;
}

void geometric_vertex_normals(const Md3Surface& s, int frame, std::vector<vec3>& out) {
    const size_t nv = static_cast<size_t>(s.num_verts);
    out.assign(nv, vec3(0.0f));
    if (nv == 0 || s.triangles.empty()) return;
    const auto* xyz = s.xyz.data() + static_cast<size_t>(frame) * nv;

    // Weld: group id per vertex, by identical integer position.
    std::vector<uint32_t> group(nv);
    std::unordered_map<uint64_t, uint32_t> ids;
    ids.reserve(nv * 2);
    for (size_t v = 0; v < nv; ++v) {
        const uint64_t key = (static_cast<uint64_t>(static_cast<uint16_t>(xyz[v][0])) << 32) |
                             (static_cast<uint64_t>(static_cast<uint16_t>(xyz[v][1])) << 16) |
                             static_cast<uint64_t>(static_cast<uint16_t>(xyz[v][2]));
        auto [it, inserted] = ids.emplace(key, static_cast<uint32_t>(ids.size()));
        group[v] = it->second;
    }
    std::vector<dvec3> sum(ids.size(), dvec3(0.0));
    auto pos = [&](uint32_t v) { return dvec3(xyz[v][0], xyz[v][1], xyz[v][2]); };
    for (const auto& t : s.triangles) {
        // Triangles are CCW-front after the reader's swap: the cross product points outward and
        // its length is twice the area, which gives the area weighting.
        const dvec3 n = glm::cross(pos(t[1]) - pos(t[0]), pos(t[2]) - pos(t[0]));
        for (int k = 0; k < 3; ++k) sum[group[t[k]]] += n;
    }
    for (size_t v = 0; v < nv; ++v) {
        const dvec3& n = sum[group[v]];
        const double len = glm::length(n);
        if (len > 0.0) out[v] = vec3(n / len);
    }
}

bool fit_normal_rotation(const Md3Surface& s, float mean_error_deg[4]) {
    std::vector<vec3> geo;
    geometric_vertex_normals(s, 0, geo);
    double sum[4] = {0, 0, 0, 0};
    size_t samples = 0;
    for (size_t v = 0; v < geo.size(); ++v) {
        if (geo[v] == vec3(0.0f)) continue;
        ++samples;
        for (int r = 0; r < 4; ++r) {
            const vec3 n = rotate_about_z(s.normals[v], static_cast<ZRotation>(r));
            const double d = std::clamp(static_cast<double>(glm::dot(n, geo[v])), -1.0, 1.0);
            sum[r] += std::acos(d);
        }
    }
    if (samples == 0) return false;
    for (int r = 0; r < 4; ++r)
        mean_error_deg[r] = static_cast<float>(sum[r] / static_cast<double>(samples) * 180.0 / 3.14159265358979323846);
    return true;
}

namespace {

std::string fmt_deg(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", static_cast<double>(v));
    return buf;
}

}  // namespace

void apply_normal_fixups(Md3Surface& s, const std::string& file_name, const Md3Options& options,
                         Diagnostics& diagnostics) {
    Md3NormalReport& rep = s.normal_report;
    if (!(options.fix_rotated || options.fix_recompute)) return;
    if (s.num_verts == 0 || s.triangles.empty() || s.num_frames == 0) return;
    if (!fit_normal_rotation(s, rep.fit_error_deg)) return;
    rep.fitted = true;
    const SourceLoc where = SourceLoc::at_offset(file_name, static_cast<int64_t>(s.file_offset));
    const std::string label = "surface '" + s.stored_name + "': ";

    float kept = rep.fit_error_deg[0];
    if (options.fix_rotated) {
        const bool plus = rep.fit_error_deg[1] <= rep.fit_error_deg[2];
        const float best = plus ? rep.fit_error_deg[1] : rep.fit_error_deg[2];
        if (best < rep.fit_error_deg[0] - kRotationGainDeg) {
            const ZRotation r = plus ? ZRotation::Plus90 : ZRotation::Minus90;
            for (auto& n : s.normals) n = rotate_about_z(n, r);
            rep.rotation_deg = plus ? 90 : -90;
            kept = best;
            diagnostics.warn(where, label + "normals rotated 90 deg about Z - corrected (applied " +
                                        (plus ? "+90" : "-90") + ", mean error " +
                                        fmt_deg(rep.fit_error_deg[0]) + " -> " + fmt_deg(best) + " deg)");
        }
    }
    if (options.fix_recompute && kept > kInconsistentDeg) {
        std::vector<vec3> geo;
        for (int f = 0; f < s.num_frames; ++f) {
            geometric_vertex_normals(s, f, geo);
            vec3* dst = s.normals.data() + static_cast<size_t>(f) * s.num_verts;
            for (size_t v = 0; v < geo.size(); ++v)
                if (geo[v] != vec3(0.0f)) dst[v] = geo[v];
        }
        rep.recomputed = true;
        diagnostics.warn(where, label + "normals inconsistent - recomputing (mean error " + fmt_deg(kept) +
                                    " deg at frame 0)");
    }
}

}  // namespace md3r
