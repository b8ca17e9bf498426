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
#include <iostream>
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

std::string json_escape(const std::string& s) {
    std::string o;
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') {
            o += '\\';
            o += static_cast<char>(c);
        } else if (c < 0x20) {
            char b[8];
            std::snprintf(b, sizeof b, "\\u%04x", c);
            o += b;
        } else {
            o += static_cast<char>(c);
        }
    }
    return o;
}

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

namespace {
// `"key": ` built piece by piece (GCC 12 warns, falsely, with -Wrestrict on "\"" + s).
std::string json_key(const std::string& key) {
    std::string o = "\"";
    o += json_escape(key);
    o += "\": ";
    return o;
}
}  // namespace

std::string job_json_member(const std::string& key, const std::string& value) {
    std::string o = json_key(key);
    o += '"';
    o += json_escape(value);
    o += "\", ";
    return o;
}
std::string job_json_member(const std::string& key, double value) {
    std::string o = json_key(key);
    o += fixed(value, value == std::floor(value) ? 0 : 4);
    o += ", ";
    return o;
}
std::string job_json_member(const std::string& key, bool value) {
    std::string o = json_key(key);
    o += value ? "true, " : "false, ";
    return o;
}

std::string frame_stats_json(int frame, double seconds, const FrameJobResult& r, double rss_mb, const std::string& host,
                             int exit_status, const std::string& error, const FrameSidecarInfo& info) {
    std::ostringstream o;
    o << "{\"frame\": " << frame << ", \"seconds\": " << fixed(seconds, 4) << ", \"render_seconds\": " << fixed(r.seconds, 4)
      << ", \"spp\": " << r.spp << ", \"rays\": " << r.rays << ", \"mrays_per_s\": " << fixed(r.mrays_per_s, 3)
      << ", \"rejected_samples\": " << r.rejected_samples
      << ", \"peak_rss_mb\": " << fixed(rss_mb, 1) << ", \"host\": \"" << json_escape(host) << "\""
      << ", \"cpu_seconds\": " << fixed(info.cpu_seconds, 3) << ", \"mean_spp\": " << fixed(r.mean_spp, 2)
      << ", \"pose_ms\": " << fixed(r.pose_ms, 3) << ", \"bvh_ms\": " << fixed(r.bvh_ms, 3)
      << ", \"date\": \"" << json_escape(info.date) << "\", \"exr\": \"" << json_escape(info.exr) << "\", ";
    if (!info.preview.empty()) o << "\"preview\": \"" << json_escape(info.preview) << "\", ";
    o << info.job << "\"exit\": " << exit_status;
    if (!error.empty()) o << ", \"error\": \"" << json_escape(error) << "\"";
    o << "}\n";
    return o.str();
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

}  // namespace

