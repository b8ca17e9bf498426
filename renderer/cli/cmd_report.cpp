// renderer/cli/cmd_report.cpp — `md3render report OUTPUT_PATTERN_OR_FOLDER --out report.html [--frames SPEC]`:
// one self-contained HTML page of a batch from its outputs and stats sidecars (docs/farm.md).
#include <iostream>

#include "renderer/cli/command_registry.h"
#include "renderer/farm/batch_report.h"
#include "renderer/farm/frame_range.h"
#include "renderer/farm/report_html.h"

namespace md3r::cli {

namespace {

struct ReportArgs {
    std::string input, out, frames;
    int thumb_width = 160;
};

int run_report(const ReportArgs& a) {
    std::optional<std::vector<int>> frames;
    if (!a.frames.empty()) {
        auto f = parse_frame_spec(a.frames);
        if (!f) { std::cerr << "md3render report: --frames: " << f.error().str() << "\n"; return kExitUsage; }
        frames = *f;
    }
    auto report = load_batch_report(a.input, frames);
    if (!report) { std::cerr << "md3render report: " << report.error().str() << "\n"; return kExitUsage; }
    ReportHtmlOptions opt;
    opt.thumb_width = a.thumb_width;
    if (auto w = write_report_html(*report, a.out, opt); !w) {
        std::cerr << "md3render report: " << w.error().str() << "\n";
        return w.error().transient() ? kExitTransient : kExitRenderError;
    }
    std::cout << "wrote " << a.out << ": " << report->requested << " frames requested, " << report->rendered << " rendered, "
              << report->failed << " failed, " << report->missing << " missing" << std::endl;
    return kExitOk;
}

}  // namespace

void add_report_command(CLI::App& root, std::vector<Command>& out) {
    auto args = std::make_shared<ReportArgs>();
    CLI::App* app = root.add_subcommand("report", "Self-contained HTML page of a batch: summary, thumbnails, per-frame plots");
    app->add_option("input", args->input, "EXR output pattern ('out/shot.####.exr'), a still's EXR, or the output folder")->required();
    app->add_option("--out", args->out, "HTML file to write")->required();
    app->add_option("--frames", args->frames, "Frames the batch requested (default: recorded in the sidecars, plus those on disk)");
    app->add_option("--thumb-width", args->thumb_width, "Thumbnail width in pixels")->check(CLI::Range(16, 1024));
    out.push_back({app, [args] { return run_report(*args); }});
}

}  // namespace md3r::cli
