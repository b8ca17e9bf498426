// loaders/gltf/gltf_accessor.h — bounds-checked decoding of glTF accessor data.
//
// The reader describes each accessor as an AccessorView (plain numbers copied out of tinygltf)
// over the raw buffer bytes; these functions validate the whole extent (buffer view inside the
// buffer, every element inside the view, stride, component type) BEFORE touching any byte, so a
// malformed file yields an Error instead of an out-of-bounds read.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "loaders/base/expected.h"

namespace md3r {

// glTF componentType codes.
inline constexpr int kGltfByte = 5120, kGltfUByte = 5121, kGltfShort = 5122, kGltfUShort = 5123,
                     kGltfUInt = 5125, kGltfFloat = 5126;

struct AccessorView {
    const unsigned char* buffer = nullptr;  // the whole buffer's bytes
    size_t buffer_size = 0;
    size_t view_offset = 0, view_length = 0;
    size_t view_stride = 0;      // 0 = tightly packed
    size_t accessor_offset = 0;  // within the view
    size_t count = 0;
    int component_type = 0;      // kGltf*
    int components = 0;          // 1 SCALAR, 2 VEC2, 3 VEC3, 4 VEC4
    bool normalized = false;
    std::string what;            // "accessor 3 (POSITION)" for messages
};

// Bytes of one component, or 0 for an unknown type.
size_t gltf_component_size(int component_type);

// Checks the whole extent of the accessor; `loc` locates the error.
Expected<void> validate_accessor(const AccessorView& a, const SourceLoc& loc);

// VEC3 float (POSITION, NORMAL).
Expected<std::vector<glm::vec3>> read_vec3_float(const AccessorView& a, const SourceLoc& loc);
// VEC2 float, or normalized unsigned byte/short (TEXCOORD_0).
Expected<std::vector<glm::vec2>> read_texcoords(const AccessorView& a, const SourceLoc& loc);
// SCALAR unsigned byte/short/int (indices).
Expected<std::vector<uint32_t>> read_indices(const AccessorView& a, const SourceLoc& loc);

}  // namespace md3r
