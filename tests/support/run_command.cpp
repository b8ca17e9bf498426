// tests/support/run_command.cpp — shell command runner for CLI tests.
#include "tests/support/run_command.h"

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace md3r::test {

CommandResult run_command(const std::string& command) {
    namespace fs = std::filesystem;
    fs::path dir = fs::temp_directory_path() / ("md3r-cmd-" + std::to_string(getpid()));
    fs::create_directories(dir);
    static int counter = 0;
    std::string tag = std::to_string(counter++);
    fs::path out = dir / ("out" + tag), err = dir / ("err" + tag);
    std::string full = "(" + command + ") >" + out.string() + " 2>" + err.string();
    int raw = std::system(full.c_str());
    CommandResult r;
    if (WIFEXITED(raw)) r.status = WEXITSTATUS(raw);
    else if (WIFSIGNALED(raw)) r.status = 128 + WTERMSIG(raw);
    auto slurp = [](const fs::path& p) {
        std::ifstream f(p, std::ios::binary);
        std::ostringstream ss;
        ss << f.rdbuf();
        return ss.str();
    };
    r.out = slurp(out);
    r.err = slurp(err);
    fs::remove(out);
    fs::remove(err);
    return r;
}

}  // namespace md3r::test
