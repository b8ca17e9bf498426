// renderer/farm/batch_runner.cpp — the batch frame loop (see batch_runner.h for the contract).
#include "renderer/farm/batch_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <future>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>

#include "renderer/farm/farm_env.h"
#include "renderer/output/atomic_file.h"

namespace md3r {
namespace {

namespace fs = std::filesystem;

std::atomic<bool>* g_cancel = nullptr;
volatile sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int sig) {
    if (g_signal != 0) _exit(128 + sig);  // second signal: stop now (atomic writes leave no partial frame)
    g_signal = sig;
    if (g_cancel) g_cancel->store(true);
}

// Installs SIGINT/SIGTERM handlers for the lifetime of the object.
class SignalScope {
public:
    SignalScope(bool install, std::atomic<bool>* flag) : installed_(install) {
        g_signal = 0;
        g_cancel = flag;
        if (!installed_) return;
        struct sigaction sa {};
        sa.sa_handler = on_stop_signal;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGINT, &sa, &old_int_);
        sigaction(SIGTERM, &sa, &old_term_);
    }
    ~SignalScope() {
        if (installed_) {
            sigaction(SIGINT, &old_int_, nullptr);
            sigaction(SIGTERM, &old_term_, nullptr);
        }
        g_cancel = nullptr;
    }
    SignalScope(const SignalScope&) = delete;
    SignalScope& operator=(const SignalScope&) = delete;

private:
    bool installed_;
    struct sigaction old_int_ {}, old_term_ {};
};

std::string fixed(double v, int digits) {
    if (!std::isfinite(v)) v = 0.0;
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return b;
}

bool all_exist(const std::vector<fs::path>& paths) {
    if (paths.empty()) return false;
    std::error_code ec;
    for (const auto& p : paths)
        if (!fs::is_regular_file(p, ec)) return false;
    return true;
}

}  // namespace

Expected<void> check_output_folders(const std::vector<fs::path>& outs) {
    std::set<fs::path> dirs;
    for (const auto& p : outs) dirs.insert(p.has_parent_path() ? p.parent_path() : fs::path("."));
    for (const auto& d : dirs) {
        const SourceLoc loc{d.string()};
        std::error_code ec;
        fs::create_directories(d, ec);
        if (ec) return fail(Error::os(loc, "cannot create output directory", ec.value()));
        if (::access(d.c_str(), W_OK | X_OK) != 0) return fail(Error::os(loc, "output directory is not writable", errno));
        const fs::path probe = d / (".md3render-probe." + std::to_string(::getpid()));
        const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
        if (fd < 0 && errno != EEXIST) return fail(Error::os(loc, "output directory is not writable", errno));
        if (fd >= 0) {
            ::close(fd);
            ::unlink(probe.c_str());
        }
    }
    return {};
}

Error transient_error(Error e) {
    if (e.message.rfind(kTransientPrefix, 0) != 0) e.message = kTransientPrefix + e.message;
    e.kind = ErrorKind::Transient;
    return e;
}

bool is_transient_error(const Error& e) { return e.transient(); }

namespace {
// " (transient)" / " (internal error)" after "FAILED"; nothing for bad input or a failed OS call,
// whose messages say what to fix.
std::string failure_label(const Error& e) {
    if (e.kind == ErrorKind::Transient || e.kind == ErrorKind::Internal) return std::string(" (") + kind_name(e.kind) + ")";
    return "";
}
}  // namespace

double peak_rss_mb() {
    struct rusage ru {};
    if (getrusage(RUSAGE_SELF, &ru) != 0) return 0.0;
    return static_cast<double>(ru.ru_maxrss) / 1024.0;  // Linux: KiB
}

double process_cpu_seconds() {
    struct rusage ru {};
    if (getrusage(RUSAGE_SELF, &ru) != 0) return 0.0;
    auto tv = [](const timeval& t) { return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6; };
    return tv(ru.ru_utime) + tv(ru.ru_stime);
}

std::string utc_now_iso8601() {
    const std::time_t t = std::time(nullptr);
    std::tm tm {};
    gmtime_r(&t, &tm);
    char b[32];
    std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return b;
}

