// renderer/output/exr_writer.cpp — OpenEXR encoding/decoding of FrameImage. The only file in the
// project that includes OpenEXR headers; every OpenEXR exception is caught here.
#include "renderer/output/exr_writer.h"

#include <algorithm>

#include <Imath/ImathBox.h>
#include <Imath/ImathMatrix.h>
#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfChromaticities.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>
#include <OpenEXR/IexErrnoExc.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <exception>
#include <mutex>
#include <set>
#include <thread>

#include "renderer/output/atomic_file.h"

namespace md3r {
namespace {

namespace fs = std::filesystem;

constexpr char kPrefix[] = "render:";

Imath::M44f to_imath(const mat4& m) {
    // glm is column-major with column vectors; Imath uses row vectors with x[row][col]. The same
    // transform therefore has identical element order: x[i][j] = m[i][j].
    Imath::M44f r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.x[i][j] = m[i][j];
    return r;
}

mat4 from_imath(const Imath::M44f& x) {
    mat4 m(1.0f);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) m[i][j] = x.x[i][j];
    return m;
}

Imf::Rational fps_rational(double fps) {
    if (!(fps > 0.0) || !std::isfinite(fps)) return Imf::Rational(24, 1);
    const double whole = std::round(fps);
    if (std::abs(fps - whole) < 1e-9) return Imf::Rational(static_cast<int>(whole), 1);
    // NTSC-style rates (23.976, 29.97, 59.94): n*1000/1001.
    const double ntsc = std::round(fps * 1.001);
    if (std::abs(fps - ntsc * 1000.0 / 1001.0) < 1e-6) return Imf::Rational(static_cast<int>(ntsc * 1000), 1001);
    return Imf::Rational(fps);
}

Imf::Compression to_imf(ExrOptions::Compression c) {
    switch (c) {
        case ExrOptions::Compression::None: return Imf::NO_COMPRESSION;
        case ExrOptions::Compression::Zip: return Imf::ZIP_COMPRESSION;
        case ExrOptions::Compression::Zips: return Imf::ZIPS_COMPRESSION;
        case ExrOptions::Compression::Piz: return Imf::PIZ_COMPRESSION;
    }
    return Imf::ZIP_COMPRESSION;
}

void ensure_thread_count(int requested) {
    static std::mutex mu;
    int n = requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    n = std::min(n, 64);
    std::lock_guard<std::mutex> lock(mu);
    if (Imf::globalThreadCount() != n) Imf::setGlobalThreadCount(n);
}

half to_half(float v) {
    if (std::isnan(v)) return half(0.0f);
    return half(std::clamp(v, -65504.0f, 65504.0f));
}

}  // namespace

Expected<void> write_exr(const FrameImage& fb, const fs::path& path, const ExrOptions& options) {
    const SourceLoc loc{path.string()};
    if (fb.width <= 0 || fb.height <= 0)
        return fail(loc, "cannot write an EXR of size " + std::to_string(fb.width) + "x" + std::to_string(fb.height));
    if (fb.channels.empty()) return fail(loc, "cannot write an EXR without channels");
    const size_t npix = static_cast<size_t>(fb.width) * static_cast<size_t>(fb.height);
    std::set<std::string> names;
    for (const auto& c : fb.channels) {
        if (c.name.empty()) return fail(loc, "EXR channel with an empty name");
        if (!names.insert(c.name).second) return fail(loc, "duplicate EXR channel '" + c.name + "'");
        if (c.data.size() != npix)
            return fail(loc, "channel '" + c.name + "' has " + std::to_string(c.data.size()) + " values, expected " +
                                 std::to_string(npix));
    }
    ensure_thread_count(options.threads);

    return write_file_atomic(path, [&](const fs::path& tmp) -> Expected<void> {
        try {
            Imf::Header header(fb.width, fb.height);
            header.compression() = to_imf(options.compression);
            header.zipCompressionLevel() = std::clamp(options.zip_level, 1, 9);
            header.lineOrder() = Imf::INCREASING_Y;
            Imf::addWorldToCamera(header, to_imath(fb.world_to_camera));
            Imf::addWorldToNDC(header, to_imath(fb.world_to_ndc));
            Imf::addFramesPerSecond(header, fps_rational(fb.frames_per_second));
            header.insert(std::string(kPrefix) + "frame", Imf::IntAttribute(fb.frame));
            header.insert(std::string(kPrefix) + "spp", Imf::IntAttribute(fb.spp));
            header.insert(std::string(kPrefix) + "seconds", Imf::FloatAttribute(static_cast<float>(fb.render_seconds)));
            for (const auto& [key, value] : fb.extra) {
                if (key.empty()) continue;
                header.insert(std::string(kPrefix) + key, Imf::StringAttribute(value));
            }
            for (const auto& [key, value] : fb.extra_floats)
                if (!key.empty()) header.insert(std::string(kPrefix) + key, Imf::FloatAttribute(value));
            // Linear Rec.709 / sRGB primaries with a D65 white point (OpenEXR's default values).
            Imf::addChromaticities(header, Imf::Chromaticities());
            for (const auto& [name, value] : fb.attributes)
                if (!name.empty() && header.find(name) == header.end()) header.insert(name, Imf::StringAttribute(value));

            Imf::FrameBuffer frame;
            std::vector<std::vector<half>> halves;
            halves.reserve(fb.channels.size());
            for (const auto& c : fb.channels) {
                if (c.half) {
                    header.channels().insert(c.name, Imf::Channel(Imf::HALF));
                    auto& h = halves.emplace_back(npix);
                    for (size_t i = 0; i < npix; ++i) h[i] = to_half(c.data[i]);
                    frame.insert(c.name, Imf::Slice(Imf::HALF, reinterpret_cast<char*>(h.data()), sizeof(half),
                                                    sizeof(half) * static_cast<size_t>(fb.width)));
                } else {
                    header.channels().insert(c.name, Imf::Channel(Imf::FLOAT));
                    frame.insert(c.name,
                                 Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(c.data.data())),
                                            sizeof(float), sizeof(float) * static_cast<size_t>(fb.width)));
                }
            }
            Imf::OutputFile out(tmp.c_str(), header);
            out.setFrameBuffer(frame);
            out.writePixels(fb.height);
        } catch (const Iex::EnospcExc& e) {  // disk full / over quota: worth retrying
            return fail(Error::os(loc, std::string("OpenEXR write failed: ") + e.what(), ENOSPC));
        } catch (const Iex::EdquotExc& e) {
            return fail(Error::os(loc, std::string("OpenEXR write failed: ") + e.what(), EDQUOT));
        } catch (const std::exception& e) {
            return fail(loc, std::string("OpenEXR write failed: ") + e.what());
        }
        return {};
    });
}

