// renderer/farm/batch_runner.h — the frame loop a farm task runs: skip existing frames, render each
// frame through a callback, per-frame log lines, parsable progress, JSON stats sidecars, signal-driven
// cancel and the exit status farms act on.
//
// Exit status of run_batch:
//   0   every requested frame was written (or already existed with skip_existing)
//   1   a frame failed to render/write (the loop stops at the first failure unless keep_going)
//   75  transient trouble only (EX_TEMPFAIL: disk full, over quota, stale NFS handle: an Error of kind
//       Transient); Slurm's RequeueExit=75 requeues such a task. A hard failure (1) wins over 75.
//       Permission errors (EACCES, EPERM, EROFS) are permanent: requeueing cannot fix them.
//   130 / 143  stopped by SIGINT / SIGTERM (128 + signal) after the frame in flight finished or
//       abandoned itself (the callback sees `cancel`) and the outputs being written were written. A
//       second signal exits at once (128 + signal); atomic writes still leave no partial frame, only
//       a temp file cleaned at the next start.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "loaders/base/expected.h"
#include "renderer/core/json.h"

namespace md3r {

struct FrameJobResult {
    double seconds = 0.0;  // render time reported by the renderer (0: the runner's wall time is used)
    int spp = 0;
    uint64_t rays = 0;
    double mrays_per_s = 0.0;
    uint64_t rejected_samples = 0;  // NaN/Inf camera samples (renderer/integrator/render_scene.h)
    double mean_spp = 0.0;          // camera samples per pixel traced (< spp with adaptive sampling; 0: unknown)
    double pose_ms = 0.0;           // posing every character for the frame (all time samples), ms
    double bvh_ms = 0.0;            // the accel's per-frame commit (BVH refit or build), ms
    // The frame's outputs still to write (atomically), or empty when the callback wrote them. The
    // runner calls it on a thread of its own while the next frame renders (encoding off the critical
    // path), then writes the sidecar: the frame counts as rendered only once both succeeded. It must
    // own what it writes (the next frame's render does not wait for it).
    std::function<Expected<void>()> write_outputs;
};

// Renders one frame and writes its outputs atomically, itself or through write_outputs (above);
// returns an Error on failure. It should poll `cancel` (set by SIGINT/SIGTERM) and may return early
// with an error when it is set.
using FrameRenderFn = std::function<Expected<FrameJobResult>(int frame, const std::atomic<bool>& cancel)>;
// Progress inside the frame in flight (samples or tiles done of total); may be called from any one
// thread at a time (the integrator serialises its callback).
using FrameProgressFn = std::function<void(uint64_t done, uint64_t total)>;
using FrameRenderProgressFn =
    std::function<Expected<FrameJobResult>(int frame, const std::atomic<bool>& cancel, const FrameProgressFn& progress)>;

// Transient errors (exit 75) are those of kind ErrorKind::Transient (loaders/base/error.h), never
// decided from the message text. transient_error marks one (and prefixes "transient: " for the log).
inline constexpr const char* kTransientPrefix = "transient: ";
Error transient_error(Error e);  // idempotent
bool is_transient_error(const Error& e);

// Creates the folder of every output and checks it is writable (with a probe file: access() says yes
// to root on a read-only mount). Errors name the folder and strerror; kind System or Transient.
Expected<void> check_output_folders(const std::vector<std::filesystem::path>& outputs);

struct FrameOutcome {
    enum class State { Pending, Rendered, Skipped, Failed, Transient, Cancelled };
    int frame = 0;
    State state = State::Pending;
    double seconds = 0.0;
    std::string error;
};

struct BatchSummary {
    std::vector<FrameOutcome> frames;
    int rendered = 0, skipped = 0, failed = 0;
    double total_seconds = 0.0;
    int exit_status = 0;
};

struct BatchOptions {
    std::vector<int> frames;                                             // in render order
    std::function<std::vector<std::filesystem::path>(int)> outputs_of;  // final files of a frame; [0] is the EXR
    bool skip_existing = false;          // --skip-existing / --resume: skip frames whose outputs (and sidecar, if written) all exist
    std::optional<bool> progress_lines;  // "Progress: NN%" + "ALF_PROGRESS NN%"; default: stdout is not a TTY
    std::optional<bool> progress_bar;    // '\r' bar on the log stream; default: stdout is a TTY
    std::ostream* log = nullptr;         // per-frame lines, progress, summary (default std::cout); flushed per line
    std::ostream* err = nullptr;         // errors (default std::cerr)
    bool stats_sidecar = true;           // "<outputs_of(f)[0]>.json" per rendered/failed frame
    bool clean_stale_temps = true;       // remove dead writers' temp files in the output folders first
    bool check_writable = true;          // before rendering: output folders creatable and writable, else 1 (75 if transient)
    bool keep_going = false;             // render the remaining frames after a failed one
    bool install_signal_handlers = true; // SIGINT/SIGTERM set the cancel flag (restored on return)
    std::atomic<bool>* cancel = nullptr; // optional external cancel flag (tests, embedding)
    std::string host;                    // for the sidecar; default host_name()
    Json sidecar_job = Json::object();   // extra members for every sidecar (the job: scene, command, settings)
    BatchSummary* summary = nullptr;     // optional detailed outcome
};

// Progress counts written frames (rendered or skipped) plus the fraction of the frame in flight; a
// failed frame adds nothing, so after a failure the percentage stays what was really written. On a
// terminal the bar shows it live with the frame's and the batch's ETA; in logs the "Progress: NN%"
// lines follow each whole percent.
int run_batch(const BatchOptions& options, const FrameRenderProgressFn& render);
int run_batch(const BatchOptions& options, const FrameRenderFn& render);  // no progress inside frames

// "1:05" / "1:02:03" for an ETA in seconds ("-" when unknown).
std::string format_eta(double seconds);

// Where and when a frame's sidecar was written, beside its stats.
struct FrameSidecarInfo {
    double cpu_seconds = 0.0;  // user + system CPU time of this process during the frame
    std::string date;          // UTC, ISO 8601 ("2026-12-18T09:20:00Z")
    std::string exr, preview;  // the frame's outputs (preview empty: none)
    Json job = Json::object(); // BatchOptions::sidecar_job
};

// The sidecar text run_batch writes (one JSON object, a member per line): frame, seconds,
// render_seconds, spp, rays, mrays_per_s, rejected_samples, peak_rss_mb, host, cpu_seconds, mean_spp,
// date, exr[, preview], the job members, exit[, error].
std::string frame_stats_json(int frame, double seconds, const FrameJobResult& r, double peak_rss_mb,
                             const std::string& host, int exit_status, const std::string& error,
                             const FrameSidecarInfo& info = {});

// User + system CPU seconds of this process so far (getrusage).
double process_cpu_seconds();
// Now in UTC as ISO 8601 with seconds ("2026-12-18T09:20:00Z").
std::string utc_now_iso8601();

// Peak resident set size of this process in MiB (getrusage ru_maxrss).
double peak_rss_mb();

}  // namespace md3r
