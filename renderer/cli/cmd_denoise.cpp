// renderer/cli/cmd_denoise.cpp — `md3render denoise in.exr --out out.exr [--preview out.png]`: the
// built-in denoiser (renderer/denoise) on a frame rendered with render.denoise = true / --denoise
// (it needs the half-buffer and feature channels); the output is written atomically.
#include <iostream>

#include "renderer/cli/command_registry.h"
#include "renderer/cli/frame_writer.h"
#include "renderer/denoise/frame_denoise.h"
#include "renderer/output/exr_writer.h"

namespace md3r::cli {

namespace {

struct DenoiseArgs {
    std::string in, out, preview;
    int threads = 0;
    float exposure = 0.0f;
};

int run_denoise(const DenoiseArgs& a) {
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
    app->add_option("input", args->in, "EXR frame with the half-buffer and feature channels")->required();
    app->add_option("--out", args->out, "output EXR (R,G,B denoised, noisy.R/G/B the input beauty)")->required();
    app->add_option("--preview", args->preview, "also write a PNG/JPEG preview of the denoised beauty");
    app->add_option("--exposure", args->exposure, "preview exposure in stops")->check(CLI::Range(-20.0f, 20.0f));
    app->add_option("--threads", args->threads, "worker threads (0 = all)")->check(CLI::Range(0, 1024));
    out.push_back({app, [args] { return run_denoise(*args); }});
}

}  // namespace md3r::cli
