// loaders/q3/file_limits.h — the largest file of each Quake III text kind the loaders will read.
//
// Checked by the VFS from the declared size before anything is allocated (Vfs::read's max_bytes),
// far above what real files need (OpenArena: skins < 2 KiB, shader scripts < 90 KiB, animation.cfg
// < 4 KiB) and far below the VFS's general 256 MiB entry limit. animation.cfg is read up to 1 MiB so
// the parser can report the engine's own rule (files of 19999 bytes or more are rejected).
#pragma once

#include <cstdint>

namespace md3r {

inline constexpr uint64_t kMaxSkinFileBytes = 1u << 20;             // 1 MiB
inline constexpr uint64_t kMaxShaderScriptFileBytes = 8u << 20;     // 8 MiB
inline constexpr uint64_t kMaxAnimationCfgFileBytes = 1u << 20;     // 1 MiB

}  // namespace md3r
