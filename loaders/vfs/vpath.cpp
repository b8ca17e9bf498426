// loaders/vfs/vpath.cpp — virtual path normalisation (normalize_vpath) and the private path helpers.
#include "loaders/vfs/vpath.h"

#include <cstdio>
#include <vector>

#include "loaders/vfs/vfs.h"

namespace md3r {

namespace vfs_detail {

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return out;
}

std::string display(std::string_view s) {
    std::string out;
    out.reserve(s.size());
    for (char c : s) {
        auto u = static_cast<unsigned char>(c);
        if (u < 0x20 || u == 0x7f) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", u);
            out += buf;
        } else {
            out += c;
        }
    }
    return out;
}

bool within(const std::filesystem::path& root, const std::filesystem::path& p) {
    auto r = root.begin(), re = root.end();
    auto q = p.begin(), qe = p.end();
    for (; r != re; ++r, ++q) {
        if (r->empty()) continue;  // trailing separator of the root ("dir/") compares as an empty name
        if (q == qe || *r != *q) return false;
    }
    return true;
}

bool iends_with(std::string_view s, std::string_view suffix) {
    if (suffix.size() > s.size()) return false;
    return lower(s.substr(s.size() - suffix.size())) == lower(suffix);
}

}  // namespace vfs_detail

namespace {
bool is_drive_prefix(std::string_view s) {
    return s.size() >= 2 && s[1] == ':' && ((s[0] >= 'A' && s[0] <= 'Z') || (s[0] >= 'a' && s[0] <= 'z'));
}
}  // namespace

Expected<std::string> normalize_vpath(std::string_view path, const VfsLimits& limits) {
    using vfs_detail::display;
    // Overlong names are refused before anything else, so no unbounded work is done on them.
    if (path.size() > limits.max_path_length) {
        std::string shown = display(path.substr(0, 64)) + "...";
        return fail(SourceLoc{shown}, "path is " + std::to_string(path.size()) + " characters long, more than the " +
                                          std::to_string(limits.max_path_length) + "-character limit");
    }
    const std::string shown = display(path);
    if (path.find('\0') != std::string_view::npos) return fail(SourceLoc{shown}, "path contains a NUL byte");
    std::string p(path);
    for (char& c : p)
        if (c == '\\') c = '/';
    size_t first = p.find_first_not_of('/');
    std::string_view rest = first == std::string::npos ? std::string_view{} : std::string_view(p).substr(first);
    if (is_drive_prefix(p) || is_drive_prefix(rest))
        return fail(SourceLoc{shown}, "absolute path with a drive letter is not allowed");

    std::string out;
    out.reserve(rest.size());
    size_t i = 0;
    while (i < rest.size()) {
        size_t j = rest.find('/', i);
        if (j == std::string_view::npos) j = rest.size();
        std::string_view seg = rest.substr(i, j - i);
        i = j + 1;
        if (seg.empty() || seg == ".") continue;
        if (seg == "..") return fail(SourceLoc{shown}, "'..' components are not allowed");
        if (!out.empty()) out += '/';
        out.append(seg);
    }
    if (out.empty()) return fail(SourceLoc{shown}, "empty path");
    return out;
}

}  // namespace md3r
