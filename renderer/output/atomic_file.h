// renderer/output/atomic_file.h — crash-safe file replacement for every output the renderer writes.
//
// A writer callback fills a temporary file next to the final path; only a complete, fsynced file is
// renamed over the final name. Readers (and a farm resuming work) never see a half-written frame.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include "loaders/base/expected.h"

namespace md3r {

using TempFileWriter = std::function<Expected<void>(const std::filesystem::path& tmp)>;

// Creates the parent directories, calls writer(tmp) with tmp = "<dir>/.<final name>.tmp.<pid>.<random>",
// fsyncs the temp file, renames it over final_path and fsyncs the directory. On any failure (writer
// error, exception, I/O error) the temp file is removed and final_path is left as it was. The final
// file's mode is 0666 & ~umask.
Expected<void> write_file_atomic(const std::filesystem::path& final_path, const TempFileWriter& writer);

// The temp name write_file_atomic would use for final_path (for tests and cleanup tools).
bool is_temp_name_for(const std::string& temp_filename, const std::string& final_filename);

// Removes leftover temp files ".<name>.tmp.<pid>.<random>" in dir whose <name> matches
// final_name_glob (fnmatch: "frame_*.exr"; "*" matches all) and whose <pid> is no longer a running
// process (a live pid may be a write in flight). Returns how many were removed.
size_t clean_stale_temp_files(const std::filesystem::path& dir, const std::string& final_name_glob = "*");

}  // namespace md3r
