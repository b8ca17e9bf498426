// tests/support/run_command.h — run a command line, capturing exit status, stdout and stderr.
#pragma once

#include <filesystem>
#include <string>

namespace md3r::test {

struct CommandResult {
    int status = -1;      // exit status (or 128 + signal)
    std::string out;      // stdout
    std::string err;      // stderr
};

// Runs `command` through /bin/sh.
CommandResult run_command(const std::string& command);

// A path single-quoted for /bin/sh (test paths hold no single quote). Appended piece by piece:
// GCC 12 warns (-Wrestrict, falsely) on "'" + s + "'".
inline std::string shell_quote(const std::filesystem::path& p) {
    std::string s = "'";
    s += p.string();
    s += '\'';
    return s;
}

}  // namespace md3r::test
