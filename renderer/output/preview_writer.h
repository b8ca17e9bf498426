// renderer/output/preview_writer.h — 8-bit sRGB previews (PNG or JPEG) of a linear frame, via OIIO.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "loaders/base/expected.h"
#include "loaders/base/math.h"
#include "renderer/core/frame_image.h"
#include "renderer/output/view_transform.h"

namespace md3r {

// Linear grey (18 %, photographic middle grey) that shadow-catcher previews are composited over, so
// the PNG shows what the EXR gives "over" a plate.
inline constexpr float kPreviewBackdrop = 0.18f;
// The two linear greys of a checkerboard backdrop (docs/aovs.md, "Previews").
inline constexpr float kCheckerDark = 0.10f, kCheckerLight = 0.30f;

struct PreviewOptions {
    float exposure = 0.0f;     // stops: colour * 2^exposure before encoding
    bool keep_alpha = false;   // PNG only: write RGBA (un-premultiplied, as PNG stores it)
    vec3 background{0.0f};     // linear colour the premultiplied beauty is composited over (no alpha kept)
    bool checker = false;      // composite over a checkerboard of kCheckerDark/kCheckerLight instead
    int checker_size = 16;     // its squares, in pixels
    ViewTransform view = ViewTransform::Standard;  // tone curve before the 8-bit sRGB encoding
    int jpeg_quality = 90;     // 1..100
    // Channel names of the (premultiplied) beauty; alpha is optional (missing = opaque).
    std::string red = "R", green = "G", blue = "B", alpha = "A";
};

// Exposure, compositing, the view transform (exact linear -> sRGB for Standard), round to 8 bit;
// written atomically.
// The format comes from the extension: .png, .jpg/.jpeg.
Expected<void> write_preview(const FrameImage& fb, const std::filesystem::path& path, const PreviewOptions& options = {});

// The same conversion into memory: width*height*(3 or 4) bytes, row 0 = top.
Expected<std::vector<uint8_t>> preview_pixels(const FrameImage& fb, const PreviewOptions& options, int& channels);

// Writes 8-bit pixels (1, 3 or 4 channels) as PNG/JPEG through OIIO, atomically. Shared with the contact sheet.
Expected<void> write_8bit_image(const std::vector<uint8_t>& pixels, int width, int height, int channels,
                                const std::filesystem::path& path, int jpeg_quality = 90);

}  // namespace md3r
