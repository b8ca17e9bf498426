// tests/fuzz/fuzz_skin.cpp — libFuzzer entry point for parse_skin (loaders/q3): a parsed skin has
// 1..kMaxSkinSurfaces entries with lowercased surface names of at most 63 characters.
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "loaders/q3/skin.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace md3r;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    Diagnostics diags;
    auto r = parse_skin(text, "fuzz.skin", diags);
    if (!r.ok()) return 0;
    const Skin& s = r.value();
    FUZZ_CHECK(!s.entries.empty() && s.entries.size() <= kMaxSkinSurfaces);
    for (const SkinEntry& e : s.entries) {
        FUZZ_CHECK(e.surface.size() <= 63);
        for (char c : e.surface) FUZZ_CHECK(!std::isupper(static_cast<unsigned char>(c)));
        FUZZ_CHECK(s.find(e.surface) != nullptr);
        FUZZ_CHECK(e.line >= 1);
    }
    check_skin_surfaces(s, {"h_head", "u_torso"}, diags);
    return 0;
}
