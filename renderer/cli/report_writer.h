// renderer/cli/report_writer.h — the batch report page that `render` and `submit slurm --wait`
// write into the output folder when they finish (docs/farm.md, "Batch report").
#pragma once

#include <filesystem>
#include <optional>

namespace md3r::cli {

// `<exr_pattern's folder>/report.html` of every frame the folder's sidecars record. `skipped`: the
// frames the finished run skipped as existing, when it knows. A failure is a warning on stderr
// (prefixed by `command`), never the batch's exit status.
void write_batch_report_page(const std::filesystem::path& exr_pattern, std::optional<int> skipped, const char* command);

}  // namespace md3r::cli
