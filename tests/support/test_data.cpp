// tests/support/test_data.cpp — locating test data and scratch directories.
#include "tests/support/test_data.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <unistd.h>

namespace md3r::test {

std::filesystem::path baseoa_path() {
    if (const char* env = std::getenv("MD3R_BASEOA")) return env;
    return "/usr/share/games/openarena/baseoa";
}

bool have_baseoa() { return std::filesystem::exists(baseoa_path() / "pak2-players.pk3"); }

std::filesystem::path scratch_dir(const std::string& name) {
    // Unique per test and process: ctest runs the tests of one executable in parallel.
    std::string unique = name;
    if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info())
        unique.append("-").append(info->test_suite_name()).append(".").append(info->name());
    for (char& c : unique)
        if (c == '/') c = '_';
    unique.append("-").append(std::to_string(getpid()));
    auto p = std::filesystem::path(MD3R_BINARY_DIR) / "test-scratch" / unique;
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
    return p;
}

std::string read_text(const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::ostringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

}  // namespace md3r::test
