// tests/bench/bench_denoise.cpp — the denoiser's measurements (docs/decisions/denoiser.md,
// docs/performance.md): re-denoises frames rendered with --denoise under the given options and
// prints, per frame, RMSE against a reference of the noisy beauty (noisy.R/G/B) and of the
// denoised one over the whole image, the characters (0 < id.object <= 1000) and the rest, the denoiser's
// wall and CPU seconds; with several frames also the frame-to-frame flicker (RMS of consecutive
// differences) of both over the non-character pixels. Further lines split the character and the
// rest into edges (partial reference coverage A, or a 4-neighbour on the other side of the
// character mask: silhouettes, the horizon) and interior, and give the noise the two halves
// predict for the noisy beauty (|half0 - half1| / 2) per region. With --temporal the frames are a
// sequence and each is denoised with its previous and next ones in the list (reprojected with their
// forward/backward channels; zero motion when a frame has none, as a static shot rendered before
// the frames kept them); the wall/CPU seconds are then the temporal denoise alone (its frame's
// preparation, done once per frame, is printed on its own line); --zero-motion ignores the motion
// channels (the neighbours deliberately mis-registered on a moving shot). --dump PREFIX writes per
// frame a float dump of reference, noisy, denoised, albedos and features for offline analysis.
//   bench_denoise REF.exr FRAME.exr... [--temporal] [--temporal-radius T] [--zero-motion] [--radius R] [--patch F] [--k K] [--albedo-feature]
//                 [--position] [--second-pass] [--second-k K] [--no-regression] [--no-demod]
//                 [--no-feature-weights] [--no-blend] [--no-demod-raw] [--albedo-eps E] [--interior-eps E]
//                 [--dump PREFIX] [--by-spp] [--scales S] [--no-raw-fit-at-background] [--threads N] ...
// --by-spp (adaptive frames) bins each region's error by the spp AOV (bench_denoise_spp.h).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <utility>
#include <vector>

#include "renderer/denoise/frame_denoise.h"
#include "tests/bench/bench_denoise_spp.h"
#include "renderer/denoise/kernels.h"
#include "renderer/output/exr_writer.h"

using namespace md3r;

namespace {

struct Region {
    double sum = 0.0;
    size_t n = 0;
    double rms() const { return n ? std::sqrt(sum / static_cast<double>(n)) : 0.0; }
};

// Squared RGB differences of a's prefix channels and b's beauty, split by the character mask (and,
// with edge, the character's silhouette in out[3], its interior in out[4], the rest's edge pixels
// in out[5] and the rest's interior in out[6]).
void compare(const FrameImage& a, const std::string& pa, const FrameImage& b, const std::string& pb,
             const std::vector<bool>& character, Region out[], const std::vector<bool>* edge = nullptr) {
    for (const char* c : {"R", "G", "B"}) {
        const OutputChannel* x = a.find(pa + c);
        const OutputChannel* y = b.find(pb + c);
        if (!x || !y) {
            std::fprintf(stderr, "missing channel %s%s or %s%s\n", pa.c_str(), c, pb.c_str(), c);
            std::exit(2);
        }
        for (size_t i = 0; i < x->data.size(); ++i) {
            const double d = static_cast<double>(x->data[i]) - y->data[i];
            out[0].sum += d * d, ++out[0].n;
            Region& r = character[i] ? out[1] : out[2];
            r.sum += d * d, ++r.n;
            if (edge) {
                Region& e = out[(character[i] ? 3 : 5) + ((*edge)[i] ? 0 : 1)];
                e.sum += d * d, ++e.n;
            }
        }
    }
}

FrameImage load(const std::string& path) {
    auto img = read_exr(path);
    if (!img) {
        std::fprintf(stderr, "%s\n", img.error().str().c_str());
        std::exit(2);
    }
    return std::move(*img);
}

// Characters: 0 < id.object <= 1000 (the static scene, ground and props, lies above).
std::vector<bool> character_mask(const FrameImage& ref) {
    const OutputChannel* part = ref.find("id.object");
    std::vector<bool> character(static_cast<size_t>(ref.width) * ref.height, false);
    for (size_t i = 0; part && i < character.size(); ++i)
        character[i] = part->data[i] > 0.5f && part->data[i] < 1000.5f;
    return character;
}

// Edges: partial reference coverage (silhouettes against the sky, the horizon) or a 4-neighbour on
// the other side of the character mask.
std::vector<bool> edge_mask(const FrameImage& ref, const std::vector<bool>& character) {
    const OutputChannel* cov = ref.find("A");
    std::vector<bool> edge(character.size(), false);
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x) {
            const size_t i = static_cast<size_t>(y) * ref.width + x;
            bool e = cov && cov->data[i] > 0.002f && cov->data[i] < 0.998f;
            for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                const int qx = x + dx, qy = y + dy;
                if (qx >= 0 && qy >= 0 && qx < ref.width && qy < ref.height &&
                    character[static_cast<size_t>(qy) * ref.width + qx] != character[i])
                    e = true;
            }
            edge[i] = e;
        }
    return edge;
}

