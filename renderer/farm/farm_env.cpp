// renderer/farm/farm_env.cpp — thread budget from --threads / SLURM_CPUS_PER_TASK, host name.
#include "renderer/farm/farm_env.h"

#include <unistd.h>

#include <cstdlib>
#include <string_view>

namespace md3r {

int farm_thread_count(int cli_threads) {
    if (cli_threads > 0) return cli_threads;
    if (const char* s = std::getenv("SLURM_CPUS_PER_TASK")) {
        std::string_view v(s);
        int n = 0;
        bool ok = !v.empty() && v.size() < 7;
        for (char c : v) {
            if (c < '0' || c > '9') { ok = false; break; }
            n = n * 10 + (c - '0');
        }
        if (ok && n > 0) return n;
    }
    return 0;
}

std::string host_name() {
    char buf[256] = {};
    if (::gethostname(buf, sizeof buf - 1) != 0) return {};
    return buf;
}

}  // namespace md3r
