// loaders/q3/player_files.cpp — player model file lookup and listing through the VFS.
#include "loaders/q3/player_files.h"

#include <algorithm>

#include "loaders/q3/text_util.h"
#include "loaders/vfs/vfs.h"

namespace md3r {
namespace {

std::string first_existing(const Vfs& vfs, const std::string& a, const std::string& b) {
    if (vfs.exists(a)) return a;
    if (vfs.exists(b)) return b;
    return {};
}

}  // namespace

Expected<PlayerFiles> find_player_files(const Vfs& vfs, std::string_view model_name) {
    std::string m(model_name);
    if (m.empty() || m.find('/') != std::string::npos || m.find('\\') != std::string::npos)
        return fail(SourceLoc{}, "bad player model name '" + m + "' (expected a folder name such as 'sergei')");
    const std::string base = "models/players/" + m + "/";
    const std::string chars = "models/players/characters/" + m + "/";
    PlayerFiles f;
    f.lower = first_existing(vfs, base + "lower.md3", chars + "lower.md3");
    f.upper = first_existing(vfs, base + "upper.md3", chars + "upper.md3");
    f.head = first_existing(vfs, base + "head.md3", "models/players/heads/" + m + "/" + m + ".md3");
    f.animation_cfg = first_existing(vfs, base + "animation.cfg", chars + "animation.cfg");
    if (f.lower.empty()) return fail(SourceLoc{}, "player '" + m + "': no " + base + "lower.md3 (nor under characters/)");
    if (f.upper.empty()) return fail(SourceLoc{}, "player '" + m + "': no " + base + "upper.md3 (nor under characters/)");
    if (f.head.empty()) return fail(SourceLoc{}, "player '" + m + "': no " + base + "head.md3 (nor under heads/)");
    if (f.animation_cfg.empty())
        return fail(SourceLoc{}, "player '" + m + "': no " + base + "animation.cfg (nor under characters/)");
    return f;
}

std::vector<std::string> list_players(const Vfs& vfs) {
    std::vector<std::string> out;
    for (std::string d : vfs.list_dirs("models/players")) {
        while (!d.empty() && d.back() == '/') d.pop_back();
        size_t slash = d.rfind('/');
        std::string name = slash == std::string::npos ? d : d.substr(slash + 1);
        if (name.empty()) continue;
        const std::string base = "models/players/" + name + "/";
        if (vfs.exists(base + "lower.md3") && vfs.exists(base + "upper.md3") && vfs.exists(base + "head.md3") &&
            vfs.exists(base + "animation.cfg"))
            out.push_back(name);
    }
    std::sort(out.begin(), out.end(), [](const std::string& a, const std::string& b) {
        return q3text::to_lower(a) < q3text::to_lower(b);
    });
    out.erase(std::unique(out.begin(), out.end(), [](const std::string& a, const std::string& b) {
                  return q3text::iequals(a, b);
              }), out.end());
    return out;
}

}  // namespace md3r
