// loaders/scene/scene_paths.cpp — resolving user-typed paths against the scene folder.
//
// Rule: an absolute path typed by the user is used as typed. A relative path is joined to the
// scene folder and normalized lexically; if it then leaves the folder tree ("../x") it is refused.
// The check is lexical (symbolic links inside the folder are not followed).
#include <cctype>

#include "loaders/scene/scene_sections.h"

namespace md3r::scene_detail {

std::optional<std::filesystem::path> resolve_input_path(const std::string& typed, const SourceLoc& loc,
                                                        const std::string& what, ParseCtx& ctx) {
    namespace fs = std::filesystem;
    if (typed.empty()) {
        ctx.error(loc, what + " is empty (expected a path)");
        return std::nullopt;
    }
    if (typed.find('\0') != std::string::npos) {
        ctx.error(loc, what + " contains a NUL character");
        return std::nullopt;
    }
    const fs::path p(typed);
    if (p.is_absolute()) return p.lexically_normal();
    const fs::path rel = p.lexically_normal();
    if (!rel.empty() && *rel.begin() == "..") {
        ctx.error(loc, what + " '" + typed + "' leaves the scene folder " + ctx.scene_dir.string() +
                           " (relative paths must stay inside it; type an absolute path for files elsewhere)");
        return std::nullopt;
    }
    return (ctx.scene_dir / rel).lexically_normal();
}

bool has_frame_placeholder(const std::string& s) {
    if (s.find('#') != std::string::npos) return true;
    for (size_t i = 0; i + 1 < s.size(); ++i) {
        if (s[i] != '%') continue;
        size_t j = i + 1;
        while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
        if (j < s.size() && s[j] == 'd') return true;
    }
    return false;
}

}  // namespace md3r::scene_detail
