// renderer/farm/farm_status.cpp — poll squeue, read scontrol, check the frames on disk.
#include "renderer/farm/farm_status.h"

#include <chrono>
#include <ostream>
#include <thread>

#include "renderer/farm/frame_pattern.h"
#include "renderer/farm/frame_range.h"
#include "renderer/farm/slurm_script.h"

namespace md3r {

int farm_status(const FarmStatusOptions& o, std::ostream& out, std::ostream& err) {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    bool timed_out = false;
    auto slurm_failed = [&](const Error& e) {
        err << "md3render farm-status: job " << o.job_id << ": " << e.str() << std::endl;
        return 1;
    };
    if (o.wait) {
        for (;;) {
            auto active = slurm_job_active(o.job_id);
            if (!active) return slurm_failed(active.error());
            if (!*active) break;
            if (o.release_requeued) {
                if (int n = slurm_release_requeued(o.job_id))
                    out << "released " << n << " requeued task" << (n == 1 ? "" : "s") << " of job " << o.job_id << std::endl;
            }
            if (o.timeout_seconds > 0 && std::chrono::duration<double>(clock::now() - t0).count() > o.timeout_seconds) {
                timed_out = true;
                break;
            }
            std::this_thread::sleep_for(std::chrono::duration<double>(o.poll_seconds));
        }
    }
    int failed_tasks = 0;
    auto tasks = slurm_job_tasks(o.job_id);
    if (!tasks) return slurm_failed(tasks.error());
    for (const auto& t : *tasks) {
        out << "task " << (t.task >= 0 ? std::to_string(t.task) : std::string("-")) << " (job " << t.job_id << "): " << t.state
            << " exit " << t.exit_code << ":" << t.exit_signal << " restarts " << t.restarts;
        if (!t.reason.empty() && t.reason != "None") out << " reason " << t.reason;
        out << "\n";
        if (t.state != "COMPLETED" && t.state != "PENDING" && t.state != "RUNNING") ++failed_tasks;
    }
    std::vector<int> missing;
    for (int f : o.frames) {
        auto p = expand_frame_pattern(o.output_pattern.string(), f);
        std::error_code ec;
        if (!p || !std::filesystem::is_regular_file(*p, ec)) missing.push_back(f);
    }
    out << "frames: " << (o.frames.size() - missing.size()) << "/" << o.frames.size() << " written";
    if (!missing.empty()) out << ", missing " << format_frame_spec(missing);
    if (failed_tasks) out << "; " << failed_tasks << " task" << (failed_tasks == 1 ? "" : "s") << " not completed";
    if (timed_out) out << "; timed out after " << o.timeout_seconds << " s, job still active";
    out << std::endl;
    if (timed_out) return 75;
    return missing.empty() ? 0 : 1;
}

}  // namespace md3r
