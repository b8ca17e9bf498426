// tests/fuzz/replay_alloc_guard.h — the per-allocation bound of the fuzz replay driver: one request
// above it aborts the replay with the size and the input's name (libFuzzer's -malloc_limit_mb, kept).
#pragma once

#include <cstddef>

namespace md3r::fuzz_replay {

// Largest single allocation allowed; 0 = no bound. Under ASan the bound is ASan's own
// max_allocation_size_mb (fixed at 256 MiB by the driver's __asan_default_options).
void set_max_allocation(size_t bytes);
// The name printed when the bound is broken; the pointer must stay valid (a static buffer).
void set_current_input(const char* name);

}  // namespace md3r::fuzz_replay
