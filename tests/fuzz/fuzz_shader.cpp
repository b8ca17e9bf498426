// tests/fuzz/fuzz_shader.cpp — libFuzzer entry point for ShaderLibrary::add_script (loaders/q3):
// every definition added is found again by its name.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "loaders/q3/shader_script.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace md3r;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    Diagnostics diags;
    ShaderLibrary lib;
    lib.add_script(text, "scripts/fuzz.shader", diags);
    lib.add_script(text, "scripts/again.shader", diags);  // duplicates keep the first definition
    FUZZ_CHECK(lib.size() == lib.all().size());
    for (const auto& def : lib.all()) {
        FUZZ_CHECK(def != nullptr);
        FUZZ_CHECK(lib.find(def->name) != nullptr);
        FUZZ_CHECK(def->where.file == "scripts/fuzz.shader");
        for (const ShaderStage& st : def->stages) FUZZ_CHECK(st.line >= 0);
    }
    return 0;
}
