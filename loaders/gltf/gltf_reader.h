// loaders/gltf/gltf_reader.h — import .gltf / .glb static props into a flat GltfScene.
//
// Triangle primitives (mode 4) with POSITION (required), NORMAL and TEXCOORD_0, indexed
// (uint8/16/32) or not; the node hierarchy of the default scene is flattened (positions and
// normals baked to the scene root, winding flipped under mirroring transforms); materials keep
// base colour factor + texture (encoded bytes), alpha mode/cutoff, double-sidedness, emissive,
// roughness and metallic. Missing normals stay empty (the caller computes flat normals).
//
// Untrusted input: URIs must stay inside the file's folder, sizes are capped by GltfLimits, and
// every accessor is bounds-checked before it is read. Unsupported content (other primitive modes,
// sparse accessors, quantized positions, morph targets) is skipped with a warning.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "loaders/base/error.h"
#include "loaders/base/expected.h"
#include "loaders/gltf/gltf_mesh.h"

namespace md3r {

struct GltfLimits {
    uint64_t max_file_bytes = 256ull << 20;  // the file plus every external buffer/image it loads
    uint64_t max_image_bytes = 256ull << 20; // the encoded bytes all its images keep (each image
                                             // naming a buffer view gets its own copy of it)
    uint64_t max_vertices = 10'000'000;      // summed over all output primitives (after instancing)
    uint64_t max_triangles = 10'000'000;
};

// Errors are located by the file's name ("prop.gltf: buffer uri '../x.bin' escapes the scene folder").
Expected<GltfScene> read_gltf(const std::filesystem::path& file, const GltfLimits& limits, Diagnostics& diag);

// The same from memory: `bytes` is a .gltf or .glb file, `folder` the canonical folder its relative
// URIs resolve in (and may not leave), `label` names it in messages.
Expected<GltfScene> parse_gltf(std::span<const unsigned char> bytes, const std::filesystem::path& folder,
                               const std::string& label, const GltfLimits& limits, Diagnostics& diag);

}  // namespace md3r
