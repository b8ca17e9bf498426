// loaders/md3/md3_reader.cpp — read_md3: header checks (docs/md3-format.md §checks.header, numbered
// as there), the surface walk, and the order in which frames, tags, surfaces and normal fix-ups are
// processed.
//
// Allocation bound: every count is checked against the file size (count x record size must fit in
// its block, which must fit in the file) before anything is allocated, so memory use is bounded by a
// small multiple of the input size, which itself is capped by Md3Options::max_file_bytes.
#include <cstring>

#include "loaders/md3/md3_internal.h"
#include "loaders/md3/md3_layout.h"
#include "loaders/md3/normal_fixups.h"

namespace md3r {

using namespace md3_layout;
using md3_detail::hex;
using md3_detail::range;
using md3_detail::ReadContext;

namespace {

struct Count {
    const char* name;
    uint64_t field;
    int cap;      // reader limit (error above)
    int q3_limit; // Q3 limit (warning above)
};

Expected<void> check_block(const ReadContext& c, const char* block, uint64_t field, int64_t ofs,
                           uint64_t bytes) {
    const uint64_t size = c.r.size();
    if (ofs < static_cast<int64_t>(kHeaderSize) || static_cast<uint64_t>(ofs) > size)
        return c.error(field, std::string(block) + " offset " + std::to_string(ofs) + " outside file (size " +
                                  std::to_string(size) + ")");
    if (!c.r.contains(static_cast<uint64_t>(ofs), bytes))
        return c.error(field, std::string(block) + " block " +
                                  range(static_cast<uint64_t>(ofs), static_cast<uint64_t>(ofs) + bytes) +
                                  " outside file (size " + std::to_string(size) + ")");
    return {};
}

}  // namespace

Expected<Md3Model> read_md3(std::span<const std::byte> data, std::string_view file_name,
                            const Md3Options& options, Diagnostics& diagnostics) {
    ReadContext c{ByteReader(data), std::string(file_name), options, diagnostics};
    const uint64_t size = c.r.size();

    // 1: size.
    if (size < kHeaderSize)
        return c.error(0, "file too small (" + std::to_string(size) + " bytes, the header needs 108)");
    if (size > options.max_file_bytes)
        return c.error(0, "file too large (" + std::to_string(size) + " bytes, limit " +
                              std::to_string(options.max_file_bytes) + ")");

    // 2: ident. Big-endian (byte-swapped) files are recognised and refused.
    const auto* bytes = reinterpret_cast<const char*>(data.data());
    if (std::memcmp(bytes, "IDP3", 4) != 0) {
        if (std::memcmp(bytes, "3PDI", 4) == 0)
            return c.error(kHdrIdent, "byte-swapped (big-endian) MD3: ident reads '3PDI'; not supported");
        char buf[64];
        std::snprintf(buf, sizeof buf, "bad ident %08x (expected IDP3)", static_cast<unsigned>(c.r.u32(0).value_or(0)));
        return c.error(kHdrIdent, buf);
    }
    // 3: version.
    if (const int32_t v = c.i32(kHdrVersion); v != kVersion)
        return c.error(kHdrVersion, "unsupported version " + std::to_string(v) + " (expected 15)");

    // 4: counts.
    const Count counts[3] = {{"numFrames", kHdrNumFrames, options.max_frames, kQ3MaxFrames},
                             {"numTags", kHdrNumTags, options.max_tags, kQ3MaxTags},
                             {"numSurfaces", kHdrNumSurfaces, options.max_surfaces, kQ3MaxSurfaces}};
    int32_t value[3];
    for (int i = 0; i < 3; ++i) {
        value[i] = c.i32(counts[i].field);
        if (value[i] < 0)
            return c.error(counts[i].field, std::string("negative ") + counts[i].name + " (" +
                                                std::to_string(value[i]) + ")");
        if (i == 0 && value[i] == 0) return c.error(counts[i].field, "no frames");
        if (value[i] > counts[i].cap)
            return c.error(counts[i].field, std::string(counts[i].name) + " " + std::to_string(value[i]) +
                                                " exceeds the reader limit " + std::to_string(counts[i].cap));
    }
    const int32_t num_frames = value[0], num_tags = value[1], num_surfaces = value[2];
    for (int i = 0; i < 3; ++i)
        if (value[i] > counts[i].q3_limit)
            c.warn(counts[i].field, std::string(counts[i].name) + " " + std::to_string(value[i]) +
                                        " exceeds Q3 limit " + std::to_string(counts[i].q3_limit));
    // 5: absurd counts, before any allocation.
    const uint64_t frame_bytes = static_cast<uint64_t>(num_frames) * kFrameSize;
    const uint64_t tag_bytes = static_cast<uint64_t>(num_frames) * static_cast<uint64_t>(num_tags) * kTagSize;
    if (kHeaderSize + frame_bytes + tag_bytes > size)
        return c.error(kHdrNumFrames, std::to_string(num_frames) + " frames with " + std::to_string(num_tags) +
                                          " tags need " + std::to_string(frame_bytes + tag_bytes) +
                                          " bytes, file has " + std::to_string(size));
    if (kHeaderSize + static_cast<uint64_t>(num_surfaces) * kSurfaceHeaderSize > size)
        return c.error(kHdrNumSurfaces, std::to_string(num_surfaces) + " surfaces need at least " +
                                            std::to_string(num_surfaces * kSurfaceHeaderSize) +
                                            " bytes, file has " + std::to_string(size));

    // 6: block offsets and extents.
    const int64_t ofs_frames = c.i32(kHdrOfsFrames), ofs_tags = c.i32(kHdrOfsTags);
    const int64_t ofs_surfaces = c.i32(kHdrOfsSurfaces), ofs_end = c.i32(kHdrOfsEnd);
    MD3R_CHECK(check_block(c, "frames", kHdrOfsFrames, ofs_frames, frame_bytes));
    MD3R_CHECK(check_block(c, "tags", kHdrOfsTags, ofs_tags, tag_bytes));
    MD3R_CHECK(check_block(c, "surfaces", kHdrOfsSurfaces, ofs_surfaces,
                           static_cast<uint64_t>(num_surfaces) * kSurfaceHeaderSize));
    MD3R_CHECK(check_block(c, "end", kHdrOfsEnd, ofs_end, 0));
    if (static_cast<uint64_t>(ofs_end) != size)
        c.warn(kHdrOfsEnd, "header ofsEnd " + std::to_string(ofs_end) + " != file size " + std::to_string(size));

    Md3Model m;
    m.file_name = c.file;
    m.num_frames = num_frames;
    m.num_tags = num_tags;
    MD3R_CHECK(md3_detail::read_frames(c, static_cast<uint64_t>(ofs_frames), m));
    MD3R_CHECK(md3_detail::read_tags(c, static_cast<uint64_t>(ofs_tags), m));

    // Surfaces (there may be none), following each surface's ofsEnd: §checks.surface.
    m.surfaces.reserve(static_cast<size_t>(num_surfaces));
    uint64_t pos = static_cast<uint64_t>(ofs_surfaces);
    for (int s = 0; s < num_surfaces; ++s) {
        uint64_t surface_size = 0;
        MD3R_TRY(Md3Surface surf, md3_detail::read_surface(c, pos, s, num_frames, surface_size));
        md3_detail::warn_surface_quality(c, surf);
        apply_normal_fixups(surf, c.file, options, diagnostics);
        m.surfaces.push_back(std::move(surf));
        pos += surface_size;  // surface_size > 0 and pos + surface_size <= size were checked
    }
    md3_detail::warn_surface_names(c, m);
    md3_detail::warn_frame_bounds(c, m, static_cast<uint64_t>(ofs_frames));
    return m;
}

}  // namespace md3r
