// loaders/gltf/png_encode.cpp — PNG chunks, zlib framing with stored deflate blocks, CRC/Adler.
#include "loaders/gltf/png_encode.h"

#include <algorithm>
#include <array>
#include <string_view>

namespace md3r {

namespace {

std::array<uint32_t, 256> make_crc_table() {
    std::array<uint32_t, 256> t{};
    for (uint32_t n = 0; n < 256; ++n) {
        uint32_t c = n;
        for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        t[n] = c;
    }
    return t;
}

void put_be32(std::vector<unsigned char>& out, uint32_t v) {
    out.push_back(uint8_t(v >> 24));
    out.push_back(uint8_t(v >> 16));
    out.push_back(uint8_t(v >> 8));
    out.push_back(uint8_t(v));
}

void put_chunk(std::vector<unsigned char>& png, std::string_view type, const std::vector<unsigned char>& data) {
    put_be32(png, uint32_t(data.size()));
    const size_t start = png.size();
    png.insert(png.end(), type.begin(), type.end());
    png.insert(png.end(), data.begin(), data.end());
    put_be32(png, crc32(std::span<const unsigned char>(png.data() + start, png.size() - start)));
}

}  // namespace

uint32_t crc32(std::span<const unsigned char> data, uint32_t crc) {
    static const std::array<uint32_t, 256> table = make_crc_table();
    uint32_t c = crc ^ 0xFFFFFFFFu;
    for (unsigned char b : data) c = table[(c ^ b) & 0xFF] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
}

uint32_t adler32(std::span<const unsigned char> data, uint32_t adler) {
    uint32_t a = adler & 0xFFFF, b = adler >> 16;
    for (unsigned char x : data) {
        a = (a + x) % 65521u;
        b = (b + a) % 65521u;
    }
    return (b << 16) | a;
}

std::vector<std::byte> encode_png(int width, int height, int channels, std::span<const uint8_t> pixels) {
    if (width <= 0 || height <= 0 || (channels != 3 && channels != 4) || width > (1 << 16) || height > (1 << 16))
        return {};
    const size_t row = size_t(width) * size_t(channels);
    if (pixels.size() != row * size_t(height)) return {};

    // Filtered scanlines: filter type 0 (None) before each row.
    std::vector<unsigned char> raw;
    raw.reserve((row + 1) * size_t(height));
    for (int y = 0; y < height; ++y) {
        raw.push_back(0);
        raw.insert(raw.end(), pixels.begin() + std::ptrdiff_t(row * size_t(y)),
                   pixels.begin() + std::ptrdiff_t(row * size_t(y + 1)));
    }

    // zlib stream: CMF/FLG (deflate, 32K window, no dict, check bits), stored blocks, Adler-32.
    std::vector<unsigned char> z = {0x78, 0x01};
    size_t pos = 0;
    do {
        const size_t n = std::min<size_t>(65535, raw.size() - pos);
        const bool final = pos + n == raw.size();
        z.push_back(final ? 1 : 0);  // BFINAL, BTYPE=00
        z.push_back(uint8_t(n));
        z.push_back(uint8_t(n >> 8));
        z.push_back(uint8_t(~n));
        z.push_back(uint8_t(~n >> 8));
        z.insert(z.end(), raw.begin() + std::ptrdiff_t(pos), raw.begin() + std::ptrdiff_t(pos + n));
        pos += n;
    } while (pos < raw.size());
    put_be32(z, adler32(raw));

    std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
    std::vector<unsigned char> ihdr;
    put_be32(ihdr, uint32_t(width));
    put_be32(ihdr, uint32_t(height));
    ihdr.push_back(8);                        // bit depth
    ihdr.push_back(channels == 4 ? 6 : 2);    // colour type RGBA / RGB
    ihdr.push_back(0);                        // deflate
    ihdr.push_back(0);                        // adaptive filtering
    ihdr.push_back(0);                        // no interlace
    put_chunk(png, "IHDR", ihdr);
    put_chunk(png, "IDAT", z);
    put_chunk(png, "IEND", {});

    std::vector<std::byte> out(png.size());
    for (size_t i = 0; i < png.size(); ++i) out[i] = std::byte(png[i]);
    return out;
}

}  // namespace md3r
