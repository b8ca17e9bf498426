// tests/fuzz/fuzz_frame_spec.cpp — libFuzzer entry point for parse_frame_spec (renderer/farm): the
// --frames grammar farm managers pass, with the expansion bounded to 4096 frames (the real bound of
// 1,000,000 would make most runs build huge lists). A parsed spec is a sorted list of distinct
// frames, at most that many, and its compact form (format_frame_spec) parses back to the same list.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "renderer/farm/frame_range.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace md3r;
    const std::string_view spec(reinterpret_cast<const char*>(data), size);
    constexpr size_t kMax = 4096;
    auto r = parse_frame_spec(spec, kMax);
    if (!r.ok()) {
        FUZZ_CHECK(!r.error().message.empty());
        FUZZ_CHECK(r.error().str().size() < 400);  // long specs are echoed by their start only
        return 0;
    }
    const std::vector<int>& f = r.value();
    FUZZ_CHECK(!f.empty() && f.size() <= kMax);
    FUZZ_CHECK(std::adjacent_find(f.begin(), f.end(), [](int a, int b) { return a >= b; }) == f.end());
    auto back = parse_frame_spec(format_frame_spec(f), kMax);
    FUZZ_CHECK(back.ok() && back.value() == f);
    return 0;
}
