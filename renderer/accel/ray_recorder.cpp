// renderer/accel/ray_recorder.cpp — MD3R_RECORD_RAYS: chunked binary dump of traced rays and
// committed triangles (format in ray_recorder.h).
#include "renderer/accel/ray_recorder.h"

#include <cstdlib>
#include <cstring>
#include <memory>

namespace md3r {

RayRecorder* RayRecorder::from_env() {
    static std::unique_ptr<RayRecorder> rec = []() -> std::unique_ptr<RayRecorder> {
        const char* path = std::getenv("MD3R_RECORD_RAYS");
        if (!path || !*path) return nullptr;
        std::FILE* f = std::fopen(path, "wb");
        if (!f) {
            std::fprintf(stderr, "md3render: MD3R_RECORD_RAYS: cannot open %s; not recording\n", path);
            return nullptr;
        }
        return std::unique_ptr<RayRecorder>(new RayRecorder(f));
    }();
    return rec.get();
}

RayRecorder::~RayRecorder() {
    flush();
    std::fclose(f_);
}

uint32_t RayRecorder::new_accel_id() {
    std::lock_guard<std::mutex> lock(mu_);
    return next_accel_++;
}

void RayRecorder::write_chunk(const char tag[4], uint32_t accel, const void* data, uint64_t bytes) {
    std::fwrite(tag, 1, 4, f_);
    std::fwrite(&accel, sizeof accel, 1, f_);
    std::fwrite(&bytes, sizeof bytes, 1, f_);
    if (bytes) std::fwrite(data, 1, bytes, f_);
}

void RayRecorder::flush_locked() {
    if (!pending_.empty()) write_chunk("RAYS", pending_accel_, pending_.data(), pending_.size() * sizeof(RecordedRay));
    pending_.clear();
    std::fflush(f_);
}

void RayRecorder::flush() {
    std::lock_guard<std::mutex> lock(mu_);
    flush_locked();
}

void RayRecorder::geometry(uint32_t accel, bool refit, const std::vector<RecordedMesh>& meshes) {
    std::vector<uint32_t> out = {refit ? 1u : 0u, static_cast<uint32_t>(meshes.size())};
    for (const RecordedMesh& rm : meshes) {
        const TriangleMesh& m = *rm.mesh;
        const uint32_t flags = (m.visibility.one_sided ? kRecOneSided : 0) | (m.visibility.occludes ? 0 : kRecNoShadow) |
                               (m.alpha ? kRecAlphaTested : 0);
        const uint32_t steps = static_cast<uint32_t>(m.time_steps());
        out.insert(out.end(), {rm.dynamic ? 1u : 0u, steps, m.num_vertices, m.num_triangles(), flags});
        for (uint32_t k = 0; k < steps; ++k) {
            const size_t at = out.size();
            out.resize(at + 3 * size_t(m.num_vertices));
            std::memcpy(out.data() + at, m.positions[k].data(), 3 * sizeof(float) * m.num_vertices);
        }
        out.insert(out.end(), m.indices.begin(), m.indices.end());
    }
    std::lock_guard<std::mutex> lock(mu_);
    flush_locked();
    write_chunk("GEOM", accel, out.data(), out.size() * sizeof(uint32_t));
    std::fflush(f_);
}

void RayRecorder::ray(uint32_t accel, const RTCRay& r, float tfar, RecordedKind kind) {
    RecordedRay rr{{r.org_x, r.org_y, r.org_z}, {r.dir_x, r.dir_y, r.dir_z}, r.tnear, tfar, r.time, kind};
    std::lock_guard<std::mutex> lock(mu_);
    if (accel != pending_accel_ && !pending_.empty()) flush_locked();
    pending_accel_ = accel;
    pending_.push_back(rr);
    if (pending_.size() >= (1u << 16)) flush_locked();
}

}  // namespace md3r
