// renderer/core/sha256.h — SHA-256 (FIPS 180-4) of a byte string, as 64 lower-case hex digits: the
// scene file's fingerprint in each frame's EXR header (render:scene_sha256, docs/aovs.md).
#pragma once

#include <string>
#include <string_view>

namespace md3r {

std::string sha256_hex(std::string_view bytes);

}  // namespace md3r
