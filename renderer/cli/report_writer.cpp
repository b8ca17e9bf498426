// renderer/cli/report_writer.cpp — loads the batch report model and writes its page (see the header).
#include "renderer/cli/report_writer.h"

#include <iostream>

#include "renderer/farm/batch_report.h"
#include "renderer/farm/report_html.h"

namespace md3r::cli {

void write_batch_report_page(const std::filesystem::path& exr_pattern, std::optional<int> skipped, const char* command) {
    const std::filesystem::path page = exr_pattern.parent_path() / "report.html";
    auto report = load_batch_report(exr_pattern);
    if (report) report->skipped = skipped;
    Expected<void> written = report ? write_report_html(*report, page) : Expected<void>(fail(report.error()));
    if (written) std::cout << "report: " << page.string() << std::endl;
    else std::cerr << "md3render " << command << ": warning: batch report not written: " << written.error().str() << "\n";
}

}  // namespace md3r::cli