// One frame's lines: the regions of compare() for the noisy and the denoised beauty, and the noise
// the halves predict ((half0 - half1) / 2, so halves[] holds the halves' differences).
void print_frame(const std::string& name, const Region raw[7], const Region den[7], const Region halves[7],
                 double wall, double cpu) {
    auto ratio = [&](int r) { return raw[r].rms() / den[r].rms(); };
    std::printf("%s  %.5f %.5f %.5f  %.5f %.5f %.5f  %.2f %.2f %.2f  %.3f %.3f\n", name.c_str(), raw[0].rms(),
                raw[1].rms(), raw[2].rms(), den[0].rms(), den[1].rms(), den[2].rms(), ratio(0), ratio(1), ratio(2),
                wall, cpu);
    std::printf("  character silhouette (%zu px) raw %.5f denoised %.5f (%.2fx); interior (%zu px) raw %.5f "
                "denoised %.5f (%.2fx)\n",
                raw[3].n / 3, raw[3].rms(), den[3].rms(), ratio(3), raw[4].n / 3, raw[4].rms(), den[4].rms(), ratio(4));
    std::printf("  rest: edges (%zu px) raw %.5f denoised %.5f (%.2fx); interior (%zu px) raw %.5f denoised %.5f "
                "(%.2fx)\n",
                raw[5].n / 3, raw[5].rms(), den[5].rms(), ratio(5), raw[6].n / 3, raw[6].rms(), den[6].rms(), ratio(6));
    std::printf("  noise the halves predict (|half0 - half1| / 2): all %.5f character %.5f rest %.5f silhouette %.5f "
                "character interior %.5f\n",
                halves[0].rms() / 2, halves[1].rms() / 2, halves[2].rms() / 2, halves[3].rms() / 2,
                halves[4].rms() / 2);
}

