// renderer/cli/asset_options.h — the asset search path options every command shares
// (--base, --pk3, --dir) and mounting them into a Vfs.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "loaders/base/expected.h"
#include "loaders/vfs/vfs.h"

namespace md3r::cli {

// Default: the Debian OpenArena install, overridable with $MD3R_BASE or --base.
std::string default_base_dir();

struct AssetOptions {
    std::vector<std::string> bases;  // Q3 game folders (all .pk3 + loose files)
    std::vector<std::string> pk3s;   // extra archives, mounted above the bases
    std::vector<std::string> dirs;   // extra loose folders, mounted last (highest priority)
};

void add_asset_options(CLI::App& app, AssetOptions& opts);
Expected<Vfs> mount_assets(const AssetOptions& opts);

}  // namespace md3r::cli
