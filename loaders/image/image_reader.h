// loaders/image/image_reader.h — decoding skin images and environment maps into ImageRGBA.
//
// Owns: in-memory decoding (bytes from the VFS) and on-disk decoding through OpenImageIO, always to
// linear float RGBA with straight alpha and row 0 = top; size limits checked from the header before
// any pixel allocation; sRGB decoding of 8/16-bit files; the engine's default texture.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>

#include "loaders/base/expected.h"
#include "loaders/base/image_data.h"

namespace md3r {

struct ImageLoadOptions {
    // Integer (8/16-bit) files are sRGB encoded: decode RGB (never alpha) to linear. Float/half
    // files (HDR, EXR) are linear already and are never converted.
    bool srgb_to_linear = true;
    int max_dimension = 8192;                 // refuse wider or taller images
    uint64_t max_pixels = 64ull << 20;        // refuse images with more pixels (64 Mi)
};

// Decode an image held in memory. The extension of `name` selects the format (tga, jpg, jpeg, png,
// hdr, exr; case-insensitive); `name` is also used in error messages. 1/2/3-channel images are
// expanded to RGBA (grey -> RGB, missing alpha = 1). 32-bit TGAs whose descriptor declares 0 alpha
// bits still get their 4th byte as alpha (as the engine does). Never throws, never prints.
Expected<ImageRGBA> decode_image(std::span<const std::byte> bytes, std::string_view name,
                                 const ImageLoadOptions& options = {});

// Read an image file from disk (environment maps, tests). Same rules as decode_image.
Expected<ImageRGBA> read_image_file(const std::filesystem::path& path, const ImageLoadOptions& options = {});

// The engine's default texture: 16x16, grey (32,32,32) inside a 1-texel white border, opaque,
// returned linear (sRGB-decoded) like every other ImageRGBA.
ImageRGBA engine_default_image();

// Exact sRGB transfer functions used by the loader (and usable by tests / writers).
float srgb_to_linear(float v);
float linear_to_srgb(float v);

}  // namespace md3r
