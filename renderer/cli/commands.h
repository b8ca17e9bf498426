// renderer/cli/commands.h — the md3render command line (subcommands), composition root.
#pragma once

namespace md3r::cli {
// Parses argv, runs the chosen subcommand, returns the process exit status
// (0 ok, 1 render/runtime error, 2 usage or input error).
int run(int argc, char** argv);
}  // namespace md3r::cli
