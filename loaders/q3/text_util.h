// loaders/q3/text_util.h — small string helpers shared by the Q3 text parsers: ASCII case folding,
// case-insensitive comparison, the engine's COM_StripExtension and an edit distance for typo hints.
#pragma once

#include <string>
#include <string_view>

namespace md3r::q3text {

inline char lower_ascii(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

inline std::string to_lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = lower_ascii(c);
    return out;
}

inline bool iequals(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (lower_ascii(a[i]) != lower_ascii(b[i])) return false;
    return true;
}

// COM_StripExtension: drop from the last '.' if it comes after the last '/'.
inline std::string_view strip_extension(std::string_view s) {
    size_t dot = s.rfind('.');
    if (dot == std::string_view::npos) return s;
    size_t slash = s.rfind('/');
    if (slash != std::string_view::npos && slash > dot) return s;
    return s.substr(0, dot);
}

// Levenshtein distance, case-insensitive (strings here are short identifiers).
size_t edit_distance_ci(std::string_view a, std::string_view b);

// "12", "-3" style check used for the misalignment hint: optional sign then a digit.
inline bool looks_numeric(std::string_view s) {
    size_t i = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
    return i < s.size() && ((s[i] >= '0' && s[i] <= '9') || (s[i] == '.' && i + 1 < s.size() && s[i + 1] >= '0' && s[i + 1] <= '9'));
}

}  // namespace md3r::q3text
