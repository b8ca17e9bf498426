// tests/fuzz/fuzz_check.h — the invariant check shared by the fuzz entry points: a failed invariant
// after a successful parse aborts (libFuzzer records it as a crash), with a message on stderr.
#pragma once

#include <cstdio>
#include <cstdlib>

#define FUZZ_CHECK(cond)                                                              \
    do {                                                                              \
        if (!(cond)) {                                                                \
            std::fprintf(stderr, "FUZZ_CHECK failed: %s (%s:%d)\n", #cond, __FILE__, __LINE__); \
            std::abort();                                                             \
        }                                                                             \
    } while (0)
