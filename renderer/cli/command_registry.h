// renderer/cli/command_registry.h — how subcommands plug into the dispatcher: each command file
// registers its CLI11 subcommand and a runner that returns the exit status.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "renderer/core/version.h"

namespace md3r::cli {

// Exit statuses shared by every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRenderError = 1;   // runtime / render failure
inline constexpr int kExitUsage = 2;         // usage, scene or input error
inline constexpr int kExitTransient = 75;    // EX_TEMPFAIL: worth retrying

// The version --version prints and sidecars/reports record (renderer/core/version.h).
using md3r::kVersion;

// The command line this process was started with (arguments shell-quoted where needed), set by run().
const std::string& invocation();

struct Command {
    CLI::App* app = nullptr;
    std::function<int()> run;
};

void add_info_command(CLI::App& root, std::vector<Command>& out);
void add_export_command(CLI::App& root, std::vector<Command>& out);
void add_preview_command(CLI::App& root, std::vector<Command>& out);
void add_render_command(CLI::App& root, std::vector<Command>& out);
void add_prop_command(CLI::App& root, std::vector<Command>& out);
void add_submit_command(CLI::App& root, std::vector<Command>& out);
void add_farm_status_command(CLI::App& root, std::vector<Command>& out);
void add_contact_sheet_command(CLI::App& root, std::vector<Command>& out);
void add_report_command(CLI::App& root, std::vector<Command>& out);
void add_denoise_command(CLI::App& root, std::vector<Command>& out);

}  // namespace md3r::cli
