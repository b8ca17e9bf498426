// renderer/output/contact_sheet.cpp — reading frames (the image loader for 8-bit files, read_exr for
// EXR), one at a time, box-filtered thumbnails, grid layout and a tiny 3x5 digit font for the labels.
#include <OpenImageIO/Imath.h>  // must precede other OIIO headers

#include "renderer/output/contact_sheet.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <optional>
#include <random>
#include <string>

#include "loaders/image/image_reader.h"
#include "renderer/output/exr_writer.h"
#include "renderer/output/preview_writer.h"

namespace md3r {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxInputSide = 16384;
// 8-bit frames: at most an 8K UHD frame's pixels (the renderer's own limit), so one frame being read
// takes at most about 1.2 GB (the loader's float RGBA plus 3 bytes a pixel here), checked from the header.
constexpr uint64_t kMaxInputPixels = 33177600;
constexpr int kPad = 4;
constexpr uint8_t kBackground = 24;

struct Rgb8 {
    int w = 0, h = 0;
    std::vector<uint8_t> px;  // 3 per pixel
};

vec3 encode_standard(const vec3& lin) {
    return vec3(view_encode(lin.r, ViewTransform::Standard), view_encode(lin.g, ViewTransform::Standard),
                view_encode(lin.b, ViewTransform::Standard));
}

// The backdrop display-encoded once per frame; at(x, y) picks the colour of source pixel (x, y)
// (checker squares are `square` pixels).
struct EncodedBackdrop {
    vec3 first, second;  // the colour twice, or the checker's dark and light squares
    int square = 1;
    EncodedBackdrop(const ContactSheetOptions& o, int sq)
        : first(encode_standard(o.checker ? vec3(kCheckerDark) : o.backdrop)),
          second(o.checker ? encode_standard(vec3(kCheckerLight)) : first),
          square(sq) {}
    const vec3& at(int x, int y) const { return ((x / square + y / square) & 1) ? second : first; }
};

// Checker squares of about 8 thumbnail pixels, in source pixels.
int checker_square(int src_w, int thumb_w) { return std::max(1, src_w * 8 / std::max(thumb_w, 1)); }

std::optional<Rgb8> load_rgb8(const fs::path& p, const ContactSheetOptions& sheet = {}) {
    std::string ext = p.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".exr") {
        // Only the beauty, at most an 8K frame's worth: a frame's AOVs and Cryptomatte layers
        // would take many times the memory of what a thumbnail shows.
        ExrReadOptions ro;
        ro.channels = {"R", "G", "B", "A"};
        ro.max_samples = 4 * kMaxInputPixels;
        auto fb = read_exr(p, ro);
        if (!fb) return std::nullopt;
        PreviewOptions po;
        po.background = sheet.backdrop;
        po.checker = sheet.checker;
        po.checker_size = checker_square(fb->width, sheet.thumb_width);
        po.view = sheet.view;
        int nch = 0;
        auto px = preview_pixels(*fb, po, nch);
        if (!px || nch != 3) return std::nullopt;
        return Rgb8{fb->width, fb->height, std::move(*px)};
    }
    // PNG/JPEG/TGA through the image loader: its header checks (side, pixel budget, what the file's
    // size can hold, PNG chunk lengths) run before any pixel buffer is allocated.
    ImageLoadOptions o;
    o.srgb_to_linear = false;  // keep the file's 8-bit values
    o.max_dimension = kMaxInputSide;
    o.max_pixels = kMaxInputPixels;
    auto rgba = read_image_file(p, o);
    if (!rgba) return std::nullopt;
    Rgb8 img{rgba->width, rgba->height, std::vector<uint8_t>(static_cast<size_t>(rgba->width) * rgba->height * 3)};
    const EncodedBackdrop backdrop(sheet, checker_square(rgba->width, sheet.thumb_width));
    for (size_t i = 0, n = static_cast<size_t>(rgba->width) * rgba->height; i < n; ++i) {
        const float a = std::clamp(rgba->pixels[4 * i + 3], 0.0f, 1.0f);
        const vec3 bg = a < 1.0f ? backdrop.at(static_cast<int>(i % rgba->width), static_cast<int>(i / rgba->width))
                                 : vec3(0.0f);
        for (int c = 0; c < 3; ++c) {
            const float v = std::clamp(rgba->pixels[4 * i + c], 0.0f, 1.0f) * a + bg[c] * (1.0f - a);
            img.px[3 * i + c] = static_cast<uint8_t>(std::lround(v * 255.0f));
        }
    }
    return img;
}

