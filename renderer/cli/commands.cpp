// renderer/cli/commands.cpp — subcommand registration and dispatch (CLI11).
#include "renderer/cli/commands.h"

#include <CLI/CLI.hpp>
#include <iostream>

#include "renderer/cli/command_registry.h"

namespace md3r::cli {

namespace {
std::string g_invocation;

std::string quoted_arg(const std::string& a) {
    if (!a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./=:,+@%") == std::string::npos)
        return a;
    std::string q = "'";
    for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}
}  // namespace

const std::string& invocation() { return g_invocation; }

int run(int argc, char** argv) {
    g_invocation.clear();
    for (int i = 0; i < argc; ++i) g_invocation += (i ? " " : "") + quoted_arg(argv[i]);
    CLI::App app{"md3render — offline path tracer for animated Quake III MD3 characters"};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("md3render ") + kVersion);
    std::vector<Command> commands;
    add_info_command(app, commands);
    add_export_command(app, commands);
    add_preview_command(app, commands);
    add_render_command(app, commands);
    add_prop_command(app, commands);
    add_submit_command(app, commands);
    add_farm_status_command(app, commands);
    add_contact_sheet_command(app, commands);
    add_report_command(app, commands);
    add_denoise_command(app, commands);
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
