// renderer/cli/asset_options.h — the asset search path options every command shares
// (--base, --pk3, --dir) and mounting them into a Vfs.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "loaders/base/expected.h"
#include "loaders/scene/scene_desc.h"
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

// A scene's search path under the command line: --base replaces the scene's base folders; without
// --base and without assets.base in the file, the default ($MD3R_BASE, else the Debian install);
// --pk3 / --dir are mounted above the scene's own (paths relative to the working directory).
void apply_asset_options(const AssetOptions& opts, SceneAssets& assets);

}  // namespace md3r::cli
