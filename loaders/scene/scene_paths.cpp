// loaders/scene/scene_paths.cpp — checking user-typed paths of a scene file against the scene folder.
//
// Rules (docs/scene-format.md "Input paths" / "Output paths"):
// - every path: no NUL byte, at most kMaxPathChars bytes, no component over kMaxComponentChars;
// - an absolute path typed by the user is used as typed (that is how files elsewhere are named);
// - a relative input path is joined to the scene folder and must stay inside it, lexically ("../x"
//   is refused) and after following symbolic links (weakly_canonical of the joined path must lie in
//   the canonical scene folder);
// - a relative output pattern must stay inside the scene folder lexically (its folders need not exist).
// Nothing here throws: the error_code overloads of std::filesystem are used.
#include <algorithm>
#include <cctype>
#include <cstdio>

#include "loaders/scene/scene_sections.h"

namespace md3r::scene_detail {

namespace {

namespace fs = std::filesystem;

// The typed text safe to print: control bytes (NUL included) become \xNN.
std::string shown(const std::string& s) {
    std::string out;
    for (unsigned char c : s) {
        if (c < 0x20 || c == 0x7f) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", c);
            out += buf;
        } else {
            out += static_cast<char>(c);
        }
    }
    return out;
}

// True when `p` is `root` or below it (component-wise; both canonical or both lexical).
bool within(const fs::path& root, const fs::path& p) {
    auto r = root.begin(), re = root.end();
    auto q = p.begin(), qe = p.end();
    for (; r != re; ++r, ++q) {
        if (r->empty()) continue;  // trailing separator of the root
        if (q == qe || *r != *q) return false;
    }
    return true;
}

bool leaves_lexically(const fs::path& relative) {
    const fs::path rel = relative.lexically_normal();
    return !rel.empty() && *rel.begin() == "..";
}

void report_lexical_escape(const std::string& typed, const SourceLoc& loc, const std::string& what, ParseCtx& ctx) {
    ctx.error(loc, what + " '" + shown(typed) + "' leaves the scene folder " + ctx.scene_dir.string() +
                       " (relative paths must stay inside it; type an absolute path for files elsewhere)");
}

}  // namespace

bool check_path_text(const std::string& typed, const SourceLoc& loc, const std::string& what, ParseCtx& ctx) {
    if (typed.find('\0') != std::string::npos) {
        ctx.error(loc, what + " '" + shown(typed) + "' contains a NUL byte");
        return false;
    }
    if (typed.size() > kMaxPathChars) {
        ctx.error(loc, what + " is " + std::to_string(typed.size()) + " characters long, more than the " +
                           std::to_string(kMaxPathChars) + "-character limit");
        return false;
    }
    size_t longest = 0;
    for (size_t a = 0; a <= typed.size();) {
        size_t b = typed.find_first_of("/\\", a);
        if (b == std::string::npos) b = typed.size();
        longest = std::max(longest, b - a);
        a = b + 1;
    }
    if (longest > kMaxComponentChars) {
        ctx.error(loc, what + " has a component of " + std::to_string(longest) + " characters (limit " +
                           std::to_string(kMaxComponentChars) + ")");
        return false;
    }
    return true;
}

std::optional<std::filesystem::path> resolve_input_path(const std::string& typed, const SourceLoc& loc,
                                                        const std::string& what, ParseCtx& ctx) {
    if (typed.empty()) {
        ctx.error(loc, what + " is empty (expected a path)");
        return std::nullopt;
    }
    if (!check_path_text(typed, loc, what, ctx)) return std::nullopt;
    const fs::path p(typed);
    if (p.is_absolute()) return p.lexically_normal();
    if (leaves_lexically(p)) {
        report_lexical_escape(typed, loc, what, ctx);
        return std::nullopt;
    }
    const fs::path joined = (ctx.scene_dir / p.lexically_normal()).lexically_normal();

    // Symbolic links: the existing part of the path, resolved, must still be in the scene folder.
    std::error_code ec;
    fs::path root = fs::weakly_canonical(ctx.scene_dir, ec);
    if (ec) root = ctx.scene_dir;
    ec.clear();
    const fs::path real = fs::weakly_canonical(joined, ec);
    if (ec) {
        ctx.error(loc, what + " '" + typed + "' cannot be resolved (" + ec.message() + ")");
        return std::nullopt;
    }
    if (!within(root, real)) {
        ctx.error(loc, what + " '" + typed + "' resolves to " + real.string() + ", outside the scene folder " +
                           root.string() + " (a symbolic link leaves it)");
        return std::nullopt;
    }
    return joined;
}

bool check_output_pattern(const std::string& typed, const SourceLoc& loc, const std::string& what, ParseCtx& ctx) {
    if (!check_path_text(typed, loc, what, ctx)) return false;
    const fs::path p(typed);
    if (!p.is_absolute() && leaves_lexically(p)) {
        report_lexical_escape(typed, loc, what, ctx);
        return false;
    }
    return true;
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
