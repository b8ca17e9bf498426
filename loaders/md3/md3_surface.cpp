// loaders/md3/md3_surface.cpp — reading one MD3 surface: its checks in the order of
// docs/md3-format.md §checks.surface, name handling (§layout.names), and normal decoding with the
// 0x8000 fix (§normals.fixups).
//
// Winding: MD3 front faces are clockwise seen from outside. The renderer's convention is
// counter-clockwise front faces, so every triangle's indices 1 and 2 are swapped here, once.
#include <cctype>
#include <algorithm>
#include <cmath>
#include <cstring>

#include "loaders/md3/md3_internal.h"
#include "loaders/md3/md3_layout.h"
#include "loaders/md3/normal_table.h"

namespace md3r::md3_detail {

using namespace md3_layout;

namespace {

struct Payload {
    const char* name;
    uint64_t field;    // offset of the ofs* field in the surface header
    uint64_t count;
    uint64_t record;
    uint64_t start = 0;  // absolute, filled by check
};

std::string engine_surface_name(const std::string& stored, bool& stripped) {
    std::string n = stored;
    for (char& ch : n) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    // ioq3 R_LoadMD3: strip a trailing "_1"/"_2" (any "_X") when the name is longer than 2.
    stripped = n.size() > 2 && n[n.size() - 2] == '_';
    if (stripped) n.resize(n.size() - 2);
    return n;
}

}  // namespace

Expected<Md3Surface> read_surface(const ReadContext& c, uint64_t start, int index, int model_frames,
                                  uint64_t& size_out) {
    const uint64_t size = c.r.size();
    // The header fits.
    if (!c.r.contains(start, kSurfaceHeaderSize))
        return c.error(start, "surface " + std::to_string(index) + " header " +
                                  range(start, start + kSurfaceHeaderSize) + " outside file (size " +
                                  std::to_string(size) + ")");
    Md3Surface s;
    s.file_offset = start;
    s.stored_name = c.name(start + kSrfName, kNameSize);
    const std::string label = "surface '" + s.stored_name + "': ";
    // Ident (the engine ignores it).
    if (std::memcmp(c.r.bytes(start, 4).data(), "IDP3", 4) != 0)
        c.warn(start, label + "surface ident is not IDP3 (ignored, like the engine)");

    const int32_t frames = c.i32(start + kSrfNumFrames);
    const int32_t shaders = c.i32(start + kSrfNumShaders);
    const int32_t verts = c.i32(start + kSrfNumVerts);
    const int32_t tris = c.i32(start + kSrfNumTriangles);
    const int32_t ofs_end = c.i32(start + kSrfOfsEnd);
    // Frame count agreement (the xyz stride depends on it).
    if (frames != model_frames)
        return c.error(start + kSrfNumFrames, "surface '" + s.stored_name + "' has " + std::to_string(frames) +
                                                  " frames, model has " + std::to_string(model_frames));
    // Non-negative counts, reader caps.
    const struct { const char* what; uint64_t field; int32_t v; int cap; } counts[3] = {
        {"numShaders", kSrfNumShaders, shaders, c.options.max_shaders},
        {"numVerts", kSrfNumVerts, verts, c.options.max_verts},
        {"numTriangles", kSrfNumTriangles, tris, c.options.max_triangles}};
    for (const auto& k : counts) {
        if (k.v < 0)
            return c.error(start + k.field, label + "negative " + k.what + " (" + std::to_string(k.v) + ")");
        if (k.v > k.cap)
            return c.error(start + k.field, label + k.what + " " + std::to_string(k.v) + " exceeds the reader limit " +
                                                std::to_string(k.cap));
    }
    // ofsEnd must advance the walk, and the surface must fit in the file.
    if (ofs_end <= 0)
        return c.error(start + kSrfOfsEnd, label + "non-positive ofsEnd (" + std::to_string(ofs_end) + ")");
    const uint64_t end = start + static_cast<uint64_t>(ofs_end);
    if (static_cast<uint64_t>(ofs_end) < kSurfaceHeaderSize || end > size)
        return c.error(start + kSrfOfsEnd, label + "ofsEnd " + std::to_string(ofs_end) + " gives surface " +
                                               range(start, end) + " outside file (size " + std::to_string(size) + ")");
    // Each payload inside [start + 108, end) (and so inside the file), 64-bit arithmetic.
    Payload blocks[4] = {
        {"triangles", kSrfOfsTriangles, static_cast<uint64_t>(tris), kTriangleSize},
        {"shaders", kSrfOfsShaders, static_cast<uint64_t>(shaders), kShaderSize},
        {"st", kSrfOfsSt, static_cast<uint64_t>(verts), kStSize},
        {"xyzNormals", kSrfOfsXyzNormals, static_cast<uint64_t>(verts) * static_cast<uint64_t>(frames), kXyzNormalSize}};
    for (auto& b : blocks) {
        const int64_t rel = c.i32(start + b.field);
        const uint64_t bytes = b.count * b.record;
        if (bytes == 0) continue;  // nothing is read from an empty block; its offset is not used
        const int64_t abs = static_cast<int64_t>(start) + rel;
        if (rel < static_cast<int64_t>(kSurfaceHeaderSize) || static_cast<uint64_t>(abs) > end ||
            bytes > end - static_cast<uint64_t>(abs))
            return c.error(start + b.field,
                           label + b.name + " block " +
                               range(static_cast<uint64_t>(std::max<int64_t>(abs, 0)),
                                     static_cast<uint64_t>(std::max<int64_t>(abs, 0)) + bytes) +
                               " outside surface " + range(start + kSurfaceHeaderSize, end));
        b.start = static_cast<uint64_t>(abs);
    }

    bool stripped = false;
    s.name = engine_surface_name(s.stored_name, stripped);
    if (stripped)
        c.warn(start + kSrfName, label + "name ends in '_X'; the engine strips it to '" + s.name + "'");
    s.num_frames = frames;
    s.num_verts = verts;

    // Shaders (stored index ignored: the engine overwrites it).
    s.shaders.reserve(static_cast<size_t>(shaders));
    for (int32_t i = 0; i < shaders; ++i)
        s.shaders.push_back(c.name(blocks[1].start + static_cast<uint64_t>(i) * kShaderSize, kNameSize));

    // Triangles: indices checked, winding converted CW -> CCW (swap indices 1 and 2).
    s.triangles.resize(static_cast<size_t>(tris));
    for (int32_t t = 0; t < tris; ++t) {
        int32_t idx[3];
        for (int k = 0; k < 3; ++k) {
            const uint64_t at = blocks[0].start + static_cast<uint64_t>(t) * kTriangleSize + 4u * k;
            idx[k] = c.i32(at);
            if (idx[k] < 0)
                return c.error(at, label + "triangle " + std::to_string(t) + " index " + std::to_string(idx[k]) +
                                       " is negative");
            if (idx[k] >= verts)
                return c.error(at, label + "triangle " + std::to_string(t) + " index " + std::to_string(idx[k]) +
                                       " >= " + std::to_string(verts) + " vertices");
        }
        s.triangles[static_cast<size_t>(t)] = {static_cast<uint32_t>(idx[0]), static_cast<uint32_t>(idx[2]),
                                               static_cast<uint32_t>(idx[1])};
    }

    // st finite (values outside [0,1] are legal: wrap addressing).
    s.st.resize(static_cast<size_t>(verts));
    int outside = 0;
    for (int32_t v = 0; v < verts; ++v) {
        const uint64_t at = blocks[2].start + static_cast<uint64_t>(v) * kStSize;
        const vec2 st(c.f32(at), c.f32(at + 4));
        if (!std::isfinite(st.x) || !std::isfinite(st.y))
            return c.error(at, label + "st of vertex " + std::to_string(v) + " is not finite");
        outside += st.x < 0.0f || st.x > 1.0f || st.y < 0.0f || st.y > 1.0f;
        s.st[static_cast<size_t>(v)] = st;
    }
    if (outside > 0)
        c.info(blocks[2].start, label + std::to_string(outside) + " st value(s) outside [0,1] (wrap addressing)");

    // Positions and normals, frame-major. Normals: table decode, normalised (the Engine table is not
    // exactly unit length), code 0x8000 -> -Z when enabled.
    const size_t nvf = static_cast<size_t>(verts) * static_cast<size_t>(frames);
    s.xyz.resize(nvf);
    s.normal_codes.resize(nvf);
    s.normals.resize(nvf);
    const vec3* table = normal_table(c.options.decode);
    const auto payload = c.r.bytes(blocks[3].start, nvf * kXyzNormalSize);
    int minus_z = 0;
    for (size_t i = 0; i < nvf; ++i) {
        const std::byte* p = payload.data() + i * kXyzNormalSize;
        s.xyz[i] = {load_le<int16_t>(p), load_le<int16_t>(p + 2), load_le<int16_t>(p + 4)};
        const uint16_t code = load_le<uint16_t>(p + 6);
        s.normal_codes[i] = code;
        if (code == kMinusZBugCode && c.options.fix_minus_z) {
            s.normals[i] = vec3(0.0f, 0.0f, -1.0f);
            ++minus_z;
        } else {
            s.normals[i] = glm::normalize(table[code]);
        }
    }
    s.normal_report.minus_z_fixed = minus_z;
    if (minus_z > 0)
        c.warn(blocks[3].start, label + std::to_string(minus_z) +
                                    " normal code(s) 0x8000 (exporter -Z bug, decodes to +Z) mapped to -Z");
    size_out = static_cast<uint64_t>(ofs_end);
    return s;
}

}  // namespace md3r::md3_detail
