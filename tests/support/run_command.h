// tests/support/run_command.h — run a command line, capturing exit status, stdout and stderr.
#pragma once

#include <string>

namespace md3r::test {

struct CommandResult {
    int status = -1;      // exit status (or 128 + signal)
    std::string out;      // stdout
    std::string err;      // stderr
};

// Runs `command` through /bin/sh.
CommandResult run_command(const std::string& command);

}  // namespace md3r::test
