// renderer/cli/commands.cpp — subcommand registration and dispatch (CLI11).
#include "renderer/cli/commands.h"

#include <CLI/CLI.hpp>
#include <iostream>

#include "renderer/cli/command_registry.h"

namespace md3r::cli {

int run(int argc, char** argv) {
    CLI::App app{"md3render — offline path tracer for animated Quake III MD3 characters"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "md3render 0.1.0");
    std::vector<Command> commands;
    add_info_command(app, commands);
    add_export_command(app, commands);
    add_preview_command(app, commands);
    add_render_command(app, commands);
    add_prop_command(app, commands);
    add_submit_command(app, commands);
    add_farm_status_command(app, commands);
    add_contact_sheet_command(app, commands);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int rc = app.exit(e);
        return rc == 0 ? kExitOk : kExitUsage;
    }
    for (auto& c : commands)
        if (c.app->parsed()) return c.run();
    return kExitUsage;
}

}  // namespace md3r::cli
