// renderer/accel/ray_recorder.h — the opt-in ray recorder behind MD3R_RECORD_RAYS=FILE: every
// query the Embree accel traces (closest-hit and shadow, as Embree saw it: origin, direction,
// tnear, tfar, time, kind, result) and, at every commit, the triangles it traces them against, so
// tests/bench/bench_limit can replay the same rays on a bare Embree scene (docs/performance.md,
// "bench-limit"). Off unless the variable is set; the accel then pays one predicted branch per query.
//
// File: a sequence of chunks { char tag[4]; uint32 accel; uint64 bytes; payload } (native endian).
//   "GEOM": uint32 refit (the accel's build settings: 1 = LOW + DYNAMIC + REFIT, 0 = MEDIUM),
//           uint32 meshes; per mesh: uint32 dynamic, steps, vertices, triangles, flags
//           (kRec* below), then float[steps][vertices][3], uint32[triangles][3].
//           Static meshes are in one HIGH-quality scene instanced (identity) into the top scene.
//   "RAYS": RecordedRay[bytes / sizeof(RecordedRay)], in the order they were traced (per thread).
#pragma once

#include <embree3/rtcore.h>

#include <cstdint>
#include <cstdio>
#include <mutex>
#include <vector>

#include "renderer/core/mesh.h"

namespace md3r {

enum RecordedKind : uint32_t { kRecIntersectMiss = 0, kRecIntersectHit = 1, kRecOccludedClear = 2, kRecOccludedBlocked = 3 };
// RecordedMesh flags in the GEOM chunk.
inline constexpr uint32_t kRecOneSided = 1, kRecNoShadow = 2, kRecAlphaTested = 4;

struct RecordedRay {
    float org[3], dir[3];
    float tnear, tfar, time;
    uint32_t kind;  // RecordedKind
};
static_assert(sizeof(RecordedRay) == 40);

struct RecordedMesh {
    const TriangleMesh* mesh;
    bool dynamic;
};

class RayRecorder {
public:
    // The process-wide recorder, or nullptr when MD3R_RECORD_RAYS is unset or cannot be opened.
    static RayRecorder* from_env();
    ~RayRecorder();
    uint32_t new_accel_id();
    void geometry(uint32_t accel, bool refit, const std::vector<RecordedMesh>& meshes);
    // r as traced (tfar before the query), kind from its result.
    void ray(uint32_t accel, const RTCRay& r, float tfar, RecordedKind kind);
    void flush();

private:
    explicit RayRecorder(std::FILE* f) : f_(f) {}
    void write_chunk(const char tag[4], uint32_t accel, const void* data, uint64_t bytes);
    void flush_locked();
    std::mutex mu_;
    std::FILE* f_;
    uint32_t next_accel_ = 0;
    uint32_t pending_accel_ = 0;
    std::vector<RecordedRay> pending_;
};

}  // namespace md3r
