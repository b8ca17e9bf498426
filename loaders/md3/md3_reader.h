// loaders/md3/md3_reader.h — parse and validate an MD3 file from memory.
//
// Every block is read through its offset (block order varies) with 64-bit extent checks; any
// structural problem is an Error located by file name and byte offset, e.g.
//   "upper.md3: offset 0x1a4: surface 'u_torso': triangle 12 index 907 >= 880 vertices".
// Non-fatal findings (engine limits exceeded, scaled tags, fix-ups applied) go to Diagnostics.
//
// Normals: decoded through normal_table(options.decode) and normalised before they are stored in
// Md3Surface::normals (the Engine table is not exactly unit length); then the fix-ups of
// normal_fixups.h run per surface, each reported as a warning naming the surface.
// Tags are kept exactly as stored (possibly scaled); evaluate them with normalized_tag_lerp()
// (tag_lerp.h). A byte-swapped (big-endian, ident "3PDI") file is recognised and rejected.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

#include "loaders/base/error.h"
#include "loaders/base/expected.h"
#include "loaders/md3/md3_model.h"
#include "loaders/md3/normal_table.h"

namespace md3r {

struct Md3Options {
    NormalDecode decode = NormalDecode::Seed;  // the article's /255 formula is the default
    bool fix_minus_z = true;       // code 0x8000 (exporter bug, decodes to +Z) -> -Z
    bool fix_rotated = true;       // per-surface fit: normals rotated 90 deg about Z -> corrected
    bool fix_recompute = true;     // normals inconsistent with geometry (> ~45 deg) -> smooth normals
    // Hard caps against hostile files (see docs/limits.md).
    int max_frames = 4096;
    int max_surfaces = 256;
    int max_shaders = 4096;        // per surface
    int max_tags = 256;
    int max_verts = 65536;
    int max_triangles = 131072;
    uint64_t max_file_bytes = 64ull << 20;
};

Expected<Md3Model> read_md3(std::span<const std::byte> data, std::string_view file_name,
                            const Md3Options& options, Diagnostics& diagnostics);

}  // namespace md3r
