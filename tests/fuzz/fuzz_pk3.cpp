// tests/fuzz/fuzz_pk3.cpp — libFuzzer entry point for the VFS zip source (loaders/vfs): mount the input
// as an in-memory .pk3 with small limits, then list and read every entry. Every listed file exists,
// every read respects max_entry_bytes, and every listed path is a normalised virtual path.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "loaders/vfs/vfs.h"
#include "tests/fuzz/fuzz_check.h"

namespace {

void walk(const md3r::Vfs& vfs, const md3r::VfsLimits& lim, const std::string& dir, int depth, int& budget) {
    if (depth > 16 || budget <= 0) return;
    for (const std::string& f : vfs.list(dir, "")) {
        if (--budget <= 0) return;
        auto norm = md3r::normalize_vpath(f, lim);
        FUZZ_CHECK(norm.ok() && norm.value() == f);
        FUZZ_CHECK(vfs.exists(f));
        FUZZ_CHECK(!vfs.describe(f).empty());
        auto bytes = vfs.read(f);
        if (bytes.ok()) FUZZ_CHECK(bytes.value().size() <= lim.max_entry_bytes);
        (void)vfs.resolve_image(f);
    }
    for (const std::string& d : vfs.list_dirs(dir)) walk(vfs, lim, d, depth + 1, budget);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace md3r;
    VfsLimits lim;
    lim.max_entry_bytes = 1u << 20;
    lim.max_compression_ratio = 100;
    lim.max_path_length = 128;
    lim.max_mount_entries = 4096;
    Vfs vfs(lim);
    const auto* p = reinterpret_cast<const std::byte*>(data);
    auto m = vfs.mount_pk3_memory(std::vector<std::byte>(p, p + size), "fuzz.pk3");
    if (!m.ok()) {
        FUZZ_CHECK(vfs.mount_count() == 0);
        return 0;
    }
    FUZZ_CHECK(vfs.mount_count() == 1);
    int budget = 8192;
    walk(vfs, lim, "", 0, budget);
    FUZZ_CHECK(!vfs.exists("../etc/passwd"));
    return 0;
}
