// renderer/cli/cmd_render.cpp — `md3render render scene.toml [--frames 1-120] ...`: the main job.
// Parses the scene (all errors at once, exit 2), loads every asset once, then renders the frames
// in order through the farm module's batch runner (skip-existing/resume, progress lines, exit
// codes, stats sidecars); each frame's EXR (+ PNG preview) is written through a temp file + rename,
// on the runner's writer thread while the next frame renders;
// at the end `<output folder>/report.html` (unless --no-report) shows the folder's batch.
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "loaders/scene/scene_parser.h"
#include "renderer/cli/asset_options.h"
#include "renderer/cli/command_registry.h"
#include "renderer/cli/frame_writer.h"
#include "renderer/cli/report_writer.h"
#include "renderer/cli/warnings.h"
#include "renderer/farm/batch_runner.h"
#include "renderer/farm/farm_env.h"
#include "renderer/farm/farm_paths.h"
#include "renderer/farm/frame_pattern.h"
#include "renderer/farm/frame_range.h"
#include "renderer/shot/shot.h"

namespace md3r::cli {

namespace {

struct RenderArgs {
    std::string scene;
    std::string frames;
    int frame_start = INT32_MIN, frame_end = INT32_MIN, frame_step = 1;  // INT32_MIN: not given
    bool skip_existing = false;
    int threads = -1;
    int spp = 0;
    std::string res;
    std::string out;
    std::vector<std::string> sets;
    bool no_preview = false;
    bool no_report = false;
    bool check = false;
    bool denoise = false;
    int lod = -1;  // -1: each character's own character.lod
    bool verbose = false;
    AssetOptions assets;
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
    if (a.denoise && !check(apply_override(*scene, "render.denoise=true"))) return false;
    if (!a.res.empty()) {
        int w = 0, h = 0;
        if (!check(parse_resolution(a.res, w, h)) || !check(set_resolution(*scene, w, h))) return false;
    }
    if (!check(apply_asset_options(a.assets, scene->assets))) return false;
    if (a.lod >= 0)
        for (auto& c : scene->characters) c.lod = a.lod;
    out = std::move(*scene);
    return true;
}

// What every sidecar of this batch records about the job (read back by `md3render report`).
Json job_members(const RenderArgs& a, const SceneDesc& d, const FramePlan& plan, int time_samples, bool preview) {
    Json j = {{"scene", std::filesystem::absolute(a.scene).lexically_normal().string()},
              {"command", invocation()},
              {"version", std::string(kVersion)},
              {"width", d.render.width},
              {"height", d.render.height},
              {"spp_setting", d.render.spp},
              {"adaptive", d.render.adaptive},
              {"denoise", d.render.denoise},
              {"time_samples", time_samples},
              {"max_depth", d.render.max_depth},
              {"frames", format_frame_spec(plan.frames)},
              {"exr_pattern", plan.exr_pattern.string()}};
    if (preview) j["preview_pattern"] = plan.preview_pattern.string();
    return j;
}

// A rendered frame's stats for the batch runner and its sidecar.
FrameJobResult job_result(const RenderStats& stats, int spp, const SceneRender& render) {
    FrameJobResult res;
    res.seconds = stats.seconds;
    res.spp = spp;
    res.rays = stats.rays;
    res.mrays_per_s = stats.mrays_per_second();
    res.rejected_samples = stats.rejected_samples;
    const double pixels = static_cast<double>(render.width) * render.height;
    res.mean_spp = pixels > 0 ? static_cast<double>(stats.camera_samples) / pixels : 0.0;
    return res;
}

// Frames and outputs, resolved like submit and farm-status do (docs/farm.md); frames outside the
// scene's range are dropped with a note.
Expected<FramePlan> plan_of(const RenderArgs& a, const SceneDesc& desc) {
    FrameRequest req;
    req.spec = a.frames;
    if (a.frame_start != INT32_MIN) req.start = a.frame_start;
    if (a.frame_end != INT32_MIN) req.end = a.frame_end;
    req.step = a.frame_step;
    req.out = a.out;
    auto plan = plan_frames(desc, req);
    if (plan && !plan->dropped.empty())
        std::cerr << "md3render render: frames " << format_frame_spec(plan->dropped) << " are outside the scene range "
                  << desc.frames.start << "-" << desc.frames.end << " and are not rendered\n";
    return plan;
}

// One frame of the batch: render it through the shot, write its EXR (+ PNG), report its stats.
FrameRenderProgressFn frame_renderer(Shot& shot, const SceneDesc& desc, const FramePlan& plan, bool preview) {
    const bool keep_alpha = desc.render.transparent_film && !desc.ground.shadow_catcher;
    const bool over_backdrop = desc.ground.shadow_catcher;
    return [&shot, &desc, &plan, preview, keep_alpha, over_backdrop](
               int frame, const std::atomic<bool>& cancel, const FrameProgressFn& report) -> Expected<FrameJobResult> {
        RenderProgress progress;
        // Samples done feed the batch's progress; the batch's cancel flag stops the frame between tiles.
        progress.callback = [&](uint64_t done, uint64_t total) {
            report(done, total);
            if (cancel.load()) progress.cancel.store(true);
        };
        RenderStats stats;
        auto img = render_shot_frame(shot, frame, &progress, &stats);
        if (!img) return fail(img.error());
        FrameOutputs out;
        out.exr = plan.exr(frame);
        if (preview) out.preview = plan.preview(frame);
        out.exposure = desc.render.exposure;
        out.keep_alpha = keep_alpha;
        out.over_backdrop = over_backdrop;
        out.view = desc.output.view == SceneView::Filmic ? ViewTransform::Filmic : ViewTransform::Standard;
        FrameJobResult res = job_result(stats, shot.settings.spp, desc.render);
        res.pose_ms = shot.state->last_pose_ms();
        res.bvh_ms = shot.state->accel() ? shot.state->accel()->stats().last_commit_ms : 0.0;
        // Encoded while the next frame renders (the batch runner waits for it before the frame counts).
        res.write_outputs = [image = std::make_shared<const FrameImage>(std::move(*img)), out] {
            return write_frame_outputs(*image, out);
        };
        return res;
    };
}

int run_render(const RenderArgs& a) {
    SceneDesc desc;
    if (!load_scene(a, desc)) return kExitUsage;

    auto planned = plan_of(a, desc);
    if (!planned) { std::cerr << "md3render render: " << planned.error().str() << "\n"; return kExitUsage; }
    const FramePlan plan = std::move(*planned);
    const std::vector<int>& frames = plan.frames;

    const bool preview = desc.output.preview && !a.no_preview;
    auto outputs_of = [&plan, preview](int frame) {
        std::vector<std::filesystem::path> out = {plan.exr(frame)};
        if (preview) out.push_back(plan.preview(frame));
        return out;
    };
    // Unwritable output folders fail before the assets load (the batch checks each frame it renders
    // again; with --skip-existing only those, so a finished shot on a read-only mount still exits 0).
    if (!a.check && !a.skip_existing)
        if (auto w = check_output_folders(outputs_of(frames.front())); !w) {
            std::cerr << "md3render render: " << w.error().str() << "\n";
            return w.error().transient() ? kExitTransient : kExitRenderError;
        }

    std::vector<Error> errors;
    auto shot = build_shot(desc, errors);
    if (!errors.empty()) {
        std::cerr << format_errors(errors);
        return kExitUsage;
    }
    shot->settings.threads = farm_thread_count(a.threads >= 0 ? a.threads : desc.render.threads);
    print_warnings(shot->state->diagnostics(), std::cerr, a.verbose);
    if (a.check) {
        std::cout << "scene ok: " << desc.characters.size() << " character(s), " << frames.size() << " frame(s)\n";
        return kExitOk;
    }

    BatchOptions opts;
    opts.frames = frames;
    opts.skip_existing = a.skip_existing;
    opts.outputs_of = outputs_of;
    opts.sidecar_job = job_members(a, desc, plan, shot->clock.time_samples, preview);
    const FrameRenderProgressFn render_one = frame_renderer(*shot, desc, plan, preview);
    BatchSummary summary;
    opts.summary = &summary;
    const int status = run_batch(opts, render_one);
    if (!a.no_report) write_batch_report_page(plan.exr_pattern, summary.skipped, "render");
    return status;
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
    sub->add_option("--out", args->out, "output EXR pattern, relative to the current folder (overrides output.path)");
    sub->add_option("--set", args->sets, "override any scene key: --set render.spp=16 (repeatable)")->allow_extra_args(false);
    sub->add_flag("--no-preview", args->no_preview, "do not write PNG previews");
    sub->add_flag("--no-report", args->no_report, "do not write <output folder>/report.html at the end");
    sub->add_flag("--denoise", args->denoise, "denoise each frame (render.denoise = true; docs/denoiser.md)");
    sub->add_flag("--check", args->check, "load and validate the scene and its assets, render nothing");
    sub->add_option("--lod", args->lod, "level of detail of every character: 0 full, 1, 2 (overrides character.lod)")
        ->check(CLI::Range(0, 2));
    sub->add_flag("-v,--verbose", args->verbose, "every loader warning in full (else notes on stock model data are summarised)");
    add_asset_options(*sub, args->assets);
    out.push_back({sub, [args] { return run_render(*args); }});
}

}  // namespace md3r::cli
