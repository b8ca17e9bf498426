// renderer/cli/cmd_denoise.cpp — `md3render denoise in.exr --out out.exr [--preview out.png]`: the
// built-in denoiser (renderer/denoise) on a frame rendered with render.denoise = true / --denoise
// (it needs the half-buffer and feature channels); the output is written atomically. With frame
// patterns (`'in.####.exr' [--frames 1-48] [--temporal] --out 'dn/out.####.exr'`) it denoises a
// sequence (denoise_sequence.h).
#include <iostream>

#include "renderer/cli/command_registry.h"
#include "renderer/cli/denoise_sequence.h"
#include "renderer/cli/frame_writer.h"
#include "renderer/denoise/frame_denoise.h"
#include "renderer/farm/farm_paths.h"
#include "renderer/farm/frame_pattern.h"
#include "renderer/farm/frame_range.h"
#include "renderer/output/exr_writer.h"

namespace md3r::cli {

namespace {

struct DenoiseArgs {
    std::string in, out, preview, frames;
    int threads = 0;
    int temporal_radius = 0;  // 0: the denoiser's default (DenoiseOptions::temporal_radius)
    int temporal_frames = 0;  // 0: the denoiser's default (DenoiseOptions::temporal_frames)
    float exposure = 0.0f;
    bool temporal = false;
};

// The sequence form: every pattern must have a frame number; --frames or the frames on disk.
int run_sequence(const DenoiseArgs& a) {
    for (const auto& [name, p] : {std::pair{"--out", &a.out}, std::pair{"--preview", &a.preview}})
        if (!p->empty() && !pattern_has_frame(*p)) {
            std::cerr << "md3render denoise: " << name << " '" << *p << "' has no frame number (#### or %04d)\n";
            return kExitUsage;
        }
    SequenceDenoiseJob job;
    job.in_pattern = a.in;
    job.out_pattern = a.out;
    job.preview_pattern = a.preview;
    job.temporal = a.temporal;
    job.exposure = a.exposure;
    job.opt.threads = a.threads;
    if (a.temporal_radius > 0) job.opt.temporal_radius = a.temporal_radius;
    if (a.temporal_frames > 0) job.opt.temporal_frames = a.temporal_frames;
    auto frames = requested_frames(a.frames, a.in);
    if (!frames) { std::cerr << "md3render denoise: " << frames.error().str() << "\n"; return kExitUsage; }
    job.frames = std::move(*frames);
    return run_denoise_sequence(job, std::cout, std::cerr);
}

int run_denoise(const DenoiseArgs& a) {
    const std::pair<int, const char*> needs_temporal[] = {{a.temporal_radius, "--temporal-radius"},
                                                          {a.temporal_frames, "--temporal-frames"}};
    for (const auto& [given, name] : needs_temporal)
        if (given > 0 && !a.temporal) {
            std::cerr << "md3render denoise: " << name << " needs --temporal\n";
            return kExitUsage;
        }
    if (pattern_has_frame(a.in)) return run_sequence(a);
    if (a.temporal || !a.frames.empty()) {
        std::cerr << "md3render denoise: --temporal and --frames need a frame pattern ('shot.####.exr'), not '" << a.in
                  << "'\n";
        return kExitUsage;
    }
    auto img = read_exr(a.in);
    if (!img) {
        std::cerr << "md3render denoise: " << img.error().str() << "\n";
        return img.error().transient() ? kExitTransient : kExitUsage;
    }
    DenoiseOptions opt;
    opt.threads = a.threads;
    if (auto r = denoise_frame(*img, opt, a.in); !r) {
        std::cerr << "md3render denoise: " << r.error().str() << "\n";
        return kExitUsage;
    }
    FrameOutputs out;
    out.exr = a.out;
    out.preview = a.preview;
    out.exposure = a.exposure;
    if (auto r = write_frame_outputs(*img, out); !r) {
        std::cerr << "md3render denoise: " << r.error().str() << "\n";
        return r.error().transient() ? kExitTransient : kExitRenderError;
    }
    std::cout << "wrote " << a.out << " (denoised in " << img->extra["denoise_seconds"] << " s)" << std::endl;
    return kExitOk;
}

}  // namespace

void add_denoise_command(CLI::App& root, std::vector<Command>& out) {
    auto args = std::make_shared<DenoiseArgs>();
    CLI::App* app = root.add_subcommand("denoise", "denoise a frame rendered with --denoise / render.denoise (EXR in, EXR out)");
    app->add_option("input", args->in, "EXR frame with the half-buffer and feature channels, or a frame pattern "
                                       "('shot.####.exr') for a sequence")->required();
    app->add_option("--out", args->out, "output EXR (R,G,B denoised, noisy.R/G/B the input beauty); a pattern for a sequence")
        ->required();
    app->add_option("--frames", args->frames, "sequence: the frames to write, e.g. 1-48 (default: every input on disk)");
    app->add_flag("--temporal", args->temporal,
                  "sequence: filter each frame with its previous and next frames' buffers (less flicker)");
    app->add_option("--temporal-radius", args->temporal_radius,
                    "with --temporal: each neighbour frame's window is (2 R + 1)^2 pixels (default 1; 2 and 3 flicker "
                    "less and cost more, docs/denoiser.md)")
        ->check(CLI::Range(1, 3));
    app->add_option("--temporal-frames", args->temporal_frames,
                    "with --temporal: the neighbour frames taken on each side (default 1: the previous and the next; "
                    "2 flickers less on a turntable and costs more, docs/denoiser.md)")
        ->check(CLI::Range(1, 3));
    app->add_option("--preview", args->preview, "also write a PNG/JPEG preview of the denoised beauty");
    app->add_option("--exposure", args->exposure, "preview exposure in stops")->check(CLI::Range(-20.0f, 20.0f));
    app->add_option("--threads", args->threads, "worker threads (0 = all)")->check(CLI::Range(0, 1024));
    out.push_back({app, [args] { return run_denoise(*args); }});
}

}  // namespace md3r::cli
