// loaders/image/image_reader.cpp — OpenImageIO-backed decoding to linear straight-alpha RGBA.
//
// Every read goes through an ImageInput created for the format named by the extension, with an
// in-memory IOProxy (decode_image) or the file itself (read_image_file). The header is checked
// against the size limits before any pixel buffer is allocated; all OIIO errors are collected
// with geterror() and returned as md3r::Error, never printed.
#include <OpenImageIO/Imath.h>  // must precede other OIIO headers (Imath forward-declaration gotcha)

#include "loaders/image/image_reader.h"

#include "loaders/image/encoded_size.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace md3r {
namespace {

std::string lower_extension(std::string_view name) {
    const size_t dot = name.find_last_of('.');
    const size_t slash = name.find_last_of("/\\");
    if (dot == std::string_view::npos || (slash != std::string_view::npos && slash > dot)) return {};
    std::string ext(name.substr(dot + 1));
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

// OIIO format name for an extension, or empty when unsupported.
const char* oiio_format(const std::string& ext) {
    if (ext == "tga") return "targa";
    if (ext == "jpg" || ext == "jpeg") return "jpeg";
    if (ext == "png") return "png";
    if (ext == "hdr") return "hdr";
    if (ext == "exr") return "openexr";
    return nullptr;
}

// Collapse OIIO's (possibly multi-line) error text into one line.
std::string one_line(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s.empty() ? std::string("unknown decoder error") : s;
}

// `tga` is the parsed header when ext is "tga" (invalid otherwise).
Expected<ImageRGBA> decode_with(OIIO::ImageInput& in, const std::string& name, const std::string& ext,
                                std::span<const std::byte> bytes, const TgaHeader& tga, const ImageLoadOptions& opt) {
    const SourceLoc loc{name};
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // straight alpha: OIIO would premultiply (and lose alpha-0 colour)
    OIIO::ImageSpec spec;
    if (!in.open(name, spec, config)) {
        std::string err = in.geterror();
        (void)OIIO::geterror();
        return fail(loc, "cannot decode " + ext + " image: " + one_line(std::move(err)));
    }
    struct Closer {
        OIIO::ImageInput& in;
        ~Closer() {
            in.close();
            (void)in.geterror();
        }
    } closer{in};

    const int w = spec.width, h = spec.height;
    if (w <= 0 || h <= 0 || spec.depth > 1 || spec.nchannels <= 0)
        return fail(loc, "image has invalid dimensions " + std::to_string(w) + "x" + std::to_string(h) + "x" +
                             std::to_string(spec.depth) + " with " + std::to_string(spec.nchannels) + " channels");
    const std::string dims = std::to_string(w) + "x" + std::to_string(h);
    if (w > opt.max_dimension || h > opt.max_dimension)
        return fail(loc, "image " + dims + " exceeds the " + std::to_string(opt.max_dimension) + "-pixel limit");
    const uint64_t npix = static_cast<uint64_t>(w) * static_cast<uint64_t>(h);
    if (npix > opt.max_pixels)
        return fail(loc, "image " + dims + " has " + std::to_string(npix) + " pixels, more than the limit of " +
                             std::to_string(opt.max_pixels));
    if (spec.deep) return fail(loc, "deep images are not supported");
    // A header may declare far more pixels than the file can hold (truncated or hostile): refuse
    // before allocating, so memory stays proportional to the file size.
    const PixelBudget budget = encoded_pixel_budget(ext, bytes, static_cast<uint64_t>(w), static_cast<uint64_t>(h));
    if (npix > budget.max_pixels)
        return fail(loc, "truncated or corrupt " + ext + ": header declares " + dims + " (" + std::to_string(npix) +
                             " pixels) but a " + std::to_string(bytes.size()) + "-byte file holds at most " +
                             std::to_string(budget.max_pixels) + " (" + budget.why + ")");

    const int nch = std::min(spec.nchannels, 4);
    std::vector<float> src(static_cast<size_t>(npix) * nch);
    // 8-bit scanline files (every skin) are read in their own format and widened here: read_image
    // would go through a scratch buffer of up to 64 MB that OIIO allocates per call.
    const bool native8 = spec.format == OIIO::TypeDesc::UINT8 && spec.channelformats.empty() &&
                         nch == spec.nchannels && spec.tile_width == 0;
    bool read_ok = false;
    if (native8) {
        std::vector<unsigned char> raw(src.size());
        read_ok = in.read_native_scanlines(0, 0, spec.y, spec.y + h, spec.z, raw.data());
        if (read_ok)
            for (size_t i = 0; i < raw.size(); ++i) src[i] = static_cast<float>(raw[i]) / 255.0f;
    } else {
        read_ok = in.read_image(0, 0, 0, nch, OIIO::TypeDesc::FLOAT, src.data());
    }
    if (!read_ok) {
        std::string err = in.geterror();
        return fail(loc, "cannot decode " + ext + " pixels (" + dims + "): " + one_line(std::move(err)));
    }
    // Some decoders (libjpeg on truncated data) succeed with a warning in the error queue.
    if (in.has_error()) {
        std::string err = in.geterror();
        return fail(loc, "corrupt " + ext + " data (" + dims + "): " + one_line(std::move(err)));
    }

    const OIIO::TypeDesc::BASETYPE bt = static_cast<OIIO::TypeDesc::BASETYPE>(spec.format.basetype);
    const bool float_file = bt == OIIO::TypeDesc::HALF || bt == OIIO::TypeDesc::FLOAT ||
                            bt == OIIO::TypeDesc::DOUBLE || ext == "hdr" || ext == "exr";
    // Alpha channel position: OIIO reports it. Integer files with 2 or 4 channels are grey+alpha /
    // RGBA even when undeclared; a float file's 4th channel may be data (Z), so trust OIIO there.
    int alpha = spec.alpha_channel;
    if (alpha >= nch) alpha = -1;
    if (alpha < 0 && !float_file && (nch == 2 || nch == 4)) alpha = nch - 1;
    const bool convert = opt.srgb_to_linear && !float_file;
    const int colour_channels = (alpha >= 0) ? nch - 1 : nch;

    // 256-entry table for 8-bit sources keeps sRGB decoding exact and fast.
    float lut[256];
    const bool use_lut = convert && spec.format.basetype == OIIO::TypeDesc::UINT8;
    if (use_lut)
        for (int i = 0; i < 256; ++i) lut[i] = srgb_to_linear(static_cast<float>(i) / 255.0f);
    size_t nonfinite = 0;
    auto decode = [&](float v) {
        if (!std::isfinite(v)) {
            v = 0.0f;
            ++nonfinite;
        }
        if (!convert) return v;
        if (use_lut) {
            const int q = static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
            return lut[q];
        }
        return srgb_to_linear(v);
    };

    ImageRGBA img;
    img.width = w;
    img.height = h;
    img.name = name;
    img.pixels.resize(static_cast<size_t>(npix) * 4);
    const bool flip = tga.valid && tga.top_down;  // engine: every TGA is bottom-up
    for (int y = 0; y < h; ++y) {
        const int sy = flip ? h - 1 - y : y;
        for (int x = 0; x < w; ++x) {
            const float* s = src.data() + (static_cast<size_t>(sy) * w + x) * nch;
            float* d = img.at(x, y);
            float rgb[3];
            if (colour_channels >= 3) {
                for (int c = 0; c < 3; ++c) rgb[c] = decode(s[c]);
            } else {
                rgb[0] = rgb[1] = rgb[2] = decode(s[0]);
            }
            d[0] = rgb[0];
            d[1] = rgb[1];
            d[2] = rgb[2];
            float a = alpha >= 0 ? s[alpha] : 1.0f;
            nonfinite += !std::isfinite(a);
            d[3] = std::isfinite(a) ? std::clamp(a, 0.0f, 1.0f) : 1.0f;
        }
    }
    img.nonfinite_values = nonfinite;
    return img;
}

Expected<ImageRGBA> decode_impl(std::span<const std::byte> bytes, const std::string& name, const ImageLoadOptions& opt,
                                OIIO::Filesystem::IOProxy* proxy) {
    const std::string ext = lower_extension(name);
    const char* fmt = oiio_format(ext);
    if (!fmt) return fail(SourceLoc{name}, "unsupported image type '" + ext + "' (expected tga, jpg, png, hdr or exr)");
    auto in = OIIO::ImageInput::create(fmt);
    if (!in) {
        std::string err = OIIO::geterror();
        return fail(SourceLoc{name}, std::string("no OpenImageIO reader for ") + fmt + ": " + one_line(err));
    }
    if (proxy && (!in->supports("ioproxy") || !in->set_ioproxy(proxy))) {
        (void)in->geterror();
        return fail(SourceLoc{name}, std::string("the OpenImageIO ") + fmt + " reader cannot read from memory");
    }
    // Colour-mapped TGAs (types 1 and 9): the engine refuses them, and OIIO 2.4's decoder reads
    // outside its palette on a hostile map (found by fuzz_image): refuse before OIIO sees them.
    const TgaHeader tga = ext == "tga" ? parse_tga_header(bytes) : TgaHeader{};
    if (tga.valid && (tga.image_type == 1 || tga.image_type == 9))
        return fail(SourceLoc{name}, "colour-mapped TGA (type " + std::to_string(tga.image_type) +
                                         ") is not supported (the engine reads types 2, 3, 10 and 11)");
    if (ext == "png")
        if (std::string why = png_chunk_overrun(bytes); !why.empty())
            return fail(SourceLoc{name}, "truncated or corrupt png: " + why);
    auto r = decode_with(*in, name, ext, bytes, tga, opt);
    (void)in->geterror();
    (void)OIIO::geterror();
    return r;
}

}  // namespace

float srgb_to_linear(float v) {
    if (v <= 0.04045f) return v / 12.92f;
    return std::pow((v + 0.055f) / 1.055f, 2.4f);
}

float linear_to_srgb(float v) {
    if (v <= 0.0031308f) return v * 12.92f;
    return 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

Expected<ImageRGBA> decode_image(std::span<const std::byte> bytes, std::string_view name,
                                 const ImageLoadOptions& options) {
    const std::string n(name);
    if (bytes.empty()) return fail(SourceLoc{n}, "empty image file");
    OIIO::Filesystem::IOMemReader mem(bytes.data(), bytes.size());
    return decode_impl(bytes, n, options, &mem);
}

Expected<ImageRGBA> read_image_file(const std::filesystem::path& path, const ImageLoadOptions& options) {
    // Read the bytes ourselves: one code path, and no OIIO access to stray files.
    const std::string n = path.string();
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) return fail(SourceLoc{n}, "cannot open image: " + ec.message());
    // A compressed file cannot exceed ~16 bytes per allowed pixel by much; refuse absurd sizes.
    const uint64_t cap = options.max_pixels * 16 + (1u << 20);
    if (size > cap) return fail(SourceLoc{n}, "image file is " + std::to_string(size) + " bytes, too large");
    std::vector<std::byte> bytes(static_cast<size_t>(size));
    std::ifstream f(path, std::ios::binary);
    if (!f || !f.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size())))
        return fail(SourceLoc{n}, "cannot read image file");
    return decode_image(bytes, n, options);
}

ImageRGBA engine_default_image() {
    constexpr int kSize = 16;
    ImageRGBA img;
    img.width = img.height = kSize;
    img.name = "*default";
    img.pixels.resize(4 * kSize * kSize);
    const float grey = srgb_to_linear(32.0f / 255.0f);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const bool border = x == 0 || y == 0 || x == kSize - 1 || y == kSize - 1;
            float* p = img.at(x, y);
            p[0] = p[1] = p[2] = border ? 1.0f : grey;
            p[3] = 1.0f;
        }
    return img;
}

}  // namespace md3r
