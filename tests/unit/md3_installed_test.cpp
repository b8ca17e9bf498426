// Every MD3 in the installed OpenArena packages (players, weapons, map objects) loads through the
// VFS, and truncated / byte-flipped copies of real files never crash: each yields a located error
// or a valid model.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

#include "loaders/md3/md3_reader.h"
#include "loaders/vfs/vfs.h"
#include "tests/support/test_data.h"

using namespace md3r;

namespace {
std::vector<std::string> all_md3(const Vfs& vfs) {
    std::vector<std::string> out;
    std::function<void(const std::string&)> walk = [&](const std::string& dir) {
        for (const auto& f : vfs.list(dir, ".md3")) out.push_back(f);
        for (const auto& d : vfs.list_dirs(dir)) walk(d);
    };
    walk("models");
    return out;
}
}  // namespace

TEST(Md3Installed, EveryMd3InTheInstalledPackagesLoads) {
    MD3R_REQUIRE_BASEOA();
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_base(test::baseoa_path()).ok());
    auto files = all_md3(vfs);
    size_t players = 0, weapons = 0, others = 0, warned = 0;
    for (const auto& f : files) {
        auto bytes = vfs.read(f);
        ASSERT_TRUE(bytes.ok()) << bytes.error().str();
        Diagnostics d;
        auto m = read_md3(*bytes, f, Md3Options{}, d);
        EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().str());
        (f.find("models/players/") == 0 ? players : f.find("models/weapons") == 0 ? weapons : others)++;
        warned += d.warning_count() > 0;
    }
    std::printf("%zu MD3 files: %zu player, %zu weapon, %zu other; %zu with warnings\n", files.size(), players,
                weapons, others, warned);
    EXPECT_GT(files.size(), 100u);
    EXPECT_GE(players, 82u);
    EXPECT_GT(weapons, 0u);
}

TEST(Md3Installed, TruncatedAndFlippedRealFilesGiveErrorsOrValidModels) {
    MD3R_REQUIRE_BASEOA();
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_base(test::baseoa_path()).ok());
    // Truncations of a 218-frame head at every 97th byte; single-byte flips of a small 1-frame head
    // at every 7th byte (every field of it) and of the large head at every 997th byte. (Strides keep
    // the test fast under ASan in CI: a valid parse runs the normal fix-ups over every frame.)
    struct Case { const char* path; size_t cut_stride, flip_stride; };
    for (const Case& c : {Case{"models/players/sergei/head.md3", 97, 997}, Case{"models/players/major/head.md3", 97, 7}}) {
        const char* path = c.path;
        auto bytes = vfs.read(path);
        ASSERT_TRUE(bytes.ok());
        const std::vector<std::byte>& full = *bytes;
        size_t errors = 0, ok = 0;
        for (size_t cut = 0; cut < full.size(); cut += c.cut_stride) {
            std::vector<std::byte> part(full.begin(), full.begin() + static_cast<long>(cut));
            Diagnostics d;
            auto m = read_md3(part, path, Md3Options{}, d);
            if (m.ok()) {
                ++ok;
            } else {
                ++errors;
                EXPECT_EQ(m.error().str().rfind(std::string(path) + ": ", 0), 0u) << m.error().str();
            }
        }
        EXPECT_GT(errors, 0u);
        for (size_t at = 0; at < full.size(); at += c.flip_stride) {
            std::vector<std::byte> copy = full;
            copy[at] = ~copy[at];
            Diagnostics d;
            auto m = read_md3(copy, path, Md3Options{}, d);
            if (m.ok()) {
                ++ok;
                for (const auto& s : m->surfaces)
                    for (const auto& t : s.triangles)
                        for (uint32_t i : t) ASSERT_LT(i, static_cast<uint32_t>(s.num_verts));
            } else {
                ++errors;
                EXPECT_FALSE(m.error().message.empty());
            }
        }
        std::printf("%s: %zu errors, %zu valid models over truncations and flips\n", path, errors, ok);
    }
}
