// renderer/farm/report_html.h — the batch report as one self-contained HTML page: inline CSS, the
// job header, the summary, a contact sheet of embedded PNG thumbnails (base64 data URIs) linking to
// the previews, and inline SVG plots of the per-frame stats. No script, no network. The model is
// renderer/farm/batch_report.h.
#pragma once

#include <filesystem>
#include <string>

#include "loaders/base/expected.h"
#include "renderer/farm/batch_report.h"

namespace md3r {

struct ReportHtmlOptions {
    std::filesystem::path page_dir;  // links to previews are relative to this folder
    int thumb_width = 160;           // embedded thumbnails are at most this wide
    std::string generated;           // "generated at" text (default: now, UTC)
};

std::string report_html(const BatchReport& report, const ReportHtmlOptions& options);

// Writes report_html atomically to `out` (page_dir: out's folder).
Expected<void> write_report_html(const BatchReport& report, const std::filesystem::path& out, ReportHtmlOptions options = {});

// RFC 4648 base64 (with padding).
std::string base64(const unsigned char* data, size_t size);

// &, <, >, " and ' as character references.
std::string html_escape(const std::string& s);

}  // namespace md3r