// --dump PREFIX: per frame, PREFIX<f>.bin with, per pixel, 24 floats: ref RGB, noisy RGB, denoised
// RGB, ref albedo RGB, the frame's albedo halves' mean RGB, Z, the frame's normal halves' mean xyz,
// character, edge, the prefiltered albedo RGB (for offline analysis of where the error is).
void dump_frame(const std::string& path, const FrameImage& ref, const FrameImage& img, const std::vector<bool>& character,
                const std::vector<bool>& edge) {
    const size_t n = static_cast<size_t>(ref.width) * ref.height;
    std::vector<float> out(n * 24, 0.0f);
    auto put = [&](int slot, const FrameImage& im, const std::string& name) {
        const OutputChannel* c = im.find(name);
        for (size_t i = 0; c && i < n; ++i) out[i * 24 + slot] = c->data[i];
    };
    auto put_mean = [&](int slot, const std::string& a, const std::string& b) {
        const OutputChannel *x = img.find(a), *y = img.find(b);
        for (size_t i = 0; x && y && i < n; ++i) out[i * 24 + slot] = 0.5f * (x->data[i] + y->data[i]);
    };
    const char* rgb[] = {"R", "G", "B"};
    for (int c = 0; c < 3; ++c) {
        put(c, ref, rgb[c]);
        put(3 + c, img, std::string("noisy.") + rgb[c]);
        put(6 + c, img, rgb[c]);
        put(9 + c, ref, std::string("albedo.") + rgb[c]);
        put_mean(12 + c, std::string("half0.albedo.") + rgb[c], std::string("half1.albedo.") + rgb[c]);
        put_mean(16 + c, std::string("half0.N.") + "xyz"[c], std::string("half1.N.") + "xyz"[c]);
    }
    put(15, img, "Z");
    {  // the prefiltered albedo, as prefiltered_features computes it (denoise.cpp)
        using namespace denoise_detail;
        Plane a(ref.width, ref.height, 3), b(ref.width, ref.height, 3);
        for (int c = 0; c < 3; ++c) {
            const OutputChannel *x = img.find(std::string("half0.albedo.") + rgb[c]),
                                *y = img.find(std::string("half1.albedo.") + rgb[c]);
            for (size_t i = 0; x && y && i < n; ++i) a.v[i * 3 + c] = x->data[i], b.v[i * 3 + c] = y->data[i];
        }
        const DenoiseOptions o;
        const Plane m = mean_of(a, b), v = half_variance(a, b, o.threads, 0.5f);
        const Plane f = nlmeans(m, m, v, o.feature_radius, 1, o.feature_k, o.threads);
        for (size_t i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c) out[i * 24 + 21 + c] = f.v[i * 3 + c];
    }
    for (size_t i = 0; i < n; ++i) out[i * 24 + 19] = character[i], out[i * 24 + 20] = edge[i];
    if (FILE* fp = std::fopen(path.c_str(), "wb")) {
        std::fwrite(out.data(), sizeof(float), out.size(), fp);
        std::fclose(fp);
    }
}

bool g_zero_motion = false;  // --zero-motion: the neighbours deliberately mis-registered

// Frame f of the sequence denoised with its list neighbours f - 1 and f + 1 (those that exist).
Expected<void> denoise_temporally(std::vector<FrameImage>& frames, const std::vector<PreparedDenoiseFrame>& prepared, size_t f,
                                  const DenoiseOptions& opt, const std::string& name) {
    std::vector<TemporalNeighbour> nbs;
    for (int step : {-1, 1}) {
        const long g = static_cast<long>(f) + step;
        if (g < 0 || g >= static_cast<long>(frames.size())) continue;
        auto off = reprojection_offsets(frames[f], step, name);
        std::vector<float> zero(2 * static_cast<size_t>(frames[f].width) * frames[f].height, 0.0f);
        nbs.push_back({&prepared[g], off && !g_zero_motion ? std::move(*off) : std::move(zero)});
    }
    return denoise_frame_temporal(frames[f], prepared[f], nbs, opt, name);
}

struct BenchArgs {
    DenoiseOptions opt;
    bool temporal = false;
    std::string dump;
    bool by_spp = false;
    std::vector<std::string> files;
};

BenchArgs parse_args(int argc, char** argv) {
    BenchArgs args;
    DenoiseOptions& opt = args.opt;
    bool& temporal = args.temporal;
    std::vector<std::string>& files = args.files;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string("0"); };
        if (a == "--radius") opt.radius = std::stoi(next());
        else if (a == "--patch") opt.patch = std::stoi(next());
        else if (a == "--k") opt.k = std::stof(next());
        else if (a == "--albedo-feature") opt.albedo_feature = true;
        else if (a == "--no-regression") opt.regression = false;
        else if (a == "--position") opt.position_feature = true;
        else if (a == "--second-pass") opt.second_pass = true;
        else if (a == "--second-k") opt.second_k = std::stof(next());
        else if (a == "--feature-radius") opt.feature_radius = std::stoi(next());
        else if (a == "--feature-k") opt.feature_k = std::stof(next());
        else if (a == "--no-demod") opt.demodulate = false;
        else if (a == "--no-demod-raw") opt.demod_raw_albedo = false;
        else if (a == "--albedo-eps") opt.albedo_eps = std::stof(next());
        else if (a == "--interior-eps") opt.interior_albedo_eps = std::stof(next());
        else if (a == "--no-feature-weights") opt.feature_weights = false;
        else if (a == "--no-blend") opt.blend = false;
        else if (a == "--blend-radius") opt.blend_radius = std::stoi(next());
        else if (a == "--sn") opt.sigma_normal = std::stof(next());
        else if (a == "--sz") opt.sigma_depth = std::stof(next());
        else if (a == "--sa") opt.sigma_albedo = std::stof(next());
        else if (a == "--threads") opt.threads = std::stoi(next());
        else if (a == "--scales") opt.scales = std::stoi(next());
        else if (a == "--no-raw-fit-at-background") opt.raw_fit_at_background = false;
        else if (a == "--temporal") temporal = true;
        else if (a == "--temporal-radius") opt.temporal_radius = std::stoi(next());
        else if (a == "--zero-motion") g_zero_motion = true;
        else if (a == "--dump") args.dump = next();
        else if (a == "--by-spp") args.by_spp = true;
        else files.push_back(a);
    }
    return args;
}

}  // namespace

