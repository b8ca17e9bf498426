// loaders/gltf/gltf_writer.h — export a GltfScene as one self-contained .glb.
//
// One binary buffer holds every attribute and the embedded images (bufferViews with mimeType);
// each primitive becomes its own mesh under its own root node; POSITION accessors carry min/max;
// materials keep base colour factor/texture, alpha mode/cutoff, double-sidedness, emissive,
// roughness and metallic. Positions must already be in glTF's +Y up metres. The file is written
// to a temporary name in the same folder and renamed over the target (atomic on POSIX).
#pragma once

#include <filesystem>

#include "loaders/base/expected.h"
#include "loaders/gltf/gltf_mesh.h"

namespace md3r {

Expected<void> write_glb(const GltfScene& scene, const std::filesystem::path& file);

}  // namespace md3r