int run_batch(const BatchOptions& opt, const FrameRenderProgressFn& render) {
    std::ostream& log = opt.log ? *opt.log : std::cout;
    std::ostream& err = opt.err ? *opt.err : std::cerr;
    const bool tty = ::isatty(STDOUT_FILENO) == 1;
    const bool progress_lines = opt.progress_lines.value_or(!tty);
    const bool progress_bar = opt.progress_bar.value_or(tty);
    const std::string host = opt.host.empty() ? host_name() : opt.host;
    std::atomic<bool> own_cancel{false};
    std::atomic<bool>* cancel = opt.cancel ? opt.cancel : &own_cancel;
    SignalScope signals(opt.install_signal_handlers, cancel);

    BatchSummary sum;
    const size_t total = opt.frames.size();
    auto outputs = [&](int f) { return opt.outputs_of ? opt.outputs_of(f) : std::vector<fs::path>{}; };

    if (opt.clean_stale_temps) clean_stale_temps(opt, log);
    BatchProgress progress(log, progress_lines, progress_bar, total);
    const FrameProgressFn on_frame_progress = [&progress](uint64_t d, uint64_t t) { progress.frame_progress(d, t); };

    progress.report();
    const auto batch_start = steady::now();
    double render_secs = 0.0;
    uint64_t rays = 0;
    bool hard_failure = false, transient = false, cancelled = false;

    for (size_t idx = 0; idx < total; ++idx) {
        const int frame = opt.frames[idx];
        FrameOutcome oc;
        oc.frame = frame;
        if (cancel->load()) {
            cancelled = true;
            break;
        }
        const auto outs = outputs(frame);
        const std::string main_out = outs.empty() ? std::string("-") : outs[0].string();
        std::string count = "(";
        count += std::to_string(idx + 1);
        count += '/';
        count += std::to_string(total);
        count += ')';
        // Complete = every output and, when sidecars are written, the sidecar too: a batch killed
        // between the EXR's rename and its sidecar's redoes that frame rather than skip it unstated.
        std::vector<fs::path> complete = outs;
        if (opt.stats_sidecar && !outs.empty()) complete.push_back(fs::path(outs[0]) += ".json");
        if (opt.skip_existing && all_exist(complete)) {
            progress.clear_bar();
            log << "frame " << frame << " skipped, exists " << count << ": " << main_out << std::endl;
            oc.state = FrameOutcome::State::Skipped;
            ++sum.skipped;
            sum.frames.push_back(oc);
            ++progress.done;
            ++progress.written;
            progress.report();
            continue;
        }
        if (opt.check_writable && !outs.empty()) {
            auto checked = check_output_folders(outs);
            if (!checked) {
                const std::string why = checked.error().str();
                const bool tr = is_transient_error(checked.error());
                progress.clear_bar();
                err << "md3render: frame " << frame << " FAILED" << (tr ? " (transient)" : "") << ": " << why << std::endl;
                oc.state = tr ? FrameOutcome::State::Transient : FrameOutcome::State::Failed;
                oc.error = why;
                (tr ? transient : hard_failure) = true;
                ++sum.failed;
                sum.frames.push_back(oc);
                ++progress.done;
                progress.report();
                if (!opt.keep_going) break;
                continue;
            }
        }
        progress.clear_bar();
        log << "frame " << frame << " start " << count << std::endl;
        const auto t0 = steady::now();
        const double cpu0 = process_cpu_seconds();
        progress.frame_started(frame);
        Expected<FrameJobResult> r = guarded_render(render, frame, *cancel, on_frame_progress);
        const double secs = std::chrono::duration<double>(steady::now() - t0).count();
        const double cpu = process_cpu_seconds() - cpu0;
        oc.seconds = secs;
        progress.frame_ended();
        if (r) {
            FrameJobResult& res = *r;
            if (res.mrays_per_s <= 0.0 && res.rays > 0 && (res.seconds > 0 || secs > 0))
                res.mrays_per_s = static_cast<double>(res.rays) / 1e6 / (res.seconds > 0 ? res.seconds : secs);
            // A frame is its outputs plus its stats: when the sidecar cannot be written (disk full), the
            // outputs are removed and the frame fails with the sidecar's error, so --resume redoes it.
            if (auto side = write_sidecar(opt, host, outs, frame, secs, res, 0, {}, cpu); !side) {
                std::error_code ignore;
                for (const auto& p : outs) fs::remove(p, ignore);
                Error e = side.error();
                e.message = "stats sidecar: " + e.message + " (the frame's outputs were removed)";
                r = fail(std::move(e));
            }
        }
        if (r) {
            const FrameJobResult& res = *r;
            render_secs += res.seconds > 0 ? res.seconds : secs;
            rays += res.rays;
            log << "frame " << frame << " end " << fixed(secs, 3) << " s " << fixed(res.mrays_per_s, 2) << " Mrays/s " << count
                << ": " << main_out << std::endl;
            if (res.rejected_samples > 0)
                log << "frame " << frame << " warning: " << res.rejected_samples
                    << " samples had a NaN/Inf radiance and were dropped to zero" << std::endl;
            oc.state = FrameOutcome::State::Rendered;
            ++sum.rendered;
            ++progress.written;
            progress.frame_rendered(secs);
        } else if (cancel->load()) {
            err << "md3render: frame " << frame << " abandoned (stop requested): " << r.error().str() << std::endl;
            oc.state = FrameOutcome::State::Cancelled;
            oc.error = r.error().str();
            cancelled = true;
        } else {
            const bool tr = is_transient_error(r.error());
            err << "md3render: frame " << frame << " FAILED" << (tr ? " (transient)" : "") << ": " << r.error().str() << std::endl;
            oc.state = tr ? FrameOutcome::State::Transient : FrameOutcome::State::Failed;
            oc.error = r.error().str();
            (tr ? transient : hard_failure) = true;
            ++sum.failed;
            if (auto side = write_sidecar(opt, host, outs, frame, secs, FrameJobResult{}, tr ? 75 : 1, oc.error, cpu); !side)
                err << "md3render: frame " << frame << ": stats sidecar: " << side.error().str() << std::endl;
        }
        sum.frames.push_back(oc);
        ++progress.done;
        progress.report();
        if (cancelled || cancel->load()) {
            cancelled = true;
            break;
        }
        if ((hard_failure || transient) && !opt.keep_going) break;
    }

    sum.total_seconds = std::chrono::duration<double>(steady::now() - batch_start).count();
    for (size_t i = sum.frames.size(); i < total; ++i) sum.frames.push_back(FrameOutcome{opt.frames[i], FrameOutcome::State::Pending, 0.0, {}});

    const int status = batch_status(sum, total, cancelled, hard_failure, transient);
    sum.exit_status = status;
    progress.clear_bar();
    print_summary(log, sum, total, render_secs, rays, cancelled);
    if (opt.summary) *opt.summary = std::move(sum);
    return status;
}

}  // namespace md3r
