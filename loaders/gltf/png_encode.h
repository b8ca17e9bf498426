// loaders/gltf/png_encode.h — a minimal PNG encoder (8-bit RGB/RGBA, stored deflate, no zlib).
//
// For procedurally generated textures embedded in .glb files (builtin_props). The IDAT stream
// uses uncompressed ("stored") deflate blocks, so files are about the raw size; CRC-32 and
// Adler-32 are computed here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace md3r {

uint32_t crc32(std::span<const unsigned char> data, uint32_t crc = 0);
uint32_t adler32(std::span<const unsigned char> data, uint32_t adler = 1);

// `pixels` holds width*height*channels bytes, rows top to bottom; channels is 3 (RGB) or 4 (RGBA).
// Returns an empty vector for invalid arguments.
std::vector<std::byte> encode_png(int width, int height, int channels, std::span<const uint8_t> pixels);

}  // namespace md3r
