// renderer/cli/cmd_farm_status.cpp — `md3render farm-status JOBID --scene S [--frames SPEC]`: waits for a
// Slurm job array, reports each task and the frames missing on disk; non-zero if any frame is missing.
#include <iostream>

#include "renderer/cli/command_registry.h"
#include "renderer/farm/farm_paths.h"
#include "renderer/farm/farm_status.h"

namespace md3r::cli {

namespace {

struct StatusArgs {
    std::string job, scene, frames, out;
    std::vector<std::string> sets;
    bool no_wait = false, release_requeued = false;
    double timeout = 0.0;
};

int run_farm_status(const StatusArgs& a) {
    if (a.job.empty() || a.job.find_first_not_of("0123456789") != std::string::npos) {
        std::cerr << "md3render farm-status: job id '" << a.job << "' is not a number\n";
        return kExitUsage;
    }
    auto scene = load_farm_scene(a.scene, a.sets);
    if (!scene) { std::cerr << "md3render farm-status: " << scene.error().str() << "\n"; return kExitUsage; }
    FrameRequest req;
    req.spec = a.frames;
    req.out = a.out;
    auto plan = plan_frames(scene->desc, req);
    if (!plan) { std::cerr << "md3render farm-status: " << plan.error().str() << "\n"; return kExitUsage; }
    FarmStatusOptions o;
    o.job_id = a.job;
    o.frames = plan->frames;
    o.output_pattern = plan->exr_pattern;
    o.wait = !a.no_wait;
    o.timeout_seconds = a.timeout;
    o.release_requeued = a.release_requeued;
    return farm_status(o, std::cout, std::cerr);
}

}  // namespace

void add_farm_status_command(CLI::App& root, std::vector<Command>& out) {
    auto args = std::make_shared<StatusArgs>();
    CLI::App* app = root.add_subcommand("farm-status", "Wait for a Slurm job array and report per-frame completion");
    app->add_option("job", args->job, "Slurm job id (as printed by submit)")->required();
    app->add_option("--scene", args->scene, "The submitted scene file")->required();
    app->add_option("--frames", args->frames, "Frames the job should write (default: the scene's range)");
    app->add_option("--out", args->out, "EXR output pattern if the job used --out");
    app->add_option("--set", args->sets, "The job's --set overrides (those that move frames or outputs matter)")
        ->allow_extra_args(false);
    app->add_flag("--no-wait", args->no_wait, "Report the current state without waiting");
    app->add_option("--timeout", args->timeout, "Give up waiting after S seconds (exit 75)");
    app->add_flag("--release-requeued", args->release_requeued,
                  "Start requeued tasks at once instead of after Slurm's ~2 min hold");
    out.push_back({app, [args] { return run_farm_status(*args); }});
}

}  // namespace md3r::cli
