// renderer/core/version.h — the program's version: what --version prints, EXR headers ("software")
// and sidecars/reports record.
#pragma once

namespace md3r {

inline constexpr const char* kVersion = "0.1.0";

}  // namespace md3r