int main(int argc, char** argv) {
    BenchArgs args = parse_args(argc, argv);
    const DenoiseOptions& opt = args.opt;
    const bool temporal = args.temporal;
    const std::vector<std::string>& files = args.files;
    if (files.size() < 2) {
        std::fprintf(stderr, "usage: bench_denoise REF.exr FRAME.exr... [options]\n");
        return 2;
    }
    const FrameImage ref = load(files[0]);
    const std::vector<bool> character = character_mask(ref), edge = edge_mask(ref, character);
    std::vector<FrameImage> frames;
    for (size_t f = 1; f < files.size(); ++f) frames.push_back(load(files[f]));
    std::vector<PreparedDenoiseFrame> prepared(temporal ? frames.size() : 0);
    for (size_t f = 0; f < prepared.size(); ++f) {
        const std::clock_t c0 = std::clock();
        auto in = denoise_input_of(frames[f], files[f + 1]);
        auto p = in ? prepare_denoise(std::move(*in), opt, files[f + 1]) : Expected<PreparedDenoiseFrame>(fail(in.error()));
        if (!p) {
            std::fprintf(stderr, "%s\n", p.error().str().c_str());
            return 2;
        }
        prepared[f] = std::move(*p);
        std::printf("prepared %s in %.3f cpu_s\n", files[f + 1].c_str(),
                    static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    }
    std::printf("frame  raw(all char rest)  denoised(all char rest)  ratio(all char rest)  wall_s cpu_s\n");
    for (size_t f = 0; f < frames.size(); ++f) {
        FrameImage& img = frames[f];
        const auto t0 = std::chrono::steady_clock::now();
        const std::clock_t c0 = std::clock();
        if (auto r = temporal ? denoise_temporally(frames, prepared, f, opt, files[f + 1])
                              : denoise_frame(img, opt, files[f + 1]);
            !r) {
            std::fprintf(stderr, "%s\n", r.error().str().c_str());
            return 2;
        }
        const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        Region raw[7], den[7];
        compare(img, "noisy.", ref, "", character, raw, &edge);
        compare(img, "", ref, "", character, den, &edge);
        Region halves[7];  // (half0 - half1) / 2: the noise the halves predict for the noisy beauty
        compare(img, "half0.", img, "half1.", character, halves, &edge);
        print_frame(files[f + 1], raw, den, halves, wall, cpu);
        if (args.by_spp) bench::print_by_spp(img, ref, character, edge);
        if (!args.dump.empty()) dump_frame(args.dump + std::to_string(f) + ".bin", ref, img, character, edge);
    }
    if (frames.size() > 1) {
        Region raw[7], den[7];
        for (size_t f = 1; f < frames.size(); ++f) {
            compare(frames[f], "noisy.", frames[f - 1], "noisy.", character, raw, &edge);
            compare(frames[f], "", frames[f - 1], "", character, den, &edge);
        }
        std::printf("flicker (RMS of consecutive differences, non-character pixels): raw %.5f denoised %.5f (%.2fx); "
                    "without edges (ground and sky): raw %.5f denoised %.5f (%.2fx)\n",
                    raw[2].rms(), den[2].rms(), raw[2].rms() / den[2].rms(), raw[6].rms(), den[6].rms(),
                    raw[6].rms() / den[6].rms());
    }
    return 0;
}
