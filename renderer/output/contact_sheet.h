// renderer/output/contact_sheet.h — one PNG grid of frame thumbnails, each labelled with its frame number;
// a single small thumbnail as PNG bytes (for pages that embed it).
#pragma once

#include <cstdint>
#include <filesystem>
#include <utility>
#include <vector>

#include "loaders/base/expected.h"

namespace md3r {

// frames: (frame number, image path) in display order. Paths may be PNG/JPEG previews or EXR frames
// (EXRs go through read_exr + the default preview conversion of R,G,B[,A]). Thumbnails are box-filtered
// to thumb_width (height from the first readable frame's aspect), laid out `columns` per row, and the
// frame number is drawn in the bottom-left corner with a built-in 3x5 pixel font. A missing or
// unreadable frame becomes a dark red tile (still labelled); it is an error only if no frame is readable.
Expected<void> write_contact_sheet(const std::vector<std::pair<int, std::filesystem::path>>& frames,
                                   const std::filesystem::path& out_png, int thumb_width = 160, int columns = 6);

// A box-filtered thumbnail of one image (PNG/JPEG preview or EXR) at most max_width pixels wide
// (never enlarged), encoded as PNG bytes. An error when the image cannot be read.
Expected<std::vector<uint8_t>> thumbnail_png(const std::filesystem::path& image, int max_width);

}  // namespace md3r
