// renderer/denoise/frame_denoise.cpp — FrameImage channels ↔ denoiser buffers.
#include "renderer/denoise/frame_denoise.h"

#include <algorithm>
#include <chrono>
#include <utility>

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

namespace {

using Clock = std::chrono::steady_clock;

// R,G,B := the denoised colour, the noisy beauty kept under noisy.R/G/B; the metadata.
void store_denoised(FrameImage& img, const DenoiseOutput& out, const std::string& method, Clock::time_point t0) {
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
        for (size_t i = 0; i < n; ++i) beauty->data[i] = out.color[i * 3 + c];
    }
    img.extra["denoiser"] = method;
    img.extra["denoise_seconds"] = std::to_string(std::chrono::duration<double>(Clock::now() - t0).count());
}

constexpr const char* kMethod = "cross-filtered first-order regression (docs/decisions/denoiser.md)";

}  // namespace

Expected<void> denoise_frame(FrameImage& img, const DenoiseOptions& opt, const std::string& source) {
    const auto t0 = Clock::now();
    auto in = denoise_input_of(img, source);
    if (!in) return fail(in.error());
    auto out = denoise(*in, opt, source);
    if (!out) return fail(out.error());
    store_denoised(img, *out, std::string(kMethod) + ", " + std::to_string(std::max(1, opt.scales)) + " scale(s)", t0);
    return {};
}

const std::vector<std::string>& motion_channels() {
    static const std::vector<std::string> names = {"forward.u", "forward.v", "backward.u", "backward.v"};
    return names;
}

Expected<std::vector<float>> reprojection_offsets(const FrameImage& img, int step, const std::string& source) {
    const std::string layer = step > 0 ? "forward." : "backward.";
    const size_t n = static_cast<size_t>(img.width) * img.height;
    const OutputChannel* u = img.find(layer + "u");
    const OutputChannel* v = img.find(layer + "v");
    for (const auto& [ch, name] : {std::pair{u, layer + "u"}, std::pair{v, layer + "v"}}) {
        if (!ch)
            return fail(SourceLoc{source}, "missing channel '" + name +
                                               "' (temporal denoising needs the motion channels: render with --denoise)");
        if (ch->data.size() != n) return fail(SourceLoc{source}, "channel '" + name + "' has the wrong size");
    }
    const float s = static_cast<float>(step > 0 ? step : -step);
    std::vector<float> off(2 * n);
    for (size_t i = 0; i < n; ++i) {
        off[2 * i] = s * u->data[i];
        off[2 * i + 1] = -s * v->data[i];  // +v up, image y down
    }
    return off;
}

Expected<void> denoise_frame_temporal(FrameImage& img, const PreparedDenoiseFrame& current,
                                      const std::vector<TemporalNeighbour>& neighbours, const DenoiseOptions& opt,
                                      const std::string& source) {
    const auto t0 = Clock::now();
    auto out = denoise_temporal(current, neighbours, opt, source);
    if (!out) return fail(out.error());
    store_denoised(img, *out,
                   std::string(kMethod) + ", temporal with " + std::to_string(neighbours.size()) + " neighbour frame(s)",
                   t0);
    return {};
}

}  // namespace md3r