std::string frame_stats_json(int frame, double seconds, const FrameJobResult& r, double rss_mb, const std::string& host,
                             int exit_status, const std::string& error, const FrameSidecarInfo& info) {
    Json j = {{"frame", frame},
              {"seconds", json_round(seconds, 4)},
              {"render_seconds", json_round(r.seconds, 4)},
              {"spp", r.spp},
              {"rays", r.rays},
              {"mrays_per_s", json_round(r.mrays_per_s, 3)},
              {"rejected_samples", r.rejected_samples},
              {"peak_rss_mb", json_round(rss_mb, 1)},
              {"host", host},
              {"cpu_seconds", json_round(info.cpu_seconds, 3)},
              {"mean_spp", json_round(r.mean_spp, 2)},
              {"pose_ms", json_round(r.pose_ms, 3)},
              {"bvh_ms", json_round(r.bvh_ms, 3)},
              {"date", info.date},
              {"exr", info.exr}};
    if (!info.preview.empty()) j["preview"] = info.preview;
    if (info.job.is_object())
        for (const auto& [key, value] : info.job.items()) j[key] = value;
    j["exit"] = exit_status;
    if (!error.empty()) j["error"] = error;
    return json_text(j, 2) + "\n";
}

std::string format_eta(double seconds) {
    if (!(seconds >= 0.0) || !std::isfinite(seconds) || seconds > 1e8) return "-";
    const long long s = std::llround(seconds);
    char b[32];
    if (s >= 3600) std::snprintf(b, sizeof b, "%lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
    else std::snprintf(b, sizeof b, "%lld:%02lld", s / 60, s % 60);
    return b;
}

int run_batch(const BatchOptions& opt, const FrameRenderFn& render) {
    return run_batch(opt, FrameRenderProgressFn([&render](int frame, const std::atomic<bool>& cancel, const FrameProgressFn&) {
                         return render(frame, cancel);
                     }));
}

namespace {

using steady = std::chrono::steady_clock;

// Removes stale temp files of dead writers in every output folder of the batch.
void clean_stale_temps(const BatchOptions& opt, std::ostream& log) {
    std::set<fs::path> dirs;
    for (int f : opt.frames)
        for (const auto& p : opt.outputs_of ? opt.outputs_of(f) : std::vector<fs::path>{})
            dirs.insert(p.has_parent_path() ? p.parent_path() : fs::path("."));
    for (const auto& d : dirs) {
        std::error_code ec;
        if (!fs::is_directory(d, ec)) continue;
        if (size_t n = clean_stale_temp_files(d, "*"))
            log << "removed " << n << " stale temp file" << (n == 1 ? "" : "s") << " in " << d.string() << std::endl;
    }
}

// The batch's progress output: "Progress: N%" / ALF_PROGRESS lines (farm logs) and the terminal bar
// with frame and batch ETAs.
class BatchProgress {
public:
    BatchProgress(std::ostream& log, bool lines, bool bar, size_t total) : log_(log), lines_(lines), bar_(bar), total_(total) {}

    size_t done = 0;     // frames processed (any outcome)
    size_t written = 0;  // frames rendered or skipped

    void clear_bar() {
        if (bar_) log_ << "\r\033[K";
    }
    void frame_started(int frame) {
        frame_start_ = steady::now();
        fraction_ = 0.0;
        label_ = "frame " + std::to_string(frame);
    }
    void frame_ended() {
        fraction_ = 0.0;
        label_.clear();
        clear_bar();
    }
    void frame_rendered(double seconds) {
        ++rendered_;
        work_seconds_ += seconds;
    }
    void report();
    // Inside a frame: redraw the bar at most 10 times a second, print log lines per whole percent.
    void frame_progress(uint64_t d, uint64_t t) {
        fraction_ = t == 0 ? 0.0 : std::clamp(static_cast<double>(d) / static_cast<double>(t), 0.0, 1.0);
        const auto now = steady::now();
        if ((bar_ && now - last_bar_ > std::chrono::milliseconds(100)) || (lines_ && percent() != last_pct_)) {
            last_bar_ = now;
            report();
        }
    }

private:
    int percent() const {
        const double work = static_cast<double>(written) + fraction_;
        return total_ == 0 ? 100 : static_cast<int>(work * 100.0 / static_cast<double>(total_));
    }
    void draw_bar(int pct);

    std::ostream& log_;
    bool lines_, bar_;
    size_t total_;
    double fraction_ = 0.0;
    steady::time_point frame_start_ = steady::now(), last_bar_{};
    double work_seconds_ = 0.0;  // wall time of rendered frames, for the batch ETA
    int rendered_ = 0;
    int last_pct_ = -1;
    std::string label_;  // "frame 12" while one is in flight
};

void BatchProgress::report() {
    const int pct = percent();
    if (lines_ && pct != last_pct_) {
        log_ << "Progress: " << pct << "%" << std::endl;
        log_ << "ALF_PROGRESS " << pct << "%" << std::endl;
    }
    if (bar_) draw_bar(pct);
    last_pct_ = pct;
}

void BatchProgress::draw_bar(int pct) {
    const double in_frame = std::chrono::duration<double>(steady::now() - frame_start_).count();
    // Seconds per frame: finished frames, else the frame in flight extrapolated.
    const double per_frame = rendered_ > 0        ? work_seconds_ / rendered_
                             : fraction_ > 0.01 ? in_frame / fraction_
                                                : -1.0;
    const double frame_eta = fraction_ > 0.01 ? in_frame / fraction_ * (1.0 - fraction_) : -1.0;
    const double left = static_cast<double>(total_ - done) - fraction_;
    const double batch_eta = per_frame >= 0 ? per_frame * left : -1.0;
    const int width = 30, fill = std::clamp(pct, 0, 100) * width / 100;
    log_ << "\r[" << std::string(fill, '=') << std::string(width - fill, ' ') << "] " << done << "/" << total_ << " frames "
         << pct << "%";
    if (!label_.empty()) log_ << " | " << label_ << " " << static_cast<int>(fraction_ * 100.0) << "% ETA " << format_eta(frame_eta);
    log_ << " | batch ETA " << format_eta(batch_eta) << "\033[K" << std::flush;
}

// The stats sidecar next to the EXR; an error names the sidecar's final path and the OS reason.
Expected<void> write_sidecar(const BatchOptions& opt, const std::string& host, const std::vector<fs::path>& outs, int frame,
                             double secs, const FrameJobResult& r, int status, const std::string& msg, double cpu) {
    if (!opt.stats_sidecar || outs.empty()) return {};
    fs::path side = outs[0];
    side += ".json";
    FrameSidecarInfo info{cpu, utc_now_iso8601(), outs[0].string(), outs.size() > 1 ? outs[1].string() : "", opt.sidecar_job};
    const std::string text = frame_stats_json(frame, secs, r, peak_rss_mb(), host, status, msg, info);
    return write_file_atomic(side, [&](const fs::path& tmp) -> Expected<void> {
        const SourceLoc loc{side.string()};
        FILE* f = std::fopen(tmp.c_str(), "wb");
        if (!f) return fail(Error::os(loc, "cannot open " + tmp.string(), errno));
        const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
        const int write_errno = ok ? 0 : errno;
        if (std::fclose(f) != 0 || !ok) return fail(Error::os(loc, "write failed", write_errno ? write_errno : errno));
        return {};
    });
}

// One frame's render, exceptions turned into errors.
Expected<FrameJobResult> guarded_render(const FrameRenderProgressFn& render, int frame, const std::atomic<bool>& cancel,
                                        const FrameProgressFn& progress) {
    try {
        return render(frame, cancel, progress);
    } catch (const std::exception& ex) {
        return fail(SourceLoc{}, std::string("exception: ") + ex.what());
    } catch (...) {
        return fail(SourceLoc{}, "unknown exception");
    }
}

// A deferred write (FrameJobResult::write_outputs), exceptions turned into errors.
Expected<void> guarded_write(const std::function<Expected<void>()>& write) {
    try {
        return write();
    } catch (const std::exception& ex) {
        return fail(SourceLoc{}, std::string("exception while writing: ") + ex.what());
    } catch (...) {
        return fail(SourceLoc{}, "unknown exception while writing");
    }
}

// The batch's exit status (docs/farm.md): signal, hard failure, transient failure, missing frames.
int batch_status(const BatchSummary& sum, size_t total, bool cancelled, bool hard_failure, bool transient) {
    if (cancelled) return g_signal != 0 ? 128 + g_signal : 130;
    if (hard_failure) return 1;
    if (transient) return 75;
    if (static_cast<size_t>(sum.rendered + sum.skipped) != total) return 1;
    return 0;
}

void print_summary(std::ostream& log, const BatchSummary& sum, size_t total, double render_secs, uint64_t rays, bool cancelled) {
    const int missing = static_cast<int>(total) - sum.rendered - sum.skipped;
    log << "Summary: " << total << " frames requested, " << sum.rendered << " rendered, " << sum.skipped << " skipped, " << missing
        << " not written; " << fixed(sum.total_seconds, 2) << " s total";
    if (sum.rendered > 0)
        log << ", " << fixed(render_secs / sum.rendered, 3) << " s/frame, "
            << fixed(render_secs > 0 ? static_cast<double>(rays) / 1e6 / render_secs : 0.0, 2) << " Mrays/s";
    log << "; exit " << sum.exit_status;
    if (cancelled) log << " (stopped by " << (g_signal == SIGTERM ? "SIGTERM" : g_signal == SIGINT ? "SIGINT" : "request") << ")";
    log << std::endl;
}

// One run_batch call: its streams, progress and counters, and what each frame's outcome does to them.
class BatchRun {
public:
    BatchRun(const BatchOptions& opt, const FrameRenderProgressFn& render, std::atomic<bool>& cancel, bool tty)
        : opt_(opt),
          render_(render),
          cancel_(cancel),
          log_(opt.log ? *opt.log : std::cout),
          err_(opt.err ? *opt.err : std::cerr),
          host_(opt.host.empty() ? host_name() : opt.host),
          total_(opt.frames.size()),
          progress_(log_, opt.progress_lines.value_or(!tty), opt.progress_bar.value_or(tty), total_) {}

    int run();

private:
    // A rendered frame whose outputs a thread of its own is writing while the next frame renders.
    struct PendingWrite {
        FrameOutcome oc;
        std::vector<fs::path> outs;
        std::string count, main_out;
        FrameJobResult res;
        double secs = 0.0, cpu = 0.0;  // the frame's wall and CPU time until its write was handed off
        std::future<Expected<void>> written;
    };

    // Returns false when the batch stops after this frame.
    bool process_frame(size_t idx);
    // Renders the frame; true when its outcome is settled (false: its outputs are being written).
    bool render_one(FrameOutcome& oc, const std::vector<fs::path>& outs, const std::string& count, const std::string& main_out);
    void hand_off_write(const FrameOutcome& oc, const std::vector<fs::path>& outs, const std::string& count,
                        const std::string& main_out, FrameJobResult res, double secs, double cpu);
    // Waits for the pending write (if any), then settles that frame like a synchronous one.
    void settle_pending_write();
    // `written`: r's error, if any, is the frame's write's (a failure even when a stop was asked for).
    void conclude_frame(FrameOutcome& oc, Expected<FrameJobResult> r, const std::vector<fs::path>& outs,
                        const std::string& count, const std::string& main_out, double secs, double cpu,
                        bool written = false);
    void record_rendered(FrameOutcome& oc, const FrameJobResult& res, double secs, const std::string& count,
                         const std::string& main_out);
    void record_failure(FrameOutcome& oc, const Error& e);
    void finish_frame(const FrameOutcome& oc);
    bool stopping_after_failure() const { return (hard_failure_ || transient_) && !opt_.keep_going; }

    std::optional<PendingWrite> pending_;

    const BatchOptions& opt_;
    const FrameRenderProgressFn& render_;
    std::atomic<bool>& cancel_;
    std::ostream& log_;
    std::ostream& err_;
    const std::string host_;
    const size_t total_;
    BatchProgress progress_;
    BatchSummary sum_;
    double render_secs_ = 0.0;
    uint64_t rays_ = 0;
    bool hard_failure_ = false, transient_ = false, cancelled_ = false;
};

int BatchRun::run() {
    if (opt_.clean_stale_temps) clean_stale_temps(opt_, log_);
    progress_.report();
    const auto batch_start = steady::now();
    for (size_t idx = 0; idx < total_; ++idx) {
        if (cancel_.load()) {
            cancelled_ = true;
            break;
        }
        if (!process_frame(idx)) break;
    }
    settle_pending_write();  // the last frame's outputs (also after a stop: the frame was rendered)
    sum_.total_seconds = std::chrono::duration<double>(steady::now() - batch_start).count();
    for (size_t i = sum_.frames.size(); i < total_; ++i)
        sum_.frames.push_back(FrameOutcome{opt_.frames[i], FrameOutcome::State::Pending, 0.0, {}});
    const int status = batch_status(sum_, total_, cancelled_, hard_failure_, transient_);
    sum_.exit_status = status;
    progress_.clear_bar();
    print_summary(log_, sum_, total_, render_secs_, rays_, cancelled_);
    if (opt_.summary) *opt_.summary = std::move(sum_);
    return status;
}

bool BatchRun::process_frame(size_t idx) {
    FrameOutcome oc;
    oc.frame = opt_.frames[idx];
    const auto outs = opt_.outputs_of ? opt_.outputs_of(oc.frame) : std::vector<fs::path>{};
    const std::string main_out = outs.empty() ? std::string("-") : outs[0].string();
    std::string count = "(";
    count += std::to_string(idx + 1);
    count += '/';
    count += std::to_string(total_);
    count += ')';
    // Complete = every output and, when sidecars are written, the sidecar too: a batch killed
    // between the EXR's rename and its sidecar's redoes that frame rather than skip it unstated.
    std::vector<fs::path> complete = outs;
    if (opt_.stats_sidecar && !outs.empty()) complete.push_back(fs::path(outs[0]) += ".json");
    if (opt_.skip_existing && all_exist(complete)) {
        progress_.clear_bar();
        log_ << "frame " << oc.frame << " skipped, exists " << count << ": " << main_out << std::endl;
        oc.state = FrameOutcome::State::Skipped;
        ++sum_.skipped;
        ++progress_.written;
        finish_frame(oc);
        return true;
    }
    if (opt_.check_writable && !outs.empty()) {
        if (auto checked = check_output_folders(outs); !checked) {
            progress_.clear_bar();
            record_failure(oc, checked.error());
            finish_frame(oc);
            return opt_.keep_going;
        }
    }
    if (render_one(oc, outs, count, main_out)) finish_frame(oc);
    if (cancelled_ || cancel_.load()) {
        cancelled_ = true;
        return false;
    }
    return !(hard_failure_ || transient_) || opt_.keep_going;
}

bool BatchRun::render_one(FrameOutcome& oc, const std::vector<fs::path>& outs, const std::string& count,
                          const std::string& main_out) {
    const int frame = oc.frame;
    progress_.clear_bar();
    log_ << "frame " << frame << " start " << count << std::endl;
    const auto t0 = steady::now();
    const double cpu0 = process_cpu_seconds();
    progress_.frame_started(frame);
    const FrameProgressFn on_progress = [this](uint64_t d, uint64_t t) { progress_.frame_progress(d, t); };
    Expected<FrameJobResult> r = guarded_render(render_, frame, cancel_, on_progress);
    const double secs = std::chrono::duration<double>(steady::now() - t0).count();
    const double cpu = process_cpu_seconds() - cpu0;
    oc.seconds = secs;
    progress_.frame_ended();
    settle_pending_write();  // the previous frame's outputs, written while this one rendered
    if (r && r->write_outputs) {
        if (stopping_after_failure()) {  // the previous frame failed to write: the batch stops here
            err_ << "md3render: frame " << frame << " not written (an earlier frame failed)" << std::endl;
            return true;
        }
        hand_off_write(oc, outs, count, main_out, std::move(*r), secs, cpu);
        return false;
    }
    conclude_frame(oc, std::move(r), outs, count, main_out, secs, cpu);
    return true;
}

void BatchRun::hand_off_write(const FrameOutcome& oc, const std::vector<fs::path>& outs, const std::string& count,
                              const std::string& main_out, FrameJobResult res, double secs, double cpu) {
    PendingWrite p{oc, outs, count, main_out, std::move(res), secs, cpu, {}};
    p.written = std::async(std::launch::async, [write = std::move(p.res.write_outputs)] { return guarded_write(write); });
    pending_ = std::move(p);
}

void BatchRun::settle_pending_write() {
    if (!pending_) return;
    PendingWrite p = std::move(*pending_);
    pending_.reset();
    // The time spent waiting here is the part of the write the next render did not hide: it is this
    // frame's, so the frames' seconds still add up to the batch's wall time.
    const auto t0 = steady::now();
    const double cpu0 = process_cpu_seconds();
    Expected<void> written = p.written.get();
    p.secs += std::chrono::duration<double>(steady::now() - t0).count();
    p.cpu += process_cpu_seconds() - cpu0;
    p.oc.seconds = p.secs;
    Expected<FrameJobResult> r = written ? Expected<FrameJobResult>(std::move(p.res)) : Expected<FrameJobResult>(fail(written.error()));
    conclude_frame(p.oc, std::move(r), p.outs, p.count, p.main_out, p.secs, p.cpu, true);
    finish_frame(p.oc);
}

// A frame whose render (and write) returned: its sidecar, then its outcome recorded.
void BatchRun::conclude_frame(FrameOutcome& oc, Expected<FrameJobResult> r, const std::vector<fs::path>& outs,
                              const std::string& count, const std::string& main_out, double secs, double cpu,
                              bool written) {
    const int frame = oc.frame;
    if (r) {
        FrameJobResult& res = *r;
        if (res.mrays_per_s <= 0.0 && res.rays > 0 && (res.seconds > 0 || secs > 0))
            res.mrays_per_s = static_cast<double>(res.rays) / 1e6 / (res.seconds > 0 ? res.seconds : secs);
        // A frame is its outputs plus its stats: when the sidecar cannot be written (disk full), the
        // outputs are removed and the frame fails with the sidecar's error, so --resume redoes it.
        if (auto side = write_sidecar(opt_, host_, outs, frame, secs, res, 0, {}, cpu); !side) {
            std::error_code ignore;
            for (const auto& p : outs) fs::remove(p, ignore);
            Error e = side.error();
            e.message = "stats sidecar: " + e.message + " (the frame's outputs were removed)";
            r = fail(std::move(e));
        }
    }
    if (r) {
        record_rendered(oc, *r, secs, count, main_out);
    } else if (cancel_.load() && !written) {
        err_ << "md3render: frame " << frame << " abandoned (stop requested): " << r.error().str() << std::endl;
        oc.state = FrameOutcome::State::Cancelled;
        oc.error = r.error().str();
        cancelled_ = true;
    } else {
        record_failure(oc, r.error());
        const int status = r.error().transient() ? 75 : 1;
        if (auto side = write_sidecar(opt_, host_, outs, frame, secs, FrameJobResult{}, status, oc.error, cpu); !side)
            err_ << "md3render: frame " << frame << ": stats sidecar: " << side.error().str() << std::endl;
    }
}

void BatchRun::record_rendered(FrameOutcome& oc, const FrameJobResult& res, double secs, const std::string& count,
                               const std::string& main_out) {
    render_secs_ += res.seconds > 0 ? res.seconds : secs;
    rays_ += res.rays;
    log_ << "frame " << oc.frame << " end " << fixed(secs, 3) << " s " << fixed(res.mrays_per_s, 2) << " Mrays/s " << count
         << ": " << main_out << std::endl;
    if (res.rejected_samples > 0)
        log_ << "frame " << oc.frame << " warning: " << res.rejected_samples
             << " samples had a NaN/Inf radiance and were dropped to zero" << std::endl;
    oc.state = FrameOutcome::State::Rendered;
    ++sum_.rendered;
    ++progress_.written;
    progress_.frame_rendered(secs);
}

// A frame that failed (its outputs not written): the error line, its state by the error's kind.
void BatchRun::record_failure(FrameOutcome& oc, const Error& e) {
    const bool tr = is_transient_error(e);
    err_ << "md3render: frame " << oc.frame << " FAILED" << failure_label(e) << ": " << e.str() << std::endl;
    oc.state = tr ? FrameOutcome::State::Transient : FrameOutcome::State::Failed;
    oc.error = e.str();
    (tr ? transient_ : hard_failure_) = true;
    ++sum_.failed;
}

void BatchRun::finish_frame(const FrameOutcome& oc) {
    sum_.frames.push_back(oc);
    ++progress_.done;
    progress_.report();
}

}  // namespace

int run_batch(const BatchOptions& opt, const FrameRenderProgressFn& render) {
    std::atomic<bool> own_cancel{false};
    std::atomic<bool>* cancel = opt.cancel ? opt.cancel : &own_cancel;
    SignalScope signals(opt.install_signal_handlers, cancel);
    return BatchRun(opt, render, *cancel, ::isatty(STDOUT_FILENO) == 1).run();
}

}  // namespace md3r
