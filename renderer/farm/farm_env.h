// renderer/farm/farm_env.h — what a farm task learns from its environment: thread budget, host name.
#pragma once

#include <string>

namespace md3r {

// The thread count a render should use: cli_threads when > 0, else SLURM_CPUS_PER_TASK when it is
// a positive integer, else 0 (= all hardware threads).
int farm_thread_count(int cli_threads);

// gethostname(), "" on failure.
std::string host_name();

}  // namespace md3r
