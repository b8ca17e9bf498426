// renderer/farm/farm_status.h — wait for a Slurm job array and report which frames came out.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace md3r {

struct FarmStatusOptions {
    std::string job_id;
    std::vector<int> frames;               // the frames the job should have written
    std::filesystem::path output_pattern;  // absolute EXR pattern (#### / %04d)
    bool wait = true;                      // poll squeue until no element is pending/running
    double timeout_seconds = 0.0;          // 0 = wait forever
    double poll_seconds = 0.5;
    bool release_requeued = false;         // lift the ~2 min hold of requeued elements while waiting
};

// Prints one line per array task (state, exit code, restarts), the missing frames and a summary.
// Returns 0 when every frame's file exists, 1 when some are missing or Slurm could not be asked
// (squeue / scontrol failing: the error goes to `err` and no frame summary is printed), 75 on a wait
// timeout.
int farm_status(const FarmStatusOptions& options, std::ostream& out, std::ostream& err);

}  // namespace md3r
