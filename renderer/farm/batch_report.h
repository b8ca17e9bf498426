// renderer/farm/batch_report.h — the model of a batch report: which frames a batch asked for, what each
// one's stats sidecar (`<frame>.exr.json`, written by run_batch) and the files on disk say, the
// counts (requested, rendered, failed, missing) and the medians and slowest frames. No HTML here
// (renderer/farm/report_html.h draws it).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "loaders/base/expected.h"

namespace md3r {

// A sidecar's members: the JSON text of numbers/booleans, the unescaped text of strings.
using SidecarFields = std::map<std::string, std::string>;

// Parses one flat JSON object of string, number, boolean and null members (what run_batch writes).
// Nested objects or arrays are an error.
Expected<SidecarFields> parse_sidecar(std::string_view json);

struct ReportFrame {
    enum class Status { Rendered, Failed, Missing };
    int frame = 0;
    Status status = Status::Missing;
    std::filesystem::path exr, preview;  // where the outputs are (or would be)
    bool exr_exists = false, preview_exists = false;
    bool has_stats = false;              // a readable sidecar
    double seconds = 0.0, render_seconds = 0.0, cpu_seconds = 0.0, mrays_per_s = 0.0, peak_rss_mb = 0.0;
    double spp = 0.0;                    // mean samples per pixel when recorded, else the spp setting
    uint64_t rays = 0;
    int exit = 0;
    std::string host, date, error;
};

// The job as its sidecars record it (the newest sidecar wins; empty/0 when never recorded).
struct ReportJob {
    std::string scene, command, version, first_date, last_date;
    std::set<int> recorded_frames;  // the union of every sidecar's "frames" (Slurm tasks record their chunk)
    std::string frames_spec;        // recorded_frames as a spec ("1-240")
    std::set<std::string> hosts;
    int width = 0, height = 0, spp = 0, time_samples = 0, max_depth = 0;
    std::optional<bool> adaptive;
};

// One metric over the rendered frames with stats: median (the lower middle value, so it is a real
// frame) and the slowest/largest frames, largest first.
struct MetricSummary {
    int count = 0;
    double median = 0.0;
    int median_frame = 0;
    std::vector<std::pair<int, double>> top;  // up to 3 (frame, value)
};

struct BatchReport {
    std::filesystem::path exr_pattern;   // as given (or found in a folder's sidecars)
    ReportJob job;
    std::vector<ReportFrame> frames;     // ascending frame number
    int requested = 0, rendered = 0, failed = 0, missing = 0;
    int rendered_without_stats = 0;      // EXR on disk but no sidecar (e.g. rendered before sidecars existed)
    std::optional<int> skipped;          // frames the last run skipped as existing: known only to that run
                                         // (render sets it; sidecars cannot tell, a skipped frame keeps its old one)
    double frame_seconds = 0.0, cpu_seconds = 0.0;  // sums over the frames with stats
    MetricSummary seconds, mrays_per_s, peak_rss_mb, spp;
    // While frames are missing: the time the missing ones would take at the batch's throughput so
    // far (rendered frames per wall-clock second from the first frame's start to the newest
    // sidecar's date, so parallel tasks count), and the UTC date that gives. Empty when nothing is
    // missing or no rendered frame is dated.
    std::optional<double> eta_seconds;
    std::string eta_date;
    const ReportFrame* find(int frame) const;
};

// Builds the report of an output pattern ("out/shot.####.exr", or one still "still.exr") or of a
// folder (the pattern is read from its newest sidecar's "exr_pattern"). Requested frames: `frames`
// when given, else the union of the sidecars' recorded "frames" spec and the frames on disk.
// Previews: the sidecar's "preview", else the job's "preview_pattern", else the EXR name with .png.
Expected<BatchReport> load_batch_report(const std::filesystem::path& pattern_or_folder,
                                        const std::optional<std::vector<int>>& frames = std::nullopt);

// Counts and metric summaries of `r.frames` (load_batch_report calls it; exposed for tests).
void summarise_report(BatchReport& r);

// Seconds since 1970 of a sidecar date ("2026-12-18T11:57:25Z"); empty when it is not one.
std::optional<int64_t> parse_utc_date(const std::string& date);

// The lower median of values and its index into values (values not empty).
std::pair<double, size_t> lower_median(const std::vector<double>& values);

}  // namespace md3r
