// loaders/q3/player_files.h — where a player model's files live (CG_RegisterClientModelname) and
// which player models a VFS offers.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "loaders/base/expected.h"

namespace md3r {

class Vfs;

struct PlayerFiles {
    std::string lower, upper, head, animation_cfg;  // virtual paths
};

// models/players/<m>/{lower,upper}.md3 and animation.cfg, each falling back to
// models/players/characters/<m>/...; head: models/players/<m>/head.md3, falling back to
// models/players/heads/<m>/<m>.md3. Error names the first part that is missing.
Expected<PlayerFiles> find_player_files(const Vfs& vfs, std::string_view model);

// Folder names under models/players that hold lower.md3, upper.md3, head.md3 and animation.cfg
// directly, sorted.
std::vector<std::string> list_players(const Vfs& vfs);

}  // namespace md3r
