// renderer/cli/commands.cpp — subcommand registration and dispatch (CLI11).
#include "renderer/cli/commands.h"

#include <CLI/CLI.hpp>
#include <iostream>

namespace md3r::cli {

int run(int argc, char** argv) {
    CLI::App app{"md3render — offline path tracer for animated Quake III MD3 characters"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "md3render 0.1.0");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int rc = app.exit(e);
        return rc == 0 ? 0 : 2;
    }
    return 0;
}

}  // namespace md3r::cli
