// loaders/q3/skin.cpp — RE_RegisterSkin/CommaParse emulation and the line-by-line cross-check.
#include "loaders/q3/skin.h"

#include <algorithm>
#include <map>

#include "loaders/q3/text_util.h"

namespace md3r {
namespace {

constexpr size_t kMaxTokenChars = 1023;
constexpr size_t kMaxQPath = 63;  // MAX_QPATH - 1

struct Tok {
    std::string text;
    size_t start = 0;  // byte offset of the first character
};

// CommaParse from tr_image.c, over a NUL-free view.
class CommaParser {
public:
    explicit CommaParser(std::string_view t) : t_(t) {}
    size_t pos() const { return pos_; }
    bool at_end() const { return pos_ >= t_.size(); }
    char cur() const { return pos_ < t_.size() ? t_[pos_] : '\0'; }
    void advance() { ++pos_; }

    Tok next() {
        Tok tok;
        unsigned char c = 0;
        for (;;) {
            while (pos_ < t_.size() && static_cast<unsigned char>(t_[pos_]) <= 0x20) ++pos_;
            c = pos_ < t_.size() ? static_cast<unsigned char>(t_[pos_]) : 0;
            char c1 = pos_ + 1 < t_.size() ? t_[pos_ + 1] : '\0';
            if (c == '/' && c1 == '/') {
                pos_ += 2;
                while (pos_ < t_.size() && t_[pos_] != '\n') ++pos_;
            } else if (c == '/' && c1 == '*') {
                pos_ += 2;
                while (pos_ < t_.size() && !(t_[pos_] == '*' && pos_ + 1 < t_.size() && t_[pos_ + 1] == '/')) ++pos_;
                if (pos_ < t_.size()) pos_ += 2;
            } else {
                break;
            }
        }
        tok.start = pos_;
        if (c == 0) return tok;
        if (c == '"') {
            ++pos_;
            while (pos_ < t_.size()) {
                char q = t_[pos_++];
                if (q == '"') return tok;
                if (tok.text.size() < kMaxTokenChars) tok.text.push_back(q);
            }
            return tok;
        }
        // The first character is taken before the comma test: ",x" is one token.
        do {
            if (tok.text.size() < kMaxTokenChars) tok.text.push_back(t_[pos_]);
            ++pos_;
        } while (pos_ < t_.size() && static_cast<unsigned char>(t_[pos_]) > 0x20 && t_[pos_] != ',');
        return tok;
    }

private:
    std::string_view t_;
    size_t pos_ = 0;
};

class LineIndex {
public:
    explicit LineIndex(std::string_view t) {
        for (size_t i = 0; i < t.size(); ++i)
            if (t[i] == '\n') nl_.push_back(i);
    }
    int line_of(size_t pos) const {
        return static_cast<int>(std::lower_bound(nl_.begin(), nl_.end(), pos) - nl_.begin()) + 1;
    }

private:
    std::vector<size_t> nl_;
};

std::string_view trim(std::string_view s) {
    while (!s.empty() && static_cast<unsigned char>(s.front()) <= 0x20) s.remove_prefix(1);
    while (!s.empty() && static_cast<unsigned char>(s.back()) <= 0x20) s.remove_suffix(1);
    return s;
}

struct LineEntry {
    std::string surface;  // lowercased
    std::string value;
    bool is_tag = false;
};

// The naive reading a human (or a line-based tool) would make: "surface,value" per line.
std::map<int, LineEntry> parse_by_line(std::string_view text) {
    std::map<int, LineEntry> out;
    int line = 0;
    size_t p = 0;
    while (p <= text.size()) {
        ++line;
        size_t e = text.find('\n', p);
        std::string_view l = text.substr(p, e == std::string_view::npos ? std::string_view::npos : e - p);
        p = e == std::string_view::npos ? text.size() + 1 : e + 1;
        l = trim(l);
        if (l.empty() || l.substr(0, 2) == "//") continue;
        size_t comma = l.find(',');
        LineEntry le;
        std::string_view surf = trim(l.substr(0, comma));
        le.surface = q3text::to_lower(surf);
        if (comma != std::string_view::npos) le.value = std::string(trim(l.substr(comma + 1)));
        le.is_tag = surf.find("tag_") != std::string_view::npos;
        out[line] = std::move(le);
    }
    return out;
}

}  // namespace

const SkinEntry* Skin::find(std::string_view surface) const {
    for (const auto& e : entries)
        if (q3text::iequals(e.surface, surface)) return &e;
    return nullptr;
}

void check_skin_surfaces(const Skin& skin, const std::vector<std::string>& md3_surfaces, Diagnostics& diags) {
    for (const auto& e : skin.entries) {
        bool found = false;
        for (const auto& s : md3_surfaces) found = found || q3text::iequals(s, e.surface);
        if (!found)
            diags.info(SourceLoc::at_line(skin.name, e.line), "skin surface '" + e.surface + "' is not in the model (ignored)");
    }
    for (const auto& s : md3_surfaces)
        if (!skin.find(s))
            diags.warn(SourceLoc::at_line(skin.name, 0), "surface " + s + " has no skin entry (engine draws default grey)");
}

Expected<Skin> parse_skin(std::string_view text, std::string_view file_name, Diagnostics& diags) {
    std::string file(file_name);
    size_t nul = text.find('\0');
    if (nul != std::string_view::npos) text = text.substr(0, nul);  // the engine's text is a C string
    LineIndex lines(text);
    CommaParser cp(text);
    Skin skin;
    skin.name = file;
    size_t total = 0;
    std::vector<int> value_lines;  // line where each stored entry's value token started

    while (!cp.at_end()) {
        Tok surf = cp.next();
        if (surf.text.empty()) break;
        std::string surf_name = q3text::to_lower(surf.text.substr(0, std::min(surf.text.size(), kMaxQPath)));
        if (cp.cur() == ',') cp.advance();
        if (surf.text.find("tag_") != std::string::npos) {  // case-sensitive substring, like strstr
            skin.tags.push_back(surf.text);
            continue;
        }
        Tok val = cp.next();
        if (skin.entries.size() < kMaxSkinSurfaces) {
            skin.entries.push_back({surf_name, val.text, lines.line_of(surf.start)});
            value_lines.push_back(val.text.empty() ? 0 : lines.line_of(val.start));
        }
        ++total;
    }

    if (total > kMaxSkinSurfaces)
        diags.warn(SourceLoc::at_line(file, 0), "skin has " + std::to_string(total) + " entries; the engine keeps the first " +
                                                    std::to_string(kMaxSkinSurfaces));

    // Cross-check against the line-by-line reading.
    auto by_line = parse_by_line(text);
    for (size_t i = 0; i < skin.entries.size(); ++i) {
        const SkinEntry& e = skin.entries[i];
        SourceLoc loc = SourceLoc::at_line(file, e.line);
        auto it = by_line.find(e.line);
        if (it == by_line.end()) continue;
        const LineEntry& le = it->second;
        if (le.is_tag || le.surface != e.surface) {
            diags.warn(loc, "line " + std::to_string(e.line) + ": junk entry '" + e.surface + "' -> '" + e.shader +
                                "' (the engine's tokeniser is misaligned here by an earlier empty value)");
        } else if (le.value != e.shader) {
            if (le.value.empty() && !e.shader.empty() && value_lines[i] != e.line)
                diags.warn(loc, "line " + std::to_string(e.line) + ": empty value swallows next token '" + e.shader + "'");
            else
                diags.warn(loc, "line " + std::to_string(e.line) + ": engine reads '" + e.surface + "' -> '" + e.shader +
                                    "', the line says '" + le.value + "'");
        }
    }
    for (const auto& [line, le] : by_line)
        if (le.is_tag && !le.value.empty())
            diags.warn(SourceLoc::at_line(file, line),
                       "line " + std::to_string(line) + ": tag_ token with a value after its comma ('" + le.value +
                           "' is read as the next surface name)");

    if (skin.entries.empty())
        return fail(SourceLoc::at_line(file, 0),
                    "skin has no surface entries (the engine falls back to the default skin and the player model fails)");
    return skin;
}

}  // namespace md3r
