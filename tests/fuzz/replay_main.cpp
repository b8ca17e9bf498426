// tests/fuzz/replay_main.cpp — replays committed fuzz inputs (tests/fuzz/corpus/<name>/, seeds) through
// one fuzzer's LLVMFuzzerTestOneInput without libFuzzer, so ctest checks every regression on every
// run, in the GCC Release build and in the sanitizer build alike. An input fails the replay when it
// crashes or trips FUZZ_CHECK (the process dies), runs longer than --max-seconds (SIGALRM), raises
// the peak RSS above --max-rss-mb, or asks for one allocation above --max-alloc-mb
// (replay_alloc_guard.cpp). Usage: fuzz_replay_<name> [--max-seconds S] [--max-rss-mb M]
// [--max-alloc-mb A] DIR|FILE... (folders are read recursively, files in sorted order).
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/fuzz/replay_alloc_guard.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) __attribute__((weak));

namespace {

namespace fs = std::filesystem;

struct Bounds {
    unsigned seconds = 10;
    long rss_mb = 2048;
    long alloc_mb = 256;
};

char g_current[4096];     // the input being replayed, for the signal handler
unsigned g_seconds = 10;

void write_err(const char* s) { (void)!write(2, s, std::strlen(s)); }

void on_alarm(int) {
    write_err("fuzz replay: TIMEOUT: ");
    write_err(g_current);
    char msg[64];
    std::snprintf(msg, sizeof msg, " ran longer than %u s\n", g_seconds);
    write_err(msg);
    _exit(1);
}

bool parse_args(int argc, char** argv, Bounds& b, std::vector<fs::path>& roots) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if ((a == "--max-seconds" || a == "--max-rss-mb" || a == "--max-alloc-mb") && i + 1 < argc) {
            const long v = std::strtol(argv[++i], nullptr, 10);
            if (v <= 0) return false;
            if (a == "--max-seconds") b.seconds = static_cast<unsigned>(v);
            else if (a == "--max-rss-mb") b.rss_mb = v;
            else b.alloc_mb = v;
        } else if (!a.empty() && a[0] != '-') {
            roots.emplace_back(a);
        } else {
            return false;
        }
    }
    return !roots.empty();
}

// Every regular file under the roots, sorted; a missing root is an error (a typo must not pass).
bool collect(const std::vector<fs::path>& roots, std::vector<fs::path>& files) {
    for (const fs::path& r : roots) {
        std::error_code ec;
        if (fs::is_regular_file(r, ec)) {
            files.push_back(r);
        } else if (fs::is_directory(r, ec)) {
            for (const auto& e : fs::recursive_directory_iterator(r, ec))
                if (e.is_regular_file()) files.push_back(e.path());
        } else {
            std::fprintf(stderr, "fuzz replay: %s: no such file or folder\n", r.c_str());
            return false;
        }
    }
    std::sort(files.begin(), files.end());
    return true;
}

bool read_all(const fs::path& p, std::vector<uint8_t>& out) {
    std::ifstream in(p, std::ios::binary);
    if (!in) return false;
    out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return !in.bad();
}

long peak_rss_mb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss / 1024;  // kilobytes on Linux
}

// Replays one file; false (with a message naming it) when it broke a bound without dying.
bool replay_one(const fs::path& p, const Bounds& b) {
    std::vector<uint8_t> data;
    if (!read_all(p, data)) {
        std::fprintf(stderr, "fuzz replay: %s: cannot read\n", p.c_str());
        return false;
    }
    std::snprintf(g_current, sizeof g_current, "%s", p.c_str());
    md3r::fuzz_replay::set_current_input(g_current);
    const auto t0 = std::chrono::steady_clock::now();
    alarm(b.seconds);
    LLVMFuzzerTestOneInput(data.data(), data.size());
    alarm(0);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const long rss = peak_rss_mb();
    std::printf("%s: %zu bytes, %.3f s, peak RSS %ld MB\n", p.c_str(), data.size(), s, rss);
    if (rss > b.rss_mb) {
        std::fprintf(stderr, "fuzz replay: %s: peak RSS %ld MB is above the bound of %ld MB\n", p.c_str(), rss,
                     b.rss_mb);
        return false;
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    Bounds b;
    std::vector<fs::path> roots, files;
    if (!parse_args(argc, argv, b, roots)) {
        std::fprintf(stderr,
                     "usage: %s [--max-seconds S] [--max-rss-mb M] [--max-alloc-mb A] DIR|FILE...\n", argv[0]);
        return 2;
    }
    if (!collect(roots, files)) return 2;
    if (files.empty()) {
        std::fprintf(stderr, "fuzz replay: no inputs found (an empty corpus proves nothing)\n");
        return 1;
    }
    g_seconds = b.seconds;
    signal(SIGALRM, on_alarm);
    md3r::fuzz_replay::set_max_allocation(static_cast<size_t>(b.alloc_mb) << 20);
    if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
    int failed = 0;
    for (const fs::path& p : files)
        if (!replay_one(p, b)) ++failed;
    std::printf("fuzz replay: %zu inputs, %d over a bound (limits: %u s, %ld MB peak RSS, %ld MB per allocation)\n",
                files.size(), failed, b.seconds, b.rss_mb, b.alloc_mb);
    std::fflush(stdout);
    return failed ? 1 : 0;
}
