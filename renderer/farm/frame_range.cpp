// renderer/farm/frame_range.cpp — parse, clamp and format frame specs (see frame_range.h).
#include "renderer/farm/frame_range.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <set>

namespace md3r {
namespace {

struct Cursor {
    std::string_view s;
    size_t i = 0;
    bool done() const { return i >= s.size(); }
    char peek(size_t k = 0) const { return i + k < s.size() ? s[i + k] : '\0'; }
};

Unexpected spec_error(std::string_view spec, size_t col, const std::string& msg) {
    // A long spec is shown by its start: the column locates the error.
    const std::string shown = spec.size() > 80 ? std::string(spec.substr(0, 77)) + "..." : std::string(spec);
    return fail(SourceLoc::at_line("--frames", 1, static_cast<int>(col) + 1),
                msg + " in frame spec '" + shown + "'");
}

bool is_sep(char c) { return c == ',' || std::isspace(static_cast<unsigned char>(c)); }

// [-]digits, within +-1e9.
bool parse_int(Cursor& c, int64_t& out) {
    size_t j = c.i;
    bool neg = false;
    if (c.peek() == '-' || c.peek() == '+') {
        neg = c.peek() == '-';
        ++j;
    }
    if (j >= c.s.size() || !std::isdigit(static_cast<unsigned char>(c.s[j]))) return false;
    int64_t v = 0;
    while (j < c.s.size() && std::isdigit(static_cast<unsigned char>(c.s[j]))) {
        v = v * 10 + (c.s[j] - '0');
        if (v > 1000000000) return false;
        ++j;
    }
    out = neg ? -v : v;
    c.i = j;
    return true;
}

}  // namespace

Expected<std::vector<int>> parse_frame_spec(std::string_view spec, size_t max_frames) {
    std::set<int> frames;
    Cursor c{spec};
    bool any = false;
    // Frames expanded so far, repeats included: "1-999999,1-999999,..." must not loop for hours.
    int64_t expanded = 0;
    while (true) {
        while (!c.done() && std::isspace(static_cast<unsigned char>(c.peek()))) ++c.i;
        if (c.done()) break;
        if (c.peek() == ',') return spec_error(spec, c.i, "empty item");
        const size_t item_col = c.i;
        int64_t a = 0;
        if (!parse_int(c, a)) return spec_error(spec, c.i, "expected a frame number");
        int64_t b = a, step = 0;
        bool range = false;
        if (c.peek() == '-' ) {
            ++c.i;
            range = true;
        } else if (c.peek() == '.' && c.peek(1) == '.') {
            c.i += 2;
            range = true;
        }
        if (range) {
            if (!parse_int(c, b)) return spec_error(spec, c.i, "expected the range end");
            bool has_step = false;
            if (c.peek() == 'x' || c.peek() == ':') {
                ++c.i;
                has_step = true;
            } else if (c.s.substr(c.i, 4) == "step") {
                c.i += 4;
                has_step = true;
            }
            if (has_step) {
                if (!parse_int(c, step)) return spec_error(spec, c.i, "expected a step");
                if (step == 0) return spec_error(spec, c.i, "step 0");
            }
        }
        if (!c.done() && !is_sep(c.peek())) return spec_error(spec, c.i, std::string("unexpected '") + c.peek() + "'");
        if (step == 0) step = a <= b ? 1 : -1;
        if (a < b && step < 0) return spec_error(spec, item_col, "negative step in an ascending range");
        if (a > b && step > 0) step = -step;  // "10-1x2": descending (Deadline/Nuke)
        const int64_t count = (b - a) / step + 1;
        if (count < 0 || count > static_cast<int64_t>(max_frames) - expanded)
            return spec_error(spec, item_col, "more than " + std::to_string(max_frames) + " frames");
        expanded += count;
        for (int64_t k = 0; k < count; ++k) frames.insert(static_cast<int>(a + k * step));
        any = true;
        // One separator: ',' with optional spaces, or whitespace alone.
        while (!c.done() && std::isspace(static_cast<unsigned char>(c.peek()))) ++c.i;
        if (c.peek() == ',') {
            ++c.i;
            while (!c.done() && std::isspace(static_cast<unsigned char>(c.peek()))) ++c.i;
            if (c.done()) return spec_error(spec, c.i, "trailing ','");
        }
    }
    if (!any) return fail(SourceLoc::at_line("--frames", 1), "empty frame spec");
    return std::vector<int>(frames.begin(), frames.end());
}

std::vector<int> clamp_frames(const std::vector<int>& frames, int lo, int hi) {
    std::vector<int> out;
    for (int f : frames)
        if (f >= lo && f <= hi) out.push_back(f);
    return out;
}

Expected<std::vector<int>> frames_from_start_end(int start, int end, int step, int scene_lo, int scene_hi) {
    const SourceLoc loc{"--frame-start/--frame-end"};
    if (step < 1) return fail(loc, "--frame-step must be >= 1 (got " + std::to_string(step) + ")");
    if (end < start) return fail(loc, "--frame-end " + std::to_string(end) + " is before --frame-start " + std::to_string(start));
    if ((static_cast<int64_t>(end) - start) / step + 1 > static_cast<int64_t>(kMaxFramesPerSpec))
        return fail(loc, "more than " + std::to_string(kMaxFramesPerSpec) + " frames");
    std::vector<int> all;
    for (int64_t f = start; f <= end; f += step) all.push_back(static_cast<int>(f));
    auto out = clamp_frames(all, scene_lo, scene_hi);
    if (out.empty())
        return fail(loc, "frames " + std::to_string(start) + "-" + std::to_string(end) + " are outside the scene range " +
                             std::to_string(scene_lo) + "-" + std::to_string(scene_hi));
    return out;
}

std::string format_frame_spec(const std::vector<int>& f) {
    std::string out;
    size_t i = 0;
    while (i < f.size()) {
        size_t j = i + 1;
        if (j < f.size()) {
            const int64_t step = static_cast<int64_t>(f[j]) - f[i];
            while (j + 1 < f.size() && static_cast<int64_t>(f[j + 1]) - f[j] == step) ++j;
            // A run of 3+ frames (or 2 adjacent) becomes a range item.
            if (j - i >= 2 || step == 1) {
                if (!out.empty()) out += ',';
                out += std::to_string(f[i]) + "-" + std::to_string(f[j]);
                if (step != 1) {
                    out += 'x';
                    out += std::to_string(step);
                }
                i = j + 1;
                continue;
            }
        }
        if (!out.empty()) out += ',';
        out += std::to_string(f[i]);
        ++i;
    }
    return out;
}

}  // namespace md3r
