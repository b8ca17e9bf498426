// renderer/output/contact_sheet.h — one PNG grid of frame thumbnails, each labelled with its frame number;
// a single small thumbnail as PNG bytes (for pages that embed it).
#pragma once

#include <cstdint>
#include <filesystem>
#include <utility>
#include <vector>

#include "loaders/base/expected.h"
#include "loaders/base/math.h"
#include "renderer/output/view_transform.h"

namespace md3r {

struct ContactSheetOptions {
    int thumb_width = 160;  // pixels (8..4096)
    int columns = 6;
    // What frames with transparency (a shadow catcher's, a transparent film's) are composited over:
    // a linear colour (default the previews' 18 % grey) or a checkerboard of two greys.
    vec3 backdrop{0.18f};
    bool checker = false;
    ViewTransform view = ViewTransform::Standard;  // for EXR frames (PNG previews already have theirs)
};

// frames: (frame number, image path) in display order. Paths may be PNG/JPEG previews or EXR frames
// (EXRs go through read_exr + the preview conversion of R,G,B[,A] over the backdrop in the chosen
// view; PNGs with alpha are blended over the backdrop as a browser shows them). Thumbnails are
// box-filtered to thumb_width (height from the first readable frame's aspect), laid out `columns`
// per row, and the frame number is drawn in the bottom-left corner with a built-in 3x5 pixel font. A
// missing or unreadable frame becomes a dark red tile (still labelled); it is an error only if no
// frame is readable.
Expected<void> write_contact_sheet(const std::vector<std::pair<int, std::filesystem::path>>& frames,
                                   const std::filesystem::path& out_png, const ContactSheetOptions& options = {});

// A box-filtered thumbnail of one image (PNG/JPEG preview or EXR) at most max_width pixels wide
// (never enlarged), encoded as PNG bytes. An error when the image cannot be read.
Expected<std::vector<uint8_t>> thumbnail_png(const std::filesystem::path& image, int max_width);

}  // namespace md3r
