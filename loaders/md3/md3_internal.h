// loaders/md3/md3_internal.h — shared state of one read_md3 call (not part of the public API).
#pragma once

#include <cstdio>
#include <string>

#include "loaders/base/byte_reader.h"
#include "loaders/base/error.h"
#include "loaders/base/expected.h"
#include "loaders/md3/md3_model.h"
#include "loaders/md3/md3_reader.h"

// Propagate the error of an Expected<void> expression.
#define MD3R_CHECK(expr)                                                   \
    do {                                                                   \
        auto _md3r_check = (expr);                                         \
        if (!_md3r_check.ok()) return ::md3r::fail(std::move(_md3r_check.error())); \
    } while (0)

namespace md3r::md3_detail {

struct ReadContext {
    ByteReader r;
    std::string file;
    const Md3Options& options;
    Diagnostics& diag;

    SourceLoc at(uint64_t off) const { return SourceLoc::at_offset(file, static_cast<int64_t>(off)); }
    Unexpected error(uint64_t off, std::string msg) const { return fail(at(off), std::move(msg)); }
    void warn(uint64_t off, std::string msg) const { diag.warn(at(off), std::move(msg)); }
    void info(uint64_t off, std::string msg) const { diag.info(at(off), std::move(msg)); }
    // Unchecked reads: callers validated the extent first.
    int32_t i32(uint64_t off) const { return r.i32(off).value_or(0); }
    float f32(uint64_t off) const { return r.f32(off).value_or(0.0f); }
    vec3 v3(uint64_t off) const { return {f32(off), f32(off + 4), f32(off + 8)}; }
    std::string name(uint64_t off, size_t size) const { return r.fixed_string(off, size).value_or(""); }
};

inline std::string hex(uint64_t v) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "0x%llx", static_cast<unsigned long long>(v));
    return buf;
}
inline std::string range(uint64_t a, uint64_t b) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "[0x%llx, 0x%llx)", static_cast<unsigned long long>(a),
                  static_cast<unsigned long long>(b));
    return buf;
}
inline std::string fmt_float(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
}

// md3_frames_tags.cpp: frames (finite checks) and tags (finite, zero axis = error; scale, name-set,
// orthogonality = warnings). Extents were validated by the caller.
Expected<void> read_frames(const ReadContext& c, uint64_t ofs, Md3Model& m);
Expected<void> read_tags(const ReadContext& c, uint64_t ofs, Md3Model& m);

// md3_surface.cpp: one surface at absolute offset `start`; returns its ofsEnd (> 0) via size_out.
Expected<Md3Surface> read_surface(const ReadContext& c, uint64_t start, int index, int model_frames,
                                  uint64_t& size_out);

// md3_validate.cpp: non-fatal checks.
void warn_surface_quality(const ReadContext& c, const Md3Surface& s);   // §checks.quality
void warn_surface_names(const ReadContext& c, const Md3Model& m);       // duplicate names
void warn_frame_bounds(const ReadContext& c, const Md3Model& m, uint64_t ofs_frames);  // frame bounds

}  // namespace md3r::md3_detail