// Area average of the source rectangle each thumbnail pixel covers (at least one source pixel).
void draw_thumbnail(const Rgb8& src, std::vector<uint8_t>& sheet, int sheet_w, int x0, int y0, int tw, int th) {
    for (int y = 0; y < th; ++y) {
        const int sy0 = static_cast<int>(static_cast<int64_t>(y) * src.h / th);
        const int sy1 = std::max(sy0 + 1, static_cast<int>(static_cast<int64_t>(y + 1) * src.h / th));
        for (int x = 0; x < tw; ++x) {
            const int sx0 = static_cast<int>(static_cast<int64_t>(x) * src.w / tw);
            const int sx1 = std::max(sx0 + 1, static_cast<int>(static_cast<int64_t>(x + 1) * src.w / tw));
            uint32_t sum[3] = {0, 0, 0};
            uint32_t n = 0;
            for (int sy = sy0; sy < sy1 && sy < src.h; ++sy)
                for (int sx = sx0; sx < sx1 && sx < src.w; ++sx, ++n)
                    for (int c = 0; c < 3; ++c) sum[c] += src.px[3 * (static_cast<size_t>(sy) * src.w + sx) + c];
            uint8_t* d = sheet.data() + 3 * (static_cast<size_t>(y0 + y) * sheet_w + x0 + x);
            for (int c = 0; c < 3; ++c) d[c] = static_cast<uint8_t>(n ? (sum[c] + n / 2) / n : 0);
        }
    }
}

// 3x5 glyphs, one row per entry, bit 2 = left column. Index 10 is '-'.
constexpr uint8_t kGlyphs[11][5] = {
    {7, 5, 5, 5, 7}, {2, 6, 2, 2, 7}, {7, 1, 7, 4, 7}, {7, 1, 7, 1, 7}, {5, 5, 7, 1, 1}, {7, 4, 7, 1, 7},
    {7, 4, 7, 5, 7}, {7, 1, 1, 1, 1}, {7, 5, 7, 5, 7}, {7, 5, 7, 1, 7}, {0, 0, 7, 0, 0},
};

void fill_rect(std::vector<uint8_t>& sheet, int sheet_w, int sheet_h, int x0, int y0, int w, int h, uint8_t r,
               uint8_t g, uint8_t b) {
    for (int y = std::max(0, y0); y < std::min(sheet_h, y0 + h); ++y)
        for (int x = std::max(0, x0); x < std::min(sheet_w, x0 + w); ++x) {
            uint8_t* d = sheet.data() + 3 * (static_cast<size_t>(y) * sheet_w + x);
            d[0] = r;
            d[1] = g;
            d[2] = b;
        }
}

// White digits on a black box, bottom-left of the tile.
void draw_label(std::vector<uint8_t>& sheet, int sheet_w, int sheet_h, int tile_x, int tile_y, int th, int scale,
                int number) {
    const std::string text = std::to_string(number);
    const int char_w = 4 * scale;  // 3 columns + 1 spacing
    const int box_w = static_cast<int>(text.size()) * char_w + scale;
    const int box_h = 7 * scale;
    const int bx = tile_x, by = tile_y + th - box_h;
    fill_rect(sheet, sheet_w, sheet_h, bx, by, box_w, box_h, 0, 0, 0);
    for (size_t i = 0; i < text.size(); ++i) {
        const int g = text[i] == '-' ? 10 : text[i] - '0';
        const int cx = bx + scale + static_cast<int>(i) * char_w, cy = by + scale;
        for (int row = 0; row < 5; ++row)
            for (int col = 0; col < 3; ++col)
                if (kGlyphs[g][row] & (4 >> col))
                    fill_rect(sheet, sheet_w, sheet_h, cx + col * scale, cy + row * scale, scale, scale, 255, 255, 255);
    }
}

}  // namespace

