// renderer/core/big_buffer.h — an allocator for the per-frame buffers of tens of megabytes (the film).
//
// A fresh 20 MB buffer costs ~5000 page faults on first touch, which measured 70-90 ms per
// 640x360 frame on the 2-core build machine (a VM, where a fault is slow): more than the frame's
// pose, BVH update and EXR encoding together. Buffers of at least kMinBytes are therefore
// allocated 2 MiB-aligned and marked MADV_HUGEPAGE, so that where transparent huge pages are
// available (the common "madvise" setting) they fault in 2 MiB at a time. Where they are not, the
// advice is ignored and the buffer behaves as any other allocation. No effect on any value.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

namespace md3r {

namespace big_buffer_detail {
inline constexpr size_t kHugePage = size_t{2} << 20;
inline constexpr size_t kMinBytes = size_t{4} << 20;
void* allocate(size_t bytes);            // huge-page aligned and advised when bytes >= kMinBytes
void deallocate(void* p, size_t bytes);  // the matching free
}  // namespace big_buffer_detail

template <class T>
struct BigBufferAllocator {
    using value_type = T;
    BigBufferAllocator() = default;
    template <class U>
    BigBufferAllocator(const BigBufferAllocator<U>&) noexcept {}
    T* allocate(size_t n) {
        if (n > static_cast<size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
        return static_cast<T*>(big_buffer_detail::allocate(n * sizeof(T)));
    }
    void deallocate(T* p, size_t n) noexcept { big_buffer_detail::deallocate(p, n * sizeof(T)); }
    template <class U>
    bool operator==(const BigBufferAllocator<U>&) const noexcept { return true; }
};

template <class T>
using BigVector = std::vector<T, BigBufferAllocator<T>>;

}  // namespace md3r
