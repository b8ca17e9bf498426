// tests/support/test_data.h — where tests find the installed OpenArena data and scratch space.
#pragma once

#include <filesystem>
#include <string>

namespace md3r::test {

// The Debian-installed OpenArena base folder (MD3R_BASEOA overrides). Tests that need real data
// call require_baseoa(), which fails the test (never silently passes) when it is missing.
std::filesystem::path baseoa_path();
bool have_baseoa();
// A fresh empty directory under the build tree, unique to this test and process.
std::filesystem::path scratch_dir(const std::string& name);
std::string read_text(const std::filesystem::path& p);

}  // namespace md3r::test

#define MD3R_REQUIRE_BASEOA()                                                              \
    do {                                                                                   \
        if (!::md3r::test::have_baseoa())                                                  \
            FAIL() << "OpenArena data not found at " << ::md3r::test::baseoa_path()         \
                   << " (run scripts/setup.sh: it installs openarena-* packages)";          \
    } while (0)
