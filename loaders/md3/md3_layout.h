// loaders/md3/md3_layout.h — byte layout constants of the MD3 format (header, frame, tag, surface).
// Shared by the reader and the in-memory test writer so both agree on every offset.
#pragma once

#include <cstdint>

namespace md3r::md3_layout {

inline constexpr int32_t kVersion = 15;
inline constexpr uint64_t kHeaderSize = 108;
inline constexpr uint64_t kFrameSize = 56;
inline constexpr uint64_t kTagSize = 112;
inline constexpr uint64_t kSurfaceHeaderSize = 108;
inline constexpr uint64_t kShaderSize = 68;
inline constexpr uint64_t kTriangleSize = 12;
inline constexpr uint64_t kStSize = 8;
inline constexpr uint64_t kXyzNormalSize = 8;
inline constexpr uint64_t kNameSize = 64;       // MAX_QPATH
inline constexpr uint64_t kFrameNameSize = 16;

// Header field offsets.
inline constexpr uint64_t kHdrIdent = 0, kHdrVersion = 4, kHdrName = 8, kHdrFlags = 72,
                          kHdrNumFrames = 76, kHdrNumTags = 80, kHdrNumSurfaces = 84,
                          kHdrNumSkins = 88, kHdrOfsFrames = 92, kHdrOfsTags = 96,
                          kHdrOfsSurfaces = 100, kHdrOfsEnd = 104;
// Frame field offsets.
inline constexpr uint64_t kFrmMins = 0, kFrmMaxs = 12, kFrmLocalOrigin = 24, kFrmRadius = 36, kFrmName = 40;
// Tag field offsets.
inline constexpr uint64_t kTagName = 0, kTagOrigin = 64, kTagAxis = 76;
// Surface header field offsets (ofs* fields count from the surface start).
inline constexpr uint64_t kSrfIdent = 0, kSrfName = 4, kSrfFlags = 68, kSrfNumFrames = 72,
                          kSrfNumShaders = 76, kSrfNumVerts = 80, kSrfNumTriangles = 84,
                          kSrfOfsTriangles = 88, kSrfOfsShaders = 92, kSrfOfsSt = 96,
                          kSrfOfsXyzNormals = 100, kSrfOfsEnd = 104;

// Q3 limits (qfiles.h) and the ioq3 renderergl1 limits (SHADER_MAX_VERTEXES / SHADER_MAX_INDEXES).
inline constexpr int kQ3MaxFrames = 1024, kQ3MaxTags = 16, kQ3MaxSurfaces = 32, kQ3MaxShaders = 256,
                     kQ3MaxVerts = 4096, kQ3MaxTriangles = 8192;
inline constexpr int kGl1MaxVerts = 999, kGl1MaxTriangles = 1999;

// The code the Blender exporter writes for -Z; it decodes to +Z.
inline constexpr uint16_t kMinusZBugCode = 0x8000;

}  // namespace md3r::md3_layout
