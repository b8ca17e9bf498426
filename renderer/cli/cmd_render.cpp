// renderer/cli/cmd_render.cpp — `md3render render scene.toml [--frames 1-120] ...`: the main job.
// Parses the scene (all errors at once, exit 2), loads every asset once, then renders the frames
// in order through the farm module's batch runner (skip-existing/resume, progress lines, exit
// codes, stats sidecars); each frame's EXR (+ PNG preview) is written through a temp file + rename.
#include <fstream>
#include <iostream>
#include <sstream>

#include "loaders/scene/scene_parser.h"
#include "renderer/cli/command_registry.h"
#include "renderer/cli/frame_writer.h"
#include "renderer/cli/scene_shot.h"
#include "renderer/farm/batch_runner.h"
#include "renderer/farm/farm_env.h"
#include "renderer/farm/frame_pattern.h"
#include "renderer/farm/frame_range.h"

namespace md3r::cli {

namespace {

struct RenderArgs {
    std::string scene;
    std::string frames;
    int frame_start = INT32_MIN, frame_end = INT32_MIN, frame_step = 1;
    bool skip_existing = false;
    int threads = -1;
    int spp = 0;
    std::string res;
    std::string out;
    std::vector<std::string> sets;
    bool no_preview = false;
    bool check = false;
};

// Scene file + CLI overrides → SceneDesc, or all errors printed and exit 2.
bool load_scene(const RenderArgs& a, SceneDesc& out) {
    auto text = read_scene_file(a.scene);
    if (!text) {
        std::cerr << "md3render render: " << text.error().str() << "\n";
        return false;
    }
    std::filesystem::path p = std::filesystem::absolute(a.scene);
    std::vector<Error> errors;
    auto scene = parse_scene(*text, p.filename().string(), p.parent_path(), &errors);
    if (!scene) {
        if (errors.empty()) errors.push_back(scene.error());
        std::cerr << format_errors(errors);
        return false;
    }
    auto check = [](Expected<void> r) {
        if (!r) std::cerr << r.error().str() << "\n";
        return r.ok();
    };
    for (const auto& s : a.sets)
        if (!check(apply_override(*scene, s))) return false;
    if (a.spp > 0 && !check(set_spp(*scene, a.spp))) return false;
    if (!a.res.empty()) {
        int w = 0, h = 0;
        if (!check(parse_resolution(a.res, w, h)) || !check(set_resolution(*scene, w, h))) return false;
    }
    // --out is the user's own path: relative to the current directory (as for farm commands).
    if (!a.out.empty() && !check(set_output_path(*scene, std::filesystem::absolute(a.out).string()))) return false;
    out = std::move(*scene);
    return true;
}

std::filesystem::path output_path(const SceneDesc& d, const std::filesystem::path& pattern, int frame) {
    auto s = expand_frame_pattern(pattern.string(), frame);
    std::filesystem::path p = s ? *s : pattern.string();
    return p.is_absolute() ? p : d.scene_dir / p;
}

int run_render(const RenderArgs& a) {
    SceneDesc desc;
    if (!load_scene(a, desc)) return kExitUsage;

    // Frames: --frames spec, or --frame-start/end/step clamped to the scene, or the scene's range.
    std::vector<int> frames;
    if (!a.frames.empty()) {
        auto f = parse_frame_spec(a.frames);
        if (!f) { std::cerr << "md3render render: " << f.error().str() << "\n"; return kExitUsage; }
        frames = *f;
    } else {
        int s = a.frame_start == INT32_MIN ? desc.frames.start : a.frame_start;
        int e = a.frame_end == INT32_MIN ? desc.frames.end : a.frame_end;
        auto f = frames_from_start_end(s, e, a.frame_step, desc.frames.start, desc.frames.end);
        if (!f) { std::cerr << "md3render render: " << f.error().str() << "\n"; return kExitUsage; }
        frames = *f;
    }
    if (frames.size() > 1 && !pattern_has_frame(desc.output.path.string())) {
        std::cerr << "md3render render: output path '" << desc.output.path.string()
                  << "' has no frame number (#### or %04d) but " << frames.size() << " frames are requested\n";
        return kExitUsage;
    }

    std::vector<Error> errors;
    auto shot = build_shot(desc, errors);
    if (!errors.empty()) {
        std::cerr << format_errors(errors);
        return kExitUsage;
    }
    shot->settings.threads = farm_thread_count(a.threads >= 0 ? a.threads : desc.render.threads);
    for (const auto& d : shot->state->diagnostics().items())
        if (d.severity == Severity::Warning) std::cerr << d.str() << "\n";
    if (a.check) {
        std::cout << "scene ok: " << desc.characters.size() << " character(s), " << frames.size() << " frame(s)\n";
        return kExitOk;
    }

    const bool preview = desc.output.preview && !a.no_preview;
    const bool keep_alpha = desc.render.transparent_film && !desc.ground.shadow_catcher;
    const bool over_backdrop = desc.ground.shadow_catcher;
    BatchOptions opts;
    opts.frames = frames;
    opts.skip_existing = a.skip_existing;
    opts.outputs_of = [&desc, preview](int frame) {
        std::vector<std::filesystem::path> out = {output_path(desc, desc.output.path, frame)};
        if (preview) out.push_back(output_path(desc, desc.output.preview_path, frame));
        return out;
    };
    Shot* s = shot.get();
    FrameRenderFn render_one = [s, &desc, preview, keep_alpha, over_backdrop](int frame, const std::atomic<bool>& cancel) -> Expected<FrameJobResult> {
        RenderProgress progress;
        // The batch's cancel flag stops the frame between tiles.
        progress.callback = [&](uint64_t, uint64_t) {
            if (cancel.load()) progress.cancel.store(true);
        };
        RenderStats stats;
        auto img = render_shot_frame(*s, frame, &progress, &stats);
        if (!img) return fail(img.error());
        FrameOutputs out;
        out.exr = output_path(desc, desc.output.path, frame);
        if (preview) out.preview = output_path(desc, desc.output.preview_path, frame);
        out.exposure = desc.render.exposure;
        out.keep_alpha = keep_alpha;
        out.over_backdrop = over_backdrop;
        if (auto r = write_frame_outputs(*img, out); !r) return fail(r.error());
        FrameJobResult res;
        res.seconds = stats.seconds;
        res.spp = s->settings.spp;
        res.rays = stats.rays;
        res.mrays_per_s = stats.mrays_per_second();
        res.rejected_samples = stats.rejected_samples;
        return res;
    };
    return run_batch(opts, render_one);
}

}  // namespace

void add_render_command(CLI::App& root, std::vector<Command>& out) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* sub = root.add_subcommand("render", "render the frames of a scene file (EXR + PNG per frame)");
    sub->add_option("scene", args->scene, "scene file (.toml, see docs/scene-format.md)")->required();
    sub->add_option("--frames", args->frames, "frames to render: 1-120, 1-120x2, 1,5,9, 10-1 (see docs/cli.md)");
    sub->add_option("--frame-start", args->frame_start, "first frame (clamped to the scene range)");
    sub->add_option("--frame-end", args->frame_end, "last frame (clamped to the scene range)");
    sub->add_option("--frame-step", args->frame_step, "frame step (>= 1)");
    sub->add_flag("--skip-existing,--resume", args->skip_existing, "skip frames whose output files exist");
    sub->add_option("--threads", args->threads, "worker threads (default: scene, $SLURM_CPUS_PER_TASK, all)");
    sub->add_option("--spp", args->spp, "samples per pixel (overrides render.spp)");
    sub->add_option("--res", args->res, "resolution WxH (overrides render.resolution)");
    sub->add_option("--out", args->out, "output EXR pattern (overrides output.path)");
    sub->add_option("--set", args->sets, "override any scene key: --set render.spp=16 (repeatable)");
    sub->add_flag("--no-preview", args->no_preview, "do not write PNG previews");
    sub->add_flag("--check", args->check, "load and validate the scene and its assets, render nothing");
    out.push_back({sub, [args] { return run_render(*args); }});
}

}  // namespace md3r::cli
