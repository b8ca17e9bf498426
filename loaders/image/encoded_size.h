// loaders/image/encoded_size.h — how many pixels an encoded image file of a given size can hold.
//
// Owns: the per-format upper bound on the pixel count an encoded file can really decode to, from
// its size and header (TGA header, PNG IHDR). decode_image refuses a header that declares more, so a
// small (truncated or hostile) file can never make the loader allocate a large pixel buffer: memory
// stays proportional to the file size, within the ImageLoadOptions limits.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace md3r {

// The 18-byte TGA header fields the loader uses.
struct TgaHeader {
    bool valid = false;        // at least 18 bytes
    unsigned image_type = 0;   // 1/2/3 uncompressed, 9/10/11 RLE
    unsigned bits_per_pixel = 0;
    bool top_down = false;     // descriptor bit 5 (the engine ignores it)
    uint64_t data_offset = 0;  // header + image ID + colour map
};
TgaHeader parse_tga_header(std::span<const std::byte> bytes);

struct PixelBudget {
    uint64_t max_pixels = UINT64_MAX;  // no format-specific bound when UINT64_MAX
    std::string why;                   // the rule, for the error message
};

// The largest pixel count a `width` x `height` image of format `ext` (lower-case extension) can
// decode to from `bytes`. Rules: uncompressed TGA holds exactly its pixel data; RLE TGA at most 128
// pixels per (1 + bytes per pixel) bytes; PNG's zlib stream inflates at most 1032:1 and each row
// needs a filter byte; a Huffman-coded JPEG spends at least 1 bit per 8x8 luma block (512 pixels a
// byte); Radiance HDR run-length packets cover at most 127 pixels in 2 bytes per channel (64 a byte
// here); EXR is bounded by its zlib-like ratio (1032:1 on 2-byte half samples).
PixelBudget encoded_pixel_budget(const std::string& ext, std::span<const std::byte> bytes, uint64_t width,
                                 uint64_t height);

// Walks a PNG's chunk list up to IEND and returns why it cannot be a well-formed file (a chunk
// whose declared length runs past the end of the bytes, or over PNG's 2^31 - 1 limit), or an empty
// string. libpng allocates each ancillary chunk (tEXt, iCCP, ...) by its declared length before it
// reads it, so without this walk a 210-byte file declaring a 1.9 GB tEXt chunk allocates 1.9 GB
// (found by fuzz_image).
std::string png_chunk_overrun(std::span<const std::byte> bytes);

}  // namespace md3r
