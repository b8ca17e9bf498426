// loaders/gltf/gltf_accessor.cpp — extent validation and typed reads of accessors (see header).
#include "loaders/gltf/gltf_accessor.h"

#include <cstring>

namespace md3r {

size_t gltf_component_size(int t) {
    switch (t) {
        case kGltfByte: case kGltfUByte: return 1;
        case kGltfShort: case kGltfUShort: return 2;
        case kGltfUInt: case kGltfFloat: return 4;
        default: return 0;
    }
}

static size_t element_size(const AccessorView& a) { return gltf_component_size(a.component_type) * size_t(a.components); }
static size_t stride_of(const AccessorView& a) { return a.view_stride ? a.view_stride : element_size(a); }

Expected<void> validate_accessor(const AccessorView& a, const SourceLoc& loc) {
    const size_t elem = element_size(a);
    if (elem == 0 || a.components < 1 || a.components > 4)
        return fail(loc, a.what + ": unsupported component type " + std::to_string(a.component_type) + " x" +
                             std::to_string(a.components));
    if (a.view_offset > a.buffer_size || a.view_length > a.buffer_size - a.view_offset)
        return fail(loc, a.what + ": bufferView (bytes " + std::to_string(a.view_offset) + ".." +
                             std::to_string(a.view_offset + a.view_length) + ") exceeds its buffer (" +
                             std::to_string(a.buffer_size) + " bytes)");
    if (a.view_stride != 0 && (a.view_stride < elem || a.view_stride > 252))
        return fail(loc, a.what + ": byteStride " + std::to_string(a.view_stride) + " is invalid for " +
                             std::to_string(elem) + "-byte elements");
    if (a.count == 0) return {};
    if (a.buffer == nullptr) return fail(loc, a.what + ": no buffer data");
    // Bytes needed: offset + stride*(count-1) + elem, computed without overflow.
    const size_t stride = stride_of(a);
    const size_t avail = a.view_length;
    bool over = a.accessor_offset > avail || elem > avail - a.accessor_offset;
    if (!over && a.count > 1) {
        const size_t room = avail - a.accessor_offset - elem;
        over = (a.count - 1) > room / stride;
    }
    if (over) {
        const unsigned __int128 need =
            (unsigned __int128)a.accessor_offset + (unsigned __int128)stride * (a.count - 1) + elem;
        return fail(loc, a.what + ": " + std::to_string(a.count) + " elements need " +
                             std::to_string(uint64_t(need > UINT64_MAX ? UINT64_MAX : uint64_t(need))) +
                             " bytes but its bufferView has " + std::to_string(avail));
    }
    return {};
}

namespace {

// Byte address of component c of element i; only valid after validate_accessor.
const unsigned char* at(const AccessorView& a, size_t i, int c) {
    return a.buffer + a.view_offset + a.accessor_offset + i * stride_of(a) +
           size_t(c) * gltf_component_size(a.component_type);
}

float load_f32(const unsigned char* p) { float f; std::memcpy(&f, p, 4); return f; }
uint32_t load_u32(const unsigned char* p) { uint32_t v; std::memcpy(&v, p, 4); return v; }
uint16_t load_u16(const unsigned char* p) { uint16_t v; std::memcpy(&v, p, 2); return v; }

}  // namespace

Expected<std::vector<glm::vec3>> read_vec3_float(const AccessorView& a, const SourceLoc& loc) {
    if (a.components != 3 || a.component_type != kGltfFloat)
        return fail(loc, a.what + ": expected VEC3 of FLOAT");
    if (auto r = validate_accessor(a, loc); !r) return fail(r.error());
    std::vector<glm::vec3> out(a.count);
    for (size_t i = 0; i < a.count; ++i)
        out[i] = {load_f32(at(a, i, 0)), load_f32(at(a, i, 1)), load_f32(at(a, i, 2))};
    return out;
}

Expected<std::vector<glm::vec2>> read_texcoords(const AccessorView& a, const SourceLoc& loc) {
    if (a.components != 2) return fail(loc, a.what + ": expected VEC2");
    const bool is_float = a.component_type == kGltfFloat;
    const bool is_unorm = a.normalized && (a.component_type == kGltfUByte || a.component_type == kGltfUShort);
    if (!is_float && !is_unorm) return fail(loc, a.what + ": expected FLOAT or normalized UNSIGNED_BYTE/SHORT");
    if (auto r = validate_accessor(a, loc); !r) return fail(r.error());
    std::vector<glm::vec2> out(a.count);
    for (size_t i = 0; i < a.count; ++i) {
        for (int c = 0; c < 2; ++c) {
            const unsigned char* p = at(a, i, c);
            float v = is_float ? load_f32(p)
                      : a.component_type == kGltfUByte ? float(*p) / 255.0f
                                                        : float(load_u16(p)) / 65535.0f;
            out[i][c] = v;
        }
    }
    return out;
}

Expected<std::vector<uint32_t>> read_indices(const AccessorView& a, const SourceLoc& loc) {
    if (a.components != 1 ||
        (a.component_type != kGltfUByte && a.component_type != kGltfUShort && a.component_type != kGltfUInt))
        return fail(loc, a.what + ": indices must be SCALAR UNSIGNED_BYTE/SHORT/INT");
    if (auto r = validate_accessor(a, loc); !r) return fail(r.error());
    std::vector<uint32_t> out(a.count);
    for (size_t i = 0; i < a.count; ++i) {
        const unsigned char* p = at(a, i, 0);
        out[i] = a.component_type == kGltfUByte ? uint32_t(*p)
                 : a.component_type == kGltfUShort ? uint32_t(load_u16(p))
                                                   : load_u32(p);
    }
    return out;
}

}  // namespace md3r
