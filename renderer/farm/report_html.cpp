// renderer/farm/report_html.cpp — drawing a BatchReport as HTML: header tables, the frame grid with
// embedded thumbnails, SVG bar plots (see report_html.h).
#include "renderer/farm/report_html.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "renderer/farm/batch_runner.h"
#include "renderer/output/atomic_file.h"
#include "renderer/output/contact_sheet.h"

namespace md3r {
namespace {

namespace fs = std::filesystem;

constexpr const char* kStyle = R"(body{font:14px/1.4 sans-serif;margin:1.5em;background:#fafafa;color:#222}
h1{font-size:1.4em}h2{font-size:1.15em;margin-top:1.6em}
table.kv td,table.kv th{padding:2px 10px 2px 0;text-align:left;vertical-align:top}
table.kv th{color:#555;font-weight:normal}
code{background:#eee;padding:0 3px}
.grid{display:flex;flex-wrap:wrap;gap:8px}
figure{margin:0;padding:4px;background:#fff;border:2px solid #ccc;width:min-content;min-width:10em}
figure.failed{border-color:#c00;background:#fee}figure.missing{border-color:#d80;background:#fff4e0}
figure img{display:block;min-width:64px;image-rendering:pixelated}
.tile{display:flex;align-items:center;justify-content:center;font-weight:bold;color:#900}
figcaption{font-size:12px;word-break:break-all}
.bad{color:#c00;font-weight:bold}
svg{background:#fff;border:1px solid #ccc;margin:4px 0}
)";

std::string fmt(double v, int digits) {
    if (!std::isfinite(v)) v = 0.0;
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return b;
}

std::string duration(double s) {
    return fmt(s, s < 10.0 ? 2 : 1) + " s" + (s >= 60.0 ? " (" + format_eta(s) + ")" : "");
}

const char* status_name(ReportFrame::Status s) {
    switch (s) {
        case ReportFrame::Status::Rendered: return "rendered";
        case ReportFrame::Status::Failed: return "failed";
        case ReportFrame::Status::Missing: return "missing";
    }
    return "?";
}

void row(std::ostringstream& o, const std::string& key, const std::string& value_html, const std::string& id = "") {
    o << "<tr><th>" << html_escape(key) << "</th><td" << (id.empty() ? "" : " id=\"" + id + "\"") << ">" << value_html
      << "</td></tr>\n";
}

std::string or_dash(const std::string& s) { return s.empty() ? "—" : html_escape(s); }
std::string or_dash(int v) { return v > 0 ? std::to_string(v) : "—"; }

void write_job(std::ostringstream& o, const BatchReport& r, const ReportHtmlOptions& opt) {
    const ReportJob& j = r.job;
    std::string hosts;
    for (const auto& h : j.hosts) hosts += (hosts.empty() ? "" : ", ") + h;
    std::string dates = j.first_date == j.last_date ? j.first_date : j.first_date + " – " + j.last_date;
    o << "<h2>Job</h2>\n<table class=\"kv\" id=\"job\">\n";
    row(o, "scene", "<code>" + or_dash(j.scene) + "</code>", "scene");
    row(o, "command", "<code>" + or_dash(j.command) + "</code>", "command");
    row(o, "host(s)", or_dash(hosts), "hosts");
    row(o, "date (frames written)", or_dash(dates), "date");
    row(o, "report generated", html_escape(opt.generated));
    row(o, "md3render version", or_dash(j.version), "version");
    row(o, "resolution", j.width > 0 ? std::to_string(j.width) + "×" + std::to_string(j.height) : "—", "resolution");
    row(o, "samples per pixel", or_dash(j.spp), "spp");
    row(o, "adaptive sampling", j.adaptive ? (*j.adaptive ? "on" : "off") : "—", "adaptive");
    row(o, "time samples", or_dash(j.time_samples), "time-samples");
    row(o, "bounces (max depth)", or_dash(j.max_depth), "bounces");
    row(o, "frames", or_dash(j.frames_spec), "frame-spec");
    row(o, "output pattern", "<code>" + html_escape(r.exr_pattern.string()) + "</code>");
    o << "</table>\n";
}

void write_summary(std::ostringstream& o, const BatchReport& r) {
    o << "<h2>Summary</h2>\n<table class=\"kv\" id=\"summary\">\n";
    row(o, "requested", std::to_string(r.requested), "requested");
    std::string rendered = std::to_string(r.rendered);
    if (r.rendered_without_stats > 0) rendered += " (" + std::to_string(r.rendered_without_stats) + " without stats)";
    row(o, "rendered", rendered, "rendered");
    if (r.skipped) row(o, "skipped (as existing, by the last run)", std::to_string(*r.skipped), "skipped");
    else row(o, "skipped", "not recorded by sidecars (a resumed frame keeps its earlier sidecar)", "skipped");
    row(o, "failed", r.failed ? "<span class=\"bad\">" + std::to_string(r.failed) + "</span>" : "0", "failed");
    row(o, "missing (not written)", std::to_string(r.missing), "missing");
    if (r.eta_seconds)
        row(o, "ETA of the missing frames (if the batch is still running)",
            duration(*r.eta_seconds) + " at this batch's pace, about " + r.eta_date, "eta");
    row(o, "total frame time", duration(r.frame_seconds), "total-time");
    row(o, "total CPU time", duration(r.cpu_seconds), "cpu-time");
    if (r.seconds.count > 0)
        row(o, "median frame", fmt(r.seconds.median, 2) + " s (frame " + std::to_string(r.seconds.median_frame) + ")", "median-seconds");
    o << "</table>\n";
    if (r.failed == 0) return;
    o << "<h2>Failed frames</h2>\n<ul id=\"failures\">\n";
    for (const auto& f : r.frames)
        if (f.status == ReportFrame::Status::Failed)
            o << "<li id=\"failure-" << f.frame << "\">frame " << f.frame << " (exit " << f.exit << "): <code>"
              << or_dash(f.error) << "</code></li>\n";
    o << "</ul>\n";
}

std::string link_to(const fs::path& target, const fs::path& page_dir) {
    if (page_dir.empty()) return target.string();
    const fs::path rel = fs::absolute(target).lexically_normal().lexically_relative(fs::absolute(page_dir).lexically_normal());
    return rel.empty() ? target.string() : rel.generic_string();
}

void write_frame(std::ostringstream& o, const ReportFrame& f, const ReportHtmlOptions& opt) {
    const char* st = status_name(f.status);
    o << "<figure class=\"frame " << st << "\" id=\"frame-" << f.frame << "\">";
    std::string img;
    if (f.preview_exists)
        if (auto png = thumbnail_png(f.preview, opt.thumb_width))
            img = "<img class=\"thumb\" src=\"data:image/png;base64," + base64(png->data(), png->size()) + "\" alt=\"frame " +
                  std::to_string(f.frame) + "\">";
    if (img.empty())
        img = "<div class=\"tile\" style=\"width:" + std::to_string(opt.thumb_width) + "px;height:" +
              std::to_string(opt.thumb_width * 9 / 16) + "px\">" + (f.status == ReportFrame::Status::Rendered ? "no preview" : st) +
              "</div>";
    if (f.preview_exists) o << "<a href=\"" << html_escape(link_to(f.preview, opt.page_dir)) << "\">" << img << "</a>";
    else o << img;
    o << "<figcaption>frame " << f.frame << " · <span class=\"status\">" << st << "</span><br>"
      << html_escape(f.exr.filename().string());
    if (f.has_stats && f.status == ReportFrame::Status::Rendered) o << "<br>" << fmt(f.seconds, 2) << " s";
    o << "</figcaption></figure>\n";
}

// One bar per frame with stats, the median as a dashed line; the top frames named underneath.
void write_plot(std::ostringstream& o, const BatchReport& r, const std::string& id, const std::string& title,
                const std::string& unit, const MetricSummary& m, double ReportFrame::*field, int digits) {
    o << "<h3>" << html_escape(title) << "</h3>\n";
    if (m.count == 0) {
        o << "<p id=\"" << id << "\">no rendered frame has stats</p>\n";
        return;
    }
    std::vector<const ReportFrame*> fr;
    for (const auto& f : r.frames)
        if (f.status == ReportFrame::Status::Rendered && f.has_stats) fr.push_back(&f);
    const int W = 640, H = 160, left = 50, bottom = 20, plot_w = W - left - 10, plot_h = H - bottom - 10;
    double vmax = 0.0;
    for (const auto* f : fr) vmax = std::max(vmax, f->*field);
    if (!(vmax > 0.0)) vmax = 1.0;
    const double bw = static_cast<double>(plot_w) / static_cast<double>(fr.size());
    o << "<svg id=\"" << id << "\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
      << "\" viewBox=\"0 0 " << W << " " << H << "\" role=\"img\">\n";
    o << "<text x=\"4\" y=\"14\" font-size=\"11\">" << fmt(vmax, digits) << " " << html_escape(unit) << "</text>\n";
    o << "<line x1=\"" << left << "\" y1=\"" << 10 + plot_h << "\" x2=\"" << W - 10 << "\" y2=\"" << 10 + plot_h
      << "\" stroke=\"#888\"/>\n";
    for (size_t i = 0; i < fr.size(); ++i) {
        const double v = fr[i]->*field, h = v / vmax * plot_h;
        o << "<rect x=\"" << fmt(left + i * bw + bw * 0.1, 1) << "\" y=\"" << fmt(10 + plot_h - h, 1) << "\" width=\""
          << fmt(std::max(bw * 0.8, 0.5), 1) << "\" height=\"" << fmt(h, 1) << "\" fill=\"#4a7ab8\"><title>frame "
          << fr[i]->frame << ": " << fmt(v, digits) << " " << html_escape(unit) << "</title></rect>\n";
    }
    const double my = 10 + plot_h - m.median / vmax * plot_h;
    o << "<line x1=\"" << left << "\" y1=\"" << fmt(my, 1) << "\" x2=\"" << W - 10 << "\" y2=\"" << fmt(my, 1)
      << "\" stroke=\"#c60\" stroke-dasharray=\"4 3\"/>\n";
    o << "<text x=\"" << left << "\" y=\"" << H - 5 << "\" font-size=\"11\">frames " << fr.front()->frame << "–"
      << fr.back()->frame << "; dashed: median</text>\n</svg>\n";
    o << "<p class=\"metric\" id=\"" << id << "-text\">median " << fmt(m.median, digits) << " " << html_escape(unit)
      << " (frame " << m.median_frame << "); largest:";
    for (size_t i = 0; i < m.top.size(); ++i)
        o << (i ? "," : "") << " frame " << m.top[i].first << " " << fmt(m.top[i].second, digits) << " " << html_escape(unit);
    o << "</p>\n";
}

}  // namespace

std::string base64(const unsigned char* d, size_t n) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string o;
    o.reserve((n + 2) / 3 * 4);
    for (size_t i = 0; i < n; i += 3) {
        const unsigned v = (unsigned(d[i]) << 16) | (i + 1 < n ? unsigned(d[i + 1]) << 8 : 0u) | (i + 2 < n ? unsigned(d[i + 2]) : 0u);
        o += k[(v >> 18) & 63];
        o += k[(v >> 12) & 63];
        o += i + 1 < n ? k[(v >> 6) & 63] : '=';
        o += i + 2 < n ? k[v & 63] : '=';
    }
    return o;
}

std::string html_escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        switch (c) {
            case '&': o += "&amp;"; break;
            case '<': o += "&lt;"; break;
            case '>': o += "&gt;"; break;
            case '"': o += "&quot;"; break;
            case '\'': o += "&#39;"; break;
            default: o += c;
        }
    }
    return o;
}

std::string report_html(const BatchReport& r, const ReportHtmlOptions& opt) {
    std::ostringstream o;
    const std::string name = r.job.scene.empty() ? r.exr_pattern.filename().string() : fs::path(r.job.scene).filename().string();
    o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>md3render batch report: "
      << html_escape(name) << "</title>\n<style>\n" << kStyle << "</style>\n</head>\n<body>\n";
    o << "<h1>md3render batch report: " << html_escape(name) << "</h1>\n";
    write_summary(o, r);
    write_job(o, r, opt);
    o << "<h2>Frames</h2>\n<div class=\"grid\" id=\"frames\">\n";
    for (const auto& f : r.frames) write_frame(o, f, opt);
    o << "</div>\n<h2>Per-frame stats</h2>\n";
    write_plot(o, r, "plot-seconds", "Seconds per frame", "s", r.seconds, &ReportFrame::seconds, 2);
    write_plot(o, r, "plot-mrays", "Rays per second", "Mrays/s", r.mrays_per_s, &ReportFrame::mrays_per_s, 2);
    write_plot(o, r, "plot-memory", "Peak memory", "MiB", r.peak_rss_mb, &ReportFrame::peak_rss_mb, 0);
    write_plot(o, r, "plot-spp", "Samples per pixel", "spp", r.spp, &ReportFrame::spp, 1);
    o << "</body>\n</html>\n";
    return o.str();
}

Expected<void> write_report_html(const BatchReport& r, const fs::path& out, ReportHtmlOptions opt) {
    if (opt.page_dir.empty()) opt.page_dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
    if (opt.generated.empty()) opt.generated = utc_now_iso8601();
    const std::string text = report_html(r, opt);
    return write_file_atomic(out, [&](const fs::path& tmp) -> Expected<void> {
        FILE* f = std::fopen(tmp.c_str(), "wb");
        if (!f) return fail(Error::os(SourceLoc{tmp.string()}, "cannot open", errno));
        const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
        const int write_errno = ok ? 0 : errno;
        if (std::fclose(f) != 0 || !ok) return fail(Error::os(SourceLoc{tmp.string()}, "write failed", write_errno ? write_errno : errno));
        return {};
    });
}

}  // namespace md3r
