// tests/fuzz/replay_alloc_guard.cpp — bounds every single allocation of a fuzz replay. Without a
// sanitizer it replaces malloc/calloc/realloc/memalign (glibc allows a program to; each forwards to
// glibc's own __libc_* functions, so every block still comes from one allocator and operator new,
// libpng and OIIO are all covered). Under ASan (which owns malloc) it sets ASan's
// max_allocation_size_mb instead, so an oversized request is reported as allocation-size-too-big.
#include "tests/fuzz/replay_alloc_guard.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#if defined(__SANITIZE_ADDRESS__)
#define MD3R_REPLAY_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MD3R_REPLAY_ASAN 1
#endif
#endif

namespace {
size_t g_max_bytes = 0;
const char* g_input = "(no input yet)";
}  // namespace

namespace md3r::fuzz_replay {
void set_max_allocation(size_t bytes) { g_max_bytes = bytes; }
void set_current_input(const char* name) { g_input = name; }
}  // namespace md3r::fuzz_replay

#ifdef MD3R_REPLAY_ASAN

extern "C" const char* __asan_default_options() {
    return "max_allocation_size_mb=256:allocator_may_return_null=0";
}

#else

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
void __libc_free(void*);
}

namespace {

// Aborts (no allocation on the way: a stack buffer and write(2)) when a request is over the bound.
void check(size_t bytes) {
    if (g_max_bytes == 0 || bytes <= g_max_bytes) return;
    char msg[512];
    std::snprintf(msg, sizeof msg, "fuzz replay: ALLOCATION of %zu bytes is above the bound of %zu bytes: %s\n",
                  bytes, g_max_bytes, g_input);
    (void)!write(2, msg, std::strlen(msg));
    std::abort();
}

}  // namespace

extern "C" {

void* malloc(size_t n) {
    check(n);
    return __libc_malloc(n);
}

void* calloc(size_t n, size_t size) {
    if (size != 0 && n > static_cast<size_t>(-1) / size) return __libc_calloc(n, size);  // glibc fails it
    check(n * size);
    return __libc_calloc(n, size);
}

void* realloc(void* p, size_t n) {
    check(n);
    return __libc_realloc(p, n);
}

void free(void* p) { __libc_free(p); }

void* memalign(size_t align, size_t n) {
    check(n);
    return __libc_memalign(align, n);
}

void* aligned_alloc(size_t align, size_t n) {
    check(n);
    return __libc_memalign(align, n);
}

int posix_memalign(void** out, size_t align, size_t n) {
    check(n);
    void* p = __libc_memalign(align, n);
    if (!p) return ENOMEM;
    *out = p;
    return 0;
}

}  // extern "C"

#endif
