// renderer/core/big_buffer.cpp — huge-page-advised allocation of large buffers (Linux madvise).
#include "renderer/core/big_buffer.h"

#include <sys/mman.h>

namespace md3r::big_buffer_detail {

void* allocate(size_t bytes) {
    if (bytes < kMinBytes) {
        void* p = std::malloc(bytes > 0 ? bytes : 1);
        if (!p) throw std::bad_alloc();
        return p;
    }
    const size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (!p) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    ::madvise(p, rounded, MADV_HUGEPAGE);  // advice only: refused or unsupported changes nothing
#endif
    return p;
}

void deallocate(void* p, size_t) { std::free(p); }

}  // namespace md3r::big_buffer_detail
