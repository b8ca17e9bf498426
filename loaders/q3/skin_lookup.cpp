// loaders/q3/skin_lookup.cpp — CG_FindClientModelFile / CG_FindClientHeadFile search order.
#include "loaders/base/error.h"
#include "loaders/q3/skin.h"
#include "loaders/vfs/vfs.h"

namespace md3r {
namespace {

std::string cat(std::initializer_list<std::string_view> parts) {
    std::string s;
    for (auto p : parts) s.append(p);
    return s;
}

}  // namespace

std::vector<std::string> skin_candidates(std::string_view model, std::string_view part, std::string_view skin,
                                         std::string_view team, std::string_view team_dir) {
    std::vector<std::string> out;
    const bool team_game = team != "default";
    const bool head = part == "head";
    std::string_view folder = "";
    if (head && !model.empty() && model[0] == '*') {
        folder = "heads/";
        model.remove_prefix(1);
    }
    for (;;) {
        for (int i = 0; i < 2; ++i) {
            std::string_view td = (i == 0) ? team_dir : std::string_view{};
            std::string dir = cat({"models/players/", folder, model, "/"});
            if (head) {
                // <h>/<headskin>/head_<team>.skin, then <h>/head_<team|headskin>.skin
                out.push_back(cat({dir, skin, "/", td, part, "_", team, ".skin"}));
                out.push_back(cat({dir, td, part, "_", team_game ? team : skin, ".skin"}));
            } else {
                // <part>_<skin>_<team>.skin, then <part>_<team>.skin (team game) or <part>_<skin>.skin
                out.push_back(cat({dir, td, part, "_", skin, "_", team, ".skin"}));
                out.push_back(cat({dir, td, part, "_", team_game ? team : skin, ".skin"}));
            }
            if (team_dir.empty()) break;
        }
        if (!folder.empty()) break;
        folder = head ? "heads/" : "characters/";
    }
    return out;
}

Expected<std::string> find_skin_file(const Vfs& vfs, std::string_view model, std::string_view part,
                                     std::string_view skin, std::string_view team) {
    auto cands = skin_candidates(model, part, skin, team);
    for (const auto& c : cands)
        if (vfs.exists(c)) return c;
    std::string msg = "no " + std::string(part) + " skin '" + std::string(skin) + "' for model '" + std::string(model) +
                      "' (tried";
    for (size_t i = 0; i < cands.size(); ++i) msg += (i ? ", " : " ") + cands[i];
    return fail(SourceLoc{}, msg + ")");
}

}  // namespace md3r
