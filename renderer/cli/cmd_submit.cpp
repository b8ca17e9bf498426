// renderer/cli/cmd_submit.cpp — `md3render submit slurm SCENE --frames 1-240 --chunk 8 ...`: writes
// the job-array sbatch script, submits it with `sbatch --parsable` and prints the job id
// (`--dry-run` prints the script instead; `--wait` then waits like farm-status).
#include <unistd.h>

#include <iostream>

#include "renderer/cli/command_registry.h"
#include "renderer/cli/report_writer.h"
#include "renderer/farm/farm_paths.h"
#include "renderer/farm/farm_status.h"
#include "renderer/farm/frame_range.h"
#include "renderer/farm/slurm_script.h"

namespace md3r::cli {

namespace {

namespace fs = std::filesystem;

struct SubmitArgs {
    std::string scene, frames, partition, exe, log_dir, job_name = "md3render", out, res;
    int chunk = 1, max_parallel = 0, cpus_per_task = 0, spp = 0, threads = 0;
    bool dry_run = false, wait = false, release_requeued = false;
    double timeout = 0.0;
    std::vector<std::string> render_args, sets;
};

fs::path self_exe() {
    std::error_code ec;
    fs::path p = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path("md3render") : p;
}

int run_submit(const SubmitArgs& a) {
    auto scene = load_farm_scene(a.scene, a.sets);  // a bad override fails here, before anything is queued
    if (!scene) { std::cerr << "md3render submit: " << scene.error().str() << "\n"; return kExitUsage; }
    FrameRequest req;
    req.spec = a.frames;
    req.out = a.out;
    auto plan = plan_frames(scene->desc, req);  // the same resolution `render` does in each task
    if (!plan) { std::cerr << "md3render submit: " << plan.error().str() << "\n"; return kExitUsage; }
    if (!plan->dropped.empty())
        std::cerr << "md3render submit: frames " << format_frame_spec(plan->dropped) << " are outside the scene range "
                  << scene->desc.frames.start << "-" << scene->desc.frames.end << " and are not submitted\n";
    std::error_code ec;
    const fs::path cwd = fs::current_path(ec);

    SlurmJobSpec s;
    s.scene = scene->path;
    s.frames = plan->frames;
    s.chunk = a.chunk;
    s.partition = a.partition;
    s.max_parallel = a.max_parallel;
    s.cpus_per_task = a.cpus_per_task;
    s.job_name = a.job_name;
    s.executable = a.exe.empty() ? self_exe() : fs::absolute(a.exe, ec);
    s.log_dir = a.log_dir.empty() ? cwd / "farm-logs" : fs::absolute(a.log_dir, ec);
    s.workdir = cwd;
    if (!a.out.empty()) s.extra_args.insert(s.extra_args.end(), {"--out", plan->exr_pattern.string()});
    if (a.spp > 0) s.extra_args.insert(s.extra_args.end(), {"--spp", std::to_string(a.spp)});
    if (!a.res.empty()) s.extra_args.insert(s.extra_args.end(), {"--res", a.res});
    if (a.threads > 0) s.extra_args.insert(s.extra_args.end(), {"--threads", std::to_string(a.threads)});
    for (const std::string& kv : a.sets) s.extra_args.insert(s.extra_args.end(), {"--set", kv});
    s.extra_args.insert(s.extra_args.end(), a.render_args.begin(), a.render_args.end());

    auto text = make_sbatch_script(s);
    if (!text) { std::cerr << "md3render submit: " << text.error().str() << "\n"; return kExitUsage; }
    if (a.dry_run) {
        std::cout << *text << std::flush;
        return kExitOk;
    }
    fs::create_directories(s.log_dir, ec);
    const fs::path script = s.log_dir / (s.job_name + "." + std::to_string(::getpid()) + ".sbatch");
    auto id = submit_sbatch(*text, script);
    if (!id) { std::cerr << "md3render submit: " << id.error().str() << "\n"; return kExitTransient; }
    std::cout << *id << std::endl;
    std::cerr << "md3render submit: job " << *id << ": " << s.frames.size() << " frames in " << slurm_task_count(s)
              << " tasks; script " << script.string() << ", logs " << (s.log_dir / (s.job_name + "_" + *id + "_<task>.log")).string()
              << "\n";
    if (!a.wait) return kExitOk;
    FarmStatusOptions w;
    w.job_id = *id;
    w.frames = s.frames;
    w.output_pattern = plan->exr_pattern;
    w.wait = true;
    w.timeout_seconds = a.timeout;
    w.release_requeued = a.release_requeued;
    const int status = farm_status(w, std::cout, std::cerr);
    write_batch_report_page(plan->exr_pattern, std::nullopt, "submit");
    return status;
}

}  // namespace

void add_submit_command(CLI::App& root, std::vector<Command>& out) {
    auto args = std::make_shared<SubmitArgs>();
    CLI::App* submit = root.add_subcommand("submit", "Submit a scene's frames to a render farm");
    submit->require_subcommand(1);
    CLI::App* slurm = submit->add_subcommand("slurm", "Slurm job array: one task per chunk of frames, `sbatch --parsable`");
    slurm->add_option("scene", args->scene, "Scene file (.toml)")->required();
    slurm->add_option("--frames", args->frames, "Frame spec (1-240, 1-10x2, 1,5,9; default: the scene's range)");
    slurm->add_option("--chunk", args->chunk, "Frames per array task")->check(CLI::PositiveNumber);
    slurm->add_option("--partition", args->partition, "Slurm partition (default: the cluster's)");
    slurm->add_option("--max-parallel", args->max_parallel, "At most N tasks at once (array %N)")->check(CLI::NonNegativeNumber);
    slurm->add_option("--cpus-per-task", args->cpus_per_task, "CPUs per task (the render uses SLURM_CPUS_PER_TASK threads)");
    slurm->add_option("--job-name", args->job_name, "Job name (also the log file prefix)");
    slurm->add_option("--log-dir", args->log_dir, "Folder for the script and per-task logs (default ./farm-logs)");
    slurm->add_option("--exe", args->exe, "md3render executable the tasks run (default: this one)");
    slurm->add_option("--out", args->out, "EXR output pattern passed to render (#### or %04d)");
    slurm->add_option("--spp", args->spp, "Samples per pixel passed to render");
    slurm->add_option("--res", args->res, "Resolution WxH passed to render");
    slurm->add_option("--threads", args->threads, "Threads per task passed to render");
    slurm->add_option("--set", args->sets, "Override a scene key in every task, as render's --set (repeatable)")
        ->allow_extra_args(false);
    slurm->add_option("--render-arg", args->render_args, "Extra argument for `md3render render` (repeatable)")
        ->allow_extra_args(false);
    slurm->add_flag("--dry-run", args->dry_run, "Print the sbatch script, submit nothing");
    slurm->add_flag("--wait", args->wait, "Wait for the array and report like farm-status");
    slurm->add_option("--timeout", args->timeout, "With --wait: give up after S seconds (0 = never)");
    slurm->add_flag("--release-requeued", args->release_requeued,
                    "With --wait: start requeued tasks at once instead of after Slurm's ~2 min hold");
    out.push_back({submit, [args] { return run_submit(*args); }});
}

}  // namespace md3r::cli
