// renderer/denoise/frame_denoise.cpp — FrameImage channels ↔ denoiser buffers.
#include "renderer/denoise/frame_denoise.h"

#include <chrono>

namespace md3r {

namespace {

OutputChannel* find_mut(FrameImage& img, const std::string& name) {
    for (auto& c : img.channels)
        if (c.name == name) return &c;
    return nullptr;
}

// Interleaves the three named channels into out (3 floats per pixel).
Expected<void> gather(const FrameImage& img, const std::string& prefix, const char* const comp[3],
                      const std::string& source, std::vector<float>& out) {
    const size_t n = static_cast<size_t>(img.width) * img.height;
    out.assign(n * 3, 0.0f);
    for (int c = 0; c < 3; ++c) {
        const std::string name = prefix + comp[c];
        const OutputChannel* ch = img.find(name);
        if (!ch)
            return fail(SourceLoc{source}, "missing channel '" + name +
                                               "' (the denoiser needs a frame rendered with render.denoise = true "
                                               "or --denoise)");
        if (ch->data.size() != n) return fail(SourceLoc{source}, "channel '" + name + "' has the wrong size");
        for (size_t i = 0; i < n; ++i) out[i * 3 + c] = ch->data[i];
    }
    return {};
}

constexpr const char* kRgb[3] = {"R", "G", "B"};
constexpr const char* kAlbedo[3] = {"albedo.R", "albedo.G", "albedo.B"};
constexpr const char* kNormal[3] = {"N.x", "N.y", "N.z"};

}  // namespace

const std::vector<std::string>& denoise_channels() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> v;
        for (const char* half : {"half0.", "half1."})
            for (const char* const* comp : {kRgb, kAlbedo, kNormal})
                for (int c = 0; c < 3; ++c) v.push_back(std::string(half) + comp[c]);
        v.push_back("Z");
        return v;
    }();
    return names;
}

Expected<DenoiseInput> denoise_input_of(const FrameImage& img, const std::string& source) {
    DenoiseInput in;
    in.width = img.width;
    in.height = img.height;
    const std::string beauty = img.find("noisy.R") ? "noisy." : "";
    if (auto r = gather(img, beauty, kRgb, source, in.beauty); !r) return fail(r.error());
    for (int k = 0; k < 2; ++k) {
        const std::string half = "half" + std::to_string(k) + ".";
        if (auto r = gather(img, half, kRgb, source, in.color[k]); !r) return fail(r.error());
        if (auto r = gather(img, half, kAlbedo, source, in.albedo[k]); !r) return fail(r.error());
        if (auto r = gather(img, half, kNormal, source, in.normal[k]); !r) return fail(r.error());
    }
    const OutputChannel* z = img.find("Z");
    if (!z)
        return fail(SourceLoc{source},
                    "missing channel 'Z' (the denoiser needs a frame rendered with render.denoise = true or --denoise)");
    in.depth = z->data;
    return in;
}

Expected<void> denoise_frame(FrameImage& img, const DenoiseOptions& opt, const std::string& source) {
    const auto t0 = std::chrono::steady_clock::now();
    auto in = denoise_input_of(img, source);
    if (!in) return fail(in.error());
    auto out = denoise(*in, opt, source);
    if (!out) return fail(out.error());
    const size_t n = static_cast<size_t>(img.width) * img.height;
    for (int c = 0; c < 3; ++c) {
        OutputChannel* beauty = find_mut(img, kRgb[c]);
        const std::string noisy_name = std::string("noisy.") + kRgb[c];
        if (!find_mut(img, noisy_name)) {  // first denoise: keep the noisy beauty under noisy.*
            OutputChannel noisy = *beauty;
            noisy.name = noisy_name;
            img.channels.push_back(std::move(noisy));
            beauty = find_mut(img, kRgb[c]);
        }
        for (size_t i = 0; i < n; ++i) beauty->data[i] = out->color[i * 3 + c];
    }
    img.extra["denoiser"] = "cross-filtered first-order regression (docs/decisions/denoiser.md)";
    img.extra["denoise_seconds"] =
        std::to_string(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return {};
}

}  // namespace md3r
