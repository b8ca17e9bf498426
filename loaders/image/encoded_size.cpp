// loaders/image/encoded_size.cpp — per-format pixel bounds from the encoded size (see the header).
#include "loaders/image/encoded_size.h"

#include <algorithm>
#include <cstdio>

namespace md3r {
namespace {

unsigned byte_at(std::span<const std::byte> b, size_t i) { return i < b.size() ? std::to_integer<unsigned>(b[i]) : 0u; }
uint64_t sat_mul(uint64_t a, uint64_t b) { return (b != 0 && a > UINT64_MAX / b) ? UINT64_MAX : a * b; }

constexpr uint64_t kDeflateMaxRatio = 1032;  // zlib's best case: 258-byte matches in ~2 bits

PixelBudget tga_budget(std::span<const std::byte> bytes) {
    const TgaHeader t = parse_tga_header(bytes);
    PixelBudget b;
    if (!t.valid) return b;  // the decoder reports the short header
    const uint64_t bpp_bytes = std::max(1u, (t.bits_per_pixel + 7) / 8);
    const uint64_t payload = bytes.size() > t.data_offset ? bytes.size() - t.data_offset : 0;
    if (t.image_type >= 1 && t.image_type <= 3) {
        b.max_pixels = payload / bpp_bytes;
        b.why = "uncompressed, " + std::to_string(t.bits_per_pixel) + " bits per pixel, " +
                std::to_string(payload) + " bytes of pixel data";
    } else if (t.image_type >= 9 && t.image_type <= 11) {
        b.max_pixels = sat_mul(payload / (1 + bpp_bytes), 128);
        b.why = "run-length packets hold at most 128 pixels, " + std::to_string(payload) + " bytes of pixel data";
    }
    return b;
}

PixelBudget png_budget(std::span<const std::byte> bytes, uint64_t w, uint64_t h) {
    PixelBudget b;
    // IHDR: 8-byte signature, length, "IHDR", width, height, bit depth (24), colour type (25).
    if (bytes.size() < 26 || w == 0 || h == 0) return b;
    const unsigned depth = std::max(1u, byte_at(bytes, 24));
    unsigned channels = 1;
    switch (byte_at(bytes, 25)) {
        case 2: channels = 3; break;
        case 4: channels = 2; break;
        case 6: channels = 4; break;
        default: channels = 1; break;  // grey, palette
    }
    const uint64_t row_bytes = 1 + (sat_mul(sat_mul(w, channels), depth) + 7) / 8;  // filter byte + samples
    const uint64_t max_rows = sat_mul(bytes.size(), kDeflateMaxRatio) / row_bytes;
    b.max_pixels = sat_mul(std::min(max_rows, h), w);
    b.why = "zlib inflates at most 1032:1 and each of its rows needs " + std::to_string(row_bytes) + " bytes";
    return b;
}

}  // namespace

TgaHeader parse_tga_header(std::span<const std::byte> b) {
    TgaHeader h;
    if (b.size() < 18) return h;
    h.valid = true;
    h.image_type = byte_at(b, 2);
    h.bits_per_pixel = byte_at(b, 16);
    h.top_down = (byte_at(b, 17) & 0x20u) != 0;
    const uint64_t id_len = byte_at(b, 0);
    const uint64_t cmap_len = byte_at(b, 1) ? (byte_at(b, 5) | (byte_at(b, 6) << 8)) : 0;
    const uint64_t cmap_entry = (byte_at(b, 7) + 7) / 8;
    h.data_offset = 18 + id_len + cmap_len * cmap_entry;
    return h;
}

std::string png_chunk_overrun(std::span<const std::byte> bytes) {
    constexpr uint64_t kSignature = 8, kChunkFrame = 12;  // length + type + CRC
    constexpr uint64_t kMaxChunkLength = 0x7fffffffu;     // PNG spec: lengths fit in 31 bits
    uint64_t at = kSignature;
    while (at + 8 <= bytes.size()) {
        const uint64_t length = (uint64_t{byte_at(bytes, at)} << 24) | (byte_at(bytes, at + 1) << 16) |
                                (byte_at(bytes, at + 2) << 8) | byte_at(bytes, at + 3);
        std::string type;
        for (uint64_t i = 4; i < 8; ++i) {
            const unsigned c = byte_at(bytes, at + i);
            type += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
        }
        const uint64_t left = bytes.size() - at - std::min<uint64_t>(bytes.size() - at, kChunkFrame);
        if (length > kMaxChunkLength || length > left) {
            char offset[32];
            std::snprintf(offset, sizeof offset, "0x%llx", static_cast<unsigned long long>(at));
            return "chunk '" + type + "' at offset " + offset + " declares " + std::to_string(length) +
                   " bytes but the file has " + std::to_string(left) + " left";
        }
        if (type == "IEND") break;
        at += kChunkFrame + length;
    }
    return {};
}

PixelBudget encoded_pixel_budget(const std::string& ext, std::span<const std::byte> bytes, uint64_t width,
                                 uint64_t height) {
    const uint64_t n = bytes.size();
    if (ext == "tga") return tga_budget(bytes);
    if (ext == "png") return png_budget(bytes, width, height);
    PixelBudget b;
    if (ext == "jpg" || ext == "jpeg") {
        b.max_pixels = sat_mul(n, 512);
        b.why = "Huffman-coded JPEG needs at least 1 bit per 8x8 block, 512 pixels per byte";
    } else if (ext == "hdr") {
        b.max_pixels = sat_mul(n, 64);
        b.why = "Radiance run-length packets, at most 64 pixels per byte";
    } else if (ext == "exr") {
        b.max_pixels = sat_mul(n, kDeflateMaxRatio / 2);
        b.why = "at most 1032:1 on 2-byte samples, 516 pixels per byte";
    }
    return b;
}

}  // namespace md3r
