// loaders/gltf/gltf_prescan.h — safety checks on a glTF's raw JSON before tinygltf sees it.
//
// tinygltf opens external buffers/images and reads image buffer views while it parses, so
// everything that decides WHAT it reads is checked here first: every buffer/image URI must be a
// data: URI or a relative path that stays inside the scene folder (no absolute paths, no "..",
// canonical path inside the folder), and every bufferView must lie inside its buffer's declared
// byteLength (tinygltf itself checks each buffer's data against byteLength, not the views).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "loaders/base/expected.h"

namespace md3r {

// `json` is the JSON text (whole .gltf, or a .glb's JSON chunk found at `json_offset` in the file,
// used to locate syntax errors). `folder` is the scene folder (canonical), `label` names the file
// in messages ("prop.gltf").
Expected<void> prescan_gltf_json(std::string_view json, int64_t json_offset, const std::filesystem::path& folder,
                                 const std::string& label);

// The check on one URI: empty string if allowed, else why not. `kind` is "buffer" or "image".
// Exposed for tests.
std::string check_gltf_uri(const std::string& uri, const std::filesystem::path& folder, const std::string& kind);

// %XX decoding as tinygltf applies to external URIs.
std::string percent_decode(std::string_view uri);

// True when `p` (made absolute and canonical as far as it exists) lies inside `folder`.
bool path_inside_folder(const std::filesystem::path& p, const std::filesystem::path& folder);

}  // namespace md3r