Expected<void> write_contact_sheet(const std::vector<std::pair<int, fs::path>>& frames, const fs::path& out_png,
                                   const ContactSheetOptions& options) {
    const SourceLoc loc{out_png.string()};
    const int thumb_width = options.thumb_width;
    int columns = options.columns;
    if (frames.empty()) return fail(loc, "contact sheet needs at least one frame");
    if (thumb_width < 8 || thumb_width > 4096) return fail(loc, "thumbnail width must be in [8, 4096]");
    if (columns < 1) return fail(loc, "contact sheet needs at least one column");
    columns = std::min<int>(columns, static_cast<int>(frames.size()));

    // One frame in memory at a time: the thumbnail height comes from the first readable frame, the
    // sheet is allocated then, and each frame is drawn and dropped before the next is read.
    const int rows = static_cast<int>((frames.size() + columns - 1) / columns);
    const int64_t sw = static_cast<int64_t>(columns) * (thumb_width + kPad) + kPad;
    std::vector<uint8_t> sheet;
    std::vector<bool> readable(frames.size(), false);
    int th = 0, W = 0, H = 0;
    auto tile_x = [&](size_t i) { return kPad + static_cast<int>(i % columns) * (thumb_width + kPad); };
    auto tile_y = [&](size_t i) { return kPad + static_cast<int>(i / columns) * (th + kPad); };
    for (size_t i = 0; i < frames.size(); ++i) {
        std::optional<Rgb8> img = load_rgb8(frames[i].second, options);
        if (!img) continue;
        if (!th) {
            th = std::max(1, static_cast<int>((static_cast<int64_t>(thumb_width) * img->h + img->w / 2) / img->w));
            th = std::min(th, 4 * thumb_width);
            const int64_t sh = static_cast<int64_t>(rows) * (th + kPad) + kPad;
            if (sw > 32768 || sh > 32768 || sw * sh > (int64_t{1} << 28)) return fail(loc, "contact sheet would be too large");
            W = static_cast<int>(sw);
            H = static_cast<int>(sh);
            sheet.assign(static_cast<size_t>(W) * H * 3, kBackground);
        }
        draw_thumbnail(*img, sheet, W, tile_x(i), tile_y(i), thumb_width, th);
        readable[i] = true;
    }
    if (!th) return fail(loc, "none of the " + std::to_string(frames.size()) + " frames could be read");
    const int scale = std::max(1, thumb_width / 80);
    for (size_t i = 0; i < frames.size(); ++i) {
        if (!readable[i]) fill_rect(sheet, W, H, tile_x(i), tile_y(i), thumb_width, th, 96, 0, 0);
        draw_label(sheet, W, H, tile_x(i), tile_y(i), th, scale, frames[i].first);
    }
    return write_8bit_image(sheet, W, H, 3, out_png);
}

Expected<std::vector<uint8_t>> thumbnail_png(const fs::path& image, int max_width) {
    const SourceLoc loc{image.string()};
    auto src = load_rgb8(image);
    if (!src) return fail(loc, "cannot read image");
    const int tw = std::clamp(max_width, 1, src->w);
    const int th = std::max(1, static_cast<int>((static_cast<int64_t>(tw) * src->h + src->w / 2) / src->w));
    std::vector<uint8_t> px(static_cast<size_t>(tw) * th * 3, 0);
    draw_thumbnail(*src, px, tw, 0, 0, tw, th);
    // OIIO writes PNG to a file: a private temp file, read back and removed.
    std::random_device rd;
    const fs::path tmp = fs::temp_directory_path() / ("md3render-thumb-" + std::to_string(rd()) + std::to_string(rd()) + ".png");
    auto w = write_8bit_image(px, tw, th, 3, tmp);
    if (!w) return fail(w.error());
    std::ifstream in(tmp, std::ios::binary);
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    std::error_code ec;
    fs::remove(tmp, ec);
    if (bytes.empty()) return fail(loc, "thumbnail could not be encoded");
    return bytes;
}

}  // namespace md3r
