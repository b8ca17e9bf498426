// tests/unit/core_big_buffer_test.cpp — the film's big-buffer allocator: large buffers come
// 2 MiB-aligned (so huge pages can back them), small ones from malloc, and both hold values as any
// vector does.
#include <gtest/gtest.h>

#include <cstdint>

#include "renderer/core/big_buffer.h"

namespace md3r {
namespace {

TEST(BigBuffer, LargeBuffersAreHugePageAlignedAndHoldTheirValues) {
    const size_t n = (big_buffer_detail::kMinBytes / sizeof(float)) + 12345;
    BigVector<float> v(n, 0.0f);
    EXPECT_EQ(reinterpret_cast<uintptr_t>(v.data()) % big_buffer_detail::kHugePage, 0u);
    for (size_t i = 0; i < n; i += 4097) v[i] = static_cast<float>(i);
    for (size_t i = 0; i < n; i += 4097) EXPECT_EQ(v[i], static_cast<float>(i));
    EXPECT_EQ(v[1], 0.0f);
    BigVector<float> copy = v;
    EXPECT_EQ(copy, v);
}

TEST(BigBuffer, SmallBuffersWorkAsVectors) {
    BigVector<int> v;
    for (int i = 0; i < 1000; ++i) v.push_back(i);
    int sum = 0;
    for (int x : v) sum += x;
    EXPECT_EQ(sum, 999 * 1000 / 2);
    BigVector<int> empty(0);
    EXPECT_TRUE(empty.empty());
}

}  // namespace
}  // namespace md3r