Expected<FrameImage> read_exr(const fs::path& path, const ExrReadOptions& options) {
    const SourceLoc loc{path.string()};
    try {
        Imf::InputFile in(path.c_str());
        const Imf::Header& h = in.header();
        const Imath::Box2i dw = h.dataWindow();
        const int64_t w = static_cast<int64_t>(dw.max.x) - dw.min.x + 1;
        const int64_t hh = static_cast<int64_t>(dw.max.y) - dw.min.y + 1;
        if (w <= 0 || hh <= 0 || w > 65536 || hh > 65536)
            return fail(loc, "EXR data window " + std::to_string(w) + "x" + std::to_string(hh) + " not supported");
        auto wanted = [&](const char* name) {
            return options.channels.empty() ||
                   std::find(options.channels.begin(), options.channels.end(), name) != options.channels.end();
        };
        size_t nch = 0;
        for (auto it = h.channels().begin(); it != h.channels().end(); ++it) nch += wanted(it.name()) ? 1 : 0;
        if (static_cast<uint64_t>(w) * hh * nch > options.max_samples) return fail(loc, "EXR too large to read");

        FrameImage fb;
        fb.width = static_cast<int>(w);
        fb.height = static_cast<int>(hh);
        Imf::FrameBuffer frame;
        fb.channels.reserve(nch);
        for (auto it = h.channels().begin(); it != h.channels().end(); ++it) {
            if (!wanted(it.name())) continue;
            if (it.channel().xSampling != 1 || it.channel().ySampling != 1)
                return fail(loc, std::string("subsampled channel '") + it.name() + "' not supported");
            OutputChannel c;
            c.name = it.name();
            c.half = it.channel().type == Imf::HALF;
            c.data.assign(static_cast<size_t>(w * hh), 0.0f);
            fb.channels.push_back(std::move(c));
            frame.insert(fb.channels.back().name,
                         Imf::Slice::Make(Imf::FLOAT, fb.channels.back().data.data(), dw, sizeof(float),
                                          sizeof(float) * static_cast<size_t>(w)));
        }
        in.setFrameBuffer(frame);
        in.readPixels(dw.min.y, dw.max.y);

        if (Imf::hasWorldToCamera(h)) fb.world_to_camera = from_imath(Imf::worldToCamera(h));
        if (Imf::hasWorldToNDC(h)) fb.world_to_ndc = from_imath(Imf::worldToNDC(h));
        if (Imf::hasFramesPerSecond(h)) {
            const Imf::Rational r = Imf::framesPerSecond(h);
            if (r.d != 0) fb.frames_per_second = static_cast<double>(r);
        }
        for (auto it = h.begin(); it != h.end(); ++it) {
            const std::string name = it.name();
            if (name.rfind(kPrefix, 0) != 0) {
                if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute())) fb.attributes[name] = s->value();
                continue;
            }
            const std::string key = name.substr(sizeof(kPrefix) - 1);
            const Imf::Attribute& a = it.attribute();
            if (const auto* i = dynamic_cast<const Imf::IntAttribute*>(&a)) {
                if (key == "frame") fb.frame = i->value();
                else if (key == "spp") fb.spp = i->value();
                else fb.extra[key] = std::to_string(i->value());
            } else if (const auto* f = dynamic_cast<const Imf::FloatAttribute*>(&a)) {
                if (key == "seconds") fb.render_seconds = f->value();
                else fb.extra_floats[key] = f->value();
            } else if (const auto* d = dynamic_cast<const Imf::DoubleAttribute*>(&a)) {
                if (key == "seconds") fb.render_seconds = d->value();
                else fb.extra[key] = std::to_string(d->value());
            } else if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&a)) {
                fb.extra[key] = s->value();
            }
        }
        return fb;
    } catch (const std::exception& e) {
        return fail(loc, std::string("cannot read EXR: ") + e.what());
    }
}

}  // namespace md3r
