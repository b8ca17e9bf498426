// renderer/farm/frame_pattern.cpp — expand #### / %04d frame placeholders (see frame_pattern.h).
#include "renderer/farm/frame_pattern.h"

#include <cctype>
#include <cstdio>

namespace md3r {
namespace {

// Walks the pattern; emit(text) for literal text, slot(width) for each placeholder.
// Returns false (with *bad = column) on a malformed '%' sequence.
template <class Lit, class Slot>
bool walk(std::string_view p, Lit lit, Slot slot, size_t* bad) {
    size_t i = 0;
    while (i < p.size()) {
        if (p[i] == '#') {
            size_t j = i;
            while (j < p.size() && p[j] == '#') ++j;
            slot(static_cast<int>(j - i), true);
            i = j;
        } else if (p[i] == '%') {
            if (i + 1 < p.size() && p[i + 1] == '%') {
                lit(std::string_view("%"));
                i += 2;
                continue;
            }
            size_t j = i + 1;
            int width = 0;
            bool zero = false;
            if (j < p.size() && p[j] == '0') {
                zero = true;
                ++j;
            }
            size_t digits = 0;
            while (j < p.size() && std::isdigit(static_cast<unsigned char>(p[j])) && digits < 2) {
                width = width * 10 + (p[j] - '0');
                ++j;
                ++digits;
            }
            if (j >= p.size() || p[j] != 'd' || width > 9 || (zero && digits == 0)) {
                *bad = i;
                return false;
            }
            slot(width == 0 ? 1 : width, zero);
            i = j + 1;
        } else {
            size_t j = i;
            while (j < p.size() && p[j] != '#' && p[j] != '%') ++j;
            lit(p.substr(i, j - i));
            i = j;
        }
    }
    return true;
}

}  // namespace

Expected<std::string> expand_frame_pattern(std::string_view pattern, int frame) {
    std::string out;
    bool any = false;
    size_t bad = 0;
    const bool ok = walk(
        pattern, [&](std::string_view t) { out.append(t); },
        [&](int width, bool zero) {
            char buf[32];
            std::snprintf(buf, sizeof buf, zero ? "%0*d" : "%*d", width, frame);
            out += buf;
            any = true;
        },
        &bad);
    const SourceLoc loc{std::string(pattern)};
    if (!ok) return fail(loc, "bad frame placeholder at column " + std::to_string(bad + 1) + " (use #### or %04d; %% is a literal %)");
    if (!any) return fail(loc, "output pattern has no frame number (#### or %04d)");
    return out;
}

bool pattern_has_frame(std::string_view pattern) {
    bool any = false;
    size_t bad = 0;
    const bool ok = walk(pattern, [](std::string_view) {}, [&](int, bool) { any = true; }, &bad);
    return ok && any;
}

std::string frame_pattern_glob(std::string_view pattern) {
    std::string out;
    size_t bad = 0;
    if (!walk(pattern, [&](std::string_view t) { out.append(t); }, [&](int, bool) { out += '*'; }, &bad)) return std::string(pattern);
    return out;
}

}  // namespace md3r
