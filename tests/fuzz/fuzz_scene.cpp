// tests/fuzz/fuzz_scene.cpp — libFuzzer entry point for parse_scene (loaders/scene): never throws;
// an error list is non-empty exactly when parsing failed, and every error is located.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "loaders/scene/scene_parser.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace md3r;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    std::vector<Error> errors;
    auto r = parse_scene(text, "fuzz.toml", "/nonexistent/scenes", &errors);
    if (!r.ok()) {
        FUZZ_CHECK(!errors.empty());
        FUZZ_CHECK(!r.error().message.empty());
        (void)format_errors(errors);
        return 0;
    }
    FUZZ_CHECK(errors.empty());
    const SceneDesc& s = r.value();
    for (const SceneCharacter& c : s.characters) FUZZ_CHECK(!c.tracks.empty());
    for (size_t i = 1; i < s.camera.keys.size(); ++i) FUZZ_CHECK(s.camera.keys[i - 1].frame <= s.camera.keys[i].frame);
    // Re-validating an unchanged scene through an override must not crash either.
    SceneDesc copy = s;
    (void)apply_override(copy, "render.spp=4");
    return 0;
}
