// renderer/cli/asset_options.h — the asset search path options every command shares
// (--base, --game, --pk3, --dir), the engine's search path they stand for (base folders, the user's
// home copy ~/.openarena/<base>, an fs_game mod folder beside them) and mounting it into a Vfs.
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
    std::string game;                // --game: a mod folder stacked on the bases, like fs_game
};

// The engine's folder order for `bases` and an optional mod (later wins): each base, then the home
// copy $HOME/.openarena/<base name> when it exists, then the mod folder beside each base and in
// $HOME/.openarena. Error when a mod is named and none of its folders exists.
Expected<std::vector<std::string>> game_search_path(const std::vector<std::string>& bases, const std::string& game);

void add_asset_options(CLI::App& app, AssetOptions& opts);
Expected<Vfs> mount_assets(const AssetOptions& opts);

// A scene's search path under the command line: --base replaces the scene's base folders; without
// --base and without assets.base in the file, the default ($MD3R_BASE, else the Debian install); the
// home copy and a --game mod are added as game_search_path says;
// --pk3 / --dir are mounted above the scene's own (paths relative to the working directory).
Expected<void> apply_asset_options(const AssetOptions& opts, SceneAssets& assets);

}  // namespace md3r::cli
