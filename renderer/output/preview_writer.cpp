// renderer/output/preview_writer.cpp — tone handling (exposure, compositing, sRGB) and 8-bit
// PNG/JPEG encoding through OpenImageIO ImageOutput (format chosen by name, not by temp suffix).
#include <OpenImageIO/Imath.h>  // must precede other OIIO headers

#include "renderer/output/preview_writer.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "renderer/output/atomic_file.h"
#include "renderer/output/view_transform.h"

namespace md3r {
namespace {

namespace fs = std::filesystem;

// The backdrop behind pixel (x, y): the colour, or a checkerboard of two greys.
vec3 backdrop_at(const PreviewOptions& opt, size_t x, size_t y) {
    if (!opt.checker) return opt.background;
    const size_t s = static_cast<size_t>(std::max(opt.checker_size, 1));
    return ((x / s + y / s) & 1u) ? vec3(kCheckerLight) : vec3(kCheckerDark);
}

uint8_t quantise(float v) { return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

std::string extension_lower(const fs::path& p) {
    std::string e = p.extension().string();
    for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

}  // namespace

Expected<std::vector<uint8_t>> preview_pixels(const FrameImage& fb, const PreviewOptions& opt, int& channels) {
    const SourceLoc loc{"preview"};
    const size_t npix = static_cast<size_t>(std::max(fb.width, 0)) * static_cast<size_t>(std::max(fb.height, 0));
    if (npix == 0) return fail(loc, "empty frame");
    const OutputChannel* ch[3] = {fb.find(opt.red), fb.find(opt.green), fb.find(opt.blue)};
    for (int i = 0; i < 3; ++i) {
        const std::string& n = i == 0 ? opt.red : i == 1 ? opt.green : opt.blue;
        if (!ch[i]) return fail(loc, "frame has no channel '" + n + "'");
        if (ch[i]->data.size() != npix) return fail(loc, "channel '" + n + "' has the wrong size");
    }
    const OutputChannel* a = opt.alpha.empty() ? nullptr : fb.find(opt.alpha);
    if (a && a->data.size() != npix) return fail(loc, "channel '" + opt.alpha + "' has the wrong size");
    channels = opt.keep_alpha ? 4 : 3;
    const float gain = std::exp2(opt.exposure);
    std::vector<uint8_t> out(npix * static_cast<size_t>(channels));
    for (size_t i = 0; i < npix; ++i) {
        float alpha = a ? a->data[i] : 1.0f;
        alpha = std::isfinite(alpha) ? std::clamp(alpha, 0.0f, 1.0f) : 1.0f;
        uint8_t* o = out.data() + i * channels;
        const vec3 bg = opt.keep_alpha ? vec3(0.0f) : backdrop_at(opt, i % fb.width, i / fb.width);
        for (int c = 0; c < 3; ++c) {
            float v = ch[c]->data[i] * gain;  // premultiplied
            if (opt.keep_alpha) v = alpha > 0.0f ? v / alpha : 0.0f;
            else v += bg[c] * (1.0f - alpha);
            o[c] = quantise(view_encode(v, opt.view));
        }
        if (opt.keep_alpha) o[3] = quantise(alpha);
    }
    return out;
}

Expected<void> write_8bit_image(const std::vector<uint8_t>& pixels, int width, int height, int channels,
                                const fs::path& path, int jpeg_quality) {
    const SourceLoc loc{path.string()};
    const std::string ext = extension_lower(path);
    const char* format = ext == ".png" ? "png" : (ext == ".jpg" || ext == ".jpeg") ? "jpeg" : nullptr;
    if (!format) return fail(loc, "preview must be .png or .jpg, not '" + ext + "'");
    if (width <= 0 || height <= 0 || (channels != 1 && channels != 3 && channels != 4) ||
        pixels.size() != static_cast<size_t>(width) * height * channels)
        return fail(loc, "invalid 8-bit image buffer");
    std::vector<uint8_t> rgb;
    const std::vector<uint8_t>* src = &pixels;
    if (channels == 4 && std::string(format) == "jpeg") {  // JPEG has no alpha: drop it
        rgb.resize(static_cast<size_t>(width) * height * 3);
        for (size_t i = 0, n = static_cast<size_t>(width) * height; i < n; ++i)
            for (int c = 0; c < 3; ++c) rgb[3 * i + c] = pixels[4 * i + c];
        src = &rgb;
        channels = 3;
    }
    return write_file_atomic(path, [&](const fs::path& tmp) -> Expected<void> {
        auto out = OIIO::ImageOutput::create(format);
        if (!out) {
            std::string e = OIIO::geterror();
            return fail(loc, std::string("no OpenImageIO writer for ") + format + ": " + e);
        }
        OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
        if (channels == 4) spec.alpha_channel = 3;
        spec.attribute("oiio:ColorSpace", "sRGB");
        spec.attribute("oiio:UnassociatedAlpha", 1);  // our RGBA is straight already: do not un-premultiply
        if (std::string(format) == "jpeg")
            spec.attribute("Compression", "jpeg:" + std::to_string(std::clamp(jpeg_quality, 1, 100)));
        bool ok = out->open(tmp.string(), spec) && out->write_image(OIIO::TypeDesc::UINT8, src->data());
        ok = out->close() && ok;
        if (!ok) {
            std::string e = out->geterror();
            return fail(loc, "cannot write preview: " + e);
        }
        return {};
    });
}

Expected<void> write_preview(const FrameImage& fb, const fs::path& path, const PreviewOptions& options) {
    PreviewOptions opt = options;
    const std::string ext = extension_lower(path);
    if (ext != ".png") opt.keep_alpha = false;
    int channels = 0;
    auto px = preview_pixels(fb, opt, channels);
    if (!px) {
        Error e = px.error();
        e.where = SourceLoc{path.string()};
        return fail(std::move(e));
    }
    return write_8bit_image(*px, fb.width, fb.height, channels, path, opt.jpeg_quality);
}

}  // namespace md3r
