// loaders/q3/skin.h — .skin files: the engine's CommaParse grammar (RE_RegisterSkin) with its quirks
// reported as warnings, and the skin file search order of cgame (docs/md3-format.md §skins, §skins.lookup).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "loaders/base/error.h"
#include "loaders/base/expected.h"
#include "loaders/q3/player_files.h"

namespace md3r {

class Vfs;

inline constexpr size_t kMaxSkinSurfaces = 256;  // MAX_SKIN_SURFACES: later entries are dropped

struct SkinEntry {
    std::string surface;  // lowercased (and cut to 63 characters) like the engine
    std::string shader;   // as written (shader lookup is case-insensitive); may be empty
    int line = 0;         // line of the surface token
};

struct Skin {
    std::string name;                // file name given to the parser
    std::vector<SkinEntry> entries;  // in file order, at most kMaxSkinSurfaces
    std::vector<std::string> tags;   // tag_ tokens that were skipped, as written

    // Case-insensitive; the first matching entry wins, as in R_AddMD3Surfaces. nullptr if none.
    const SkinEntry* find(std::string_view surface) const;
};

// Parse .skin text exactly like the engine's CommaParse loop. Also parses line by line and warns
// where the two disagree ("line L: empty value swallows next token 'tag_head'"). A skin with no
// entries is an error: the engine returns the default skin and cgame fails the player model.
Expected<Skin> parse_skin(std::string_view text, std::string_view file_name, Diagnostics& diags);

// Skin against the MD3's (lowercased) surface names: a skin surface missing from the MD3 -> info;
// an MD3 surface with no skin entry -> warning "surface S has no skin entry (engine draws default grey)".
void check_skin_surfaces(const Skin& skin, const std::vector<std::string>& md3_surfaces, Diagnostics& diags);

// Skin file candidates in the order CG_FindClientModelFile (lower, upper) and CG_FindClientHeadFile
// (head) try them. team is "default" for non-team games, else "red" or "blue". team_dir is the
// optional Team Arena team-name folder (cg_redTeamName + "/"), empty in the base game. A head
// model name starting with '*' searches only models/players/heads/.
std::vector<std::string> skin_candidates(std::string_view model, std::string_view part, std::string_view skin,
                                         std::string_view team = "default", std::string_view team_dir = {});
// The first candidate that exists in the VFS; the error lists what was tried.
Expected<std::string> find_skin_file(const Vfs& vfs, std::string_view model, std::string_view part,
                                     std::string_view skin, std::string_view team = "default");

}  // namespace md3r
