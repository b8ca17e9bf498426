// loaders/q3/animation_cfg.cpp — CG_ParseAnimationFile emulation with its checks
// (docs/md3-format.md §animcfg), and the frame-range check against lower/upper.md3 (§animcfg.skip).
#include "loaders/q3/animation_cfg.h"

#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdlib>

#include "loaders/q3/com_tokenizer.h"
#include "loaders/q3/text_util.h"

namespace md3r {
namespace {

// glibc atoi is (int)strtol; out-of-range values are clamped here instead of wrapping.
int atoi_q3(const std::string& s) {
    long long v = std::strtoll(s.c_str(), nullptr, 10);
    if (v > INT_MAX) return INT_MAX;
    if (v < INT_MIN) return INT_MIN;
    return static_cast<int>(v);
}

double atof_q3(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

std::string name_of(int i) { return std::string(anim_name(static_cast<AnimId>(i))); }

struct Parser {
    std::string file;
    Diagnostics& diags;
    const AnimationCfgOptions& opt;
    ComTokenizer tok;

    SourceLoc at(const ComToken& t) const { return SourceLoc::at_line(file, t.line, t.column); }

    ComToken next() {
        ComToken t = tok.next();
        if (t.truncated) diags.warn(at(t), "token longer than 1023 characters truncated (as the engine does)");
        return t;
    }

    void parse_header(AnimationSet& set) {
        for (;;) {
            ComTokenizer before = tok;  // so a number can be "ungot"
            ComToken t = next();
            if (t.text.empty()) break;
            const std::string& k = t.text;
            if (q3text::iequals(k, "footsteps")) {
                ComToken v = next();
                if (v.text.empty()) break;
                std::string lv = q3text::to_lower(v.text);
                if (lv == "default" || lv == "normal") set.footsteps = "normal";
                else if (lv == "boot" || lv == "flesh" || lv == "mech" || lv == "energy") set.footsteps = lv;
                else diags.warn(at(v), "Bad footsteps parm '" + v.text + "' (keeping 'normal')");
                continue;
            }
            if (q3text::iequals(k, "headoffset")) {
                for (int i = 0; i < 3; ++i) {
                    ComToken v = next();
                    if (v.text.empty()) break;
                    set.head_offset[i] = static_cast<float>(atof_q3(v.text));
                }
                continue;
            }
            if (q3text::iequals(k, "sex")) {
                ComToken v = next();
                if (v.text.empty()) break;
                char c = v.text[0];
                set.sex = (c == 'f' || c == 'F') ? Sex::Female : (c == 'n' || c == 'N') ? Sex::Neuter : Sex::Male;
                continue;
            }
            if (q3text::iequals(k, "fixedlegs")) {
                set.fixed_legs = true;
                continue;
            }
            if (q3text::iequals(k, "fixedtorso")) {
                set.fixed_torso = true;
                continue;
            }
            if (k[0] >= '0' && k[0] <= '9') {
                tok = before;
                break;
            }
            std::string msg = "unknown token '" + k + "' (skipped alone, as the engine does)";
            ComToken following = tok.peek();
            if (q3text::looks_numeric(following.text) && following.line == t.line)
                msg += "; the next token '" + following.text +
                       "' on the same line is numeric and becomes a record value, so the animation records are probably misaligned";
            diags.warn(at(t), msg);
        }
    }

    void set_timing(Animation& a, double fps) {
        a.fps = static_cast<float>(fps);
        double exact = 1000.0 / fps;
        a.frame_lerp_ms = static_cast<int>(exact);  // truncation toward zero, like the C conversion
        a.initial_lerp_ms = a.frame_lerp_ms;
        a.frame_duration_ms = opt.truncate_ms ? a.frame_lerp_ms : exact;
    }
};

}  // namespace

Expected<AnimationSet> parse_animation_cfg(std::string_view text, std::string_view file_name, Diagnostics& diags,
                                           const AnimationCfgOptions& options) {
    std::string file(file_name);
    if (text.size() >= kMaxAnimationCfgBytes)
        return fail(SourceLoc::at_line(file, 1), "file too long for Q3 (" + std::to_string(text.size()) +
                                                     " bytes; the engine rejects files of " +
                                                     std::to_string(kMaxAnimationCfgBytes) + " bytes or more)");
    Parser p{file, diags, options, ComTokenizer(text)};
    AnimationSet set;
    p.parse_header(set);

    auto& A = set.anims;
    const size_t gesture = static_cast<size_t>(AnimId::TORSO_GESTURE);
    int skip = 0;
    int ta_copied = 0;
    int i = 0;
    for (; i < kMaxFileAnimations; ++i) {
        Animation& a = A[static_cast<size_t>(i)];
        ComToken t = p.next();
        if (t.text.empty()) {
            if (i >= static_cast<int>(AnimId::TORSO_GETFLAG) && i <= static_cast<int>(AnimId::TORSO_NEGATIVE)) {
                a = A[gesture];
                a.reversed = false;
                a.line = 0;
                ++ta_copied;
                continue;
            }
            if (i < kRequiredAnimations)
                return fail(p.at(t), "Error parsing animation file (got " + std::to_string(set.records_read) +
                                         " records, need " + std::to_string(kRequiredAnimations) + "; " +
                                         name_of(i) + " missing)");
            break;
        }
        a.line = t.line;
        long long first = atoi_q3(t.text);
        if (i == static_cast<int>(AnimId::LEGS_WALKCR)) {
            long long s = first - A[gesture].first_frame;
            skip = static_cast<int>(s < INT_MIN ? INT_MIN : s > INT_MAX ? INT_MAX : s);
        }
        if (i >= static_cast<int>(AnimId::LEGS_WALKCR) && i < static_cast<int>(AnimId::TORSO_GETFLAG)) first -= skip;
        if (first < 0)
            return fail(p.at(t), "animation " + name_of(i) + ": first frame " + std::to_string(first) +
                                     (i >= 13 && i <= 24 ? " after the legs skip of " + std::to_string(skip) : "") +
                                     " is negative");
        a.first_frame = static_cast<int>(first > INT_MAX ? INT_MAX : first);

        const char* what[3] = {"numFrames", "loopFrames", "fps"};
        std::string vals[3];
        for (int k = 0; k < 3; ++k) {
            ComToken v = p.next();
            if (v.text.empty())
                return fail(p.at(v), "Error parsing animation file: record " + std::to_string(i) + " (" + name_of(i) +
                                         ", line " + std::to_string(a.line) + ") cut off after " +
                                         std::to_string(k + 1) + " of 4 values (" + what[k] + " missing)");
            vals[k] = v.text;
        }
        int num = atoi_q3(vals[0]);
        a.reversed = num < 0;
        a.num_frames = num == INT_MIN ? INT_MAX : (num < 0 ? -num : num);
        a.loop_frames = atoi_q3(vals[1]);
        double fps = atof_q3(vals[2]);
        SourceLoc rec = SourceLoc::at_line(file, a.line);
        if (!std::isfinite(fps)) return fail(rec, "animation " + name_of(i) + ": fps '" + vals[2] + "' is not finite");
        // Animation::fps is a float (like the engine's): a value beyond FLT_MAX would be stored as inf.
        if (std::fabs(fps) > static_cast<double>(FLT_MAX))
            return fail(rec, "animation " + name_of(i) + ": fps '" + vals[2] + "' is too large for a float");
        if (fps == 0.0) {
            diags.warn(rec, "animation " + name_of(i) + ": fps 0 (the engine uses 1)");
            fps = 1.0;
        } else if (fps < 0.0) {
            diags.warn(rec, "animation " + name_of(i) + ": negative fps " + vals[2] +
                                " gives a negative frameLerp (the engine never guards against it)");
        }
        if (std::fabs(1000.0 / fps) > static_cast<double>(INT_MAX))
            return fail(rec, "animation " + name_of(i) + ": fps " + vals[2] + " is too small");
        p.set_timing(a, fps);
        if (a.frame_lerp_ms == 0) {
            diags.warn(rec, "animation " + name_of(i) + ": fps " + vals[2] +
                                " > 1000 gives frameLerp 0 ms (the engine would divide by zero); using exact timing");
            a.frame_duration_ms = 1000.0 / fps;
        }
        ++set.records_read;
    }

    set.legs_skip = skip;
    SourceLoc whole = SourceLoc::at_line(file, 0);
    if (ta_copied > 0)
        diags.info(whole, std::to_string(ta_copied) + " TA animations copied from TORSO_GESTURE");
    diags.info(whole, "legs skip " + std::to_string(skip) + " (LEGS_* first frames are lowered by it)");
    if (skip < 0) diags.warn(whole, "negative legs skip " + std::to_string(skip));

    for (int k = 0; k < kMaxFileAnimations; ++k) {
        const Animation& a = A[static_cast<size_t>(k)];
        if (a.line == 0) continue;
        SourceLoc rec = SourceLoc::at_line(file, a.line);
        if (a.num_frames == 0)
            diags.warn(rec, "animation " + name_of(k) + " has 0 frames (shows frame " + std::to_string(a.first_frame - 1) +
                                ", first-1)");
        if (a.loop_frames > a.num_frames || a.loop_frames < 0)
            diags.warn(rec, "animation " + name_of(k) + ": loopFrames " + std::to_string(a.loop_frames) +
                                " outside [0, numFrames=" + std::to_string(a.num_frames) + "]");
    }

    // Derived records (not in the file).
    auto& backcr = set[AnimId::LEGS_BACKCR];
    backcr = set[AnimId::LEGS_WALKCR];
    backcr.reversed = true;
    backcr.line = 0;
    auto& backwalk = set[AnimId::LEGS_BACKWALK];
    backwalk = set[AnimId::LEGS_WALK];
    backwalk.reversed = true;
    backwalk.line = 0;
    auto flag = [&](AnimId id, int first, int num, int loop, int fps, bool rev) {
        Animation& a = set[id];
        a = Animation{};
        a.first_frame = first;
        a.num_frames = num;
        a.loop_frames = loop;
        a.fps = static_cast<float>(fps);
        a.frame_lerp_ms = a.initial_lerp_ms = 1000 / fps;  // integer division in the engine
        a.frame_duration_ms = options.truncate_ms ? a.frame_lerp_ms : 1000.0 / fps;
        a.reversed = rev;
    };
    flag(AnimId::FLAG_RUN, 0, 16, 16, 15, false);
    flag(AnimId::FLAG_STAND, 16, 5, 0, 20, false);
    flag(AnimId::FLAG_STAND2RUN, 16, 5, 1, 15, true);
    return set;
}

namespace {
// The frame an animation reaches at its end: first + num - 1, or first - 1 for num == 0.
long long last_frame(const Animation& a) {
    return a.num_frames > 0 ? static_cast<long long>(a.first_frame) + a.num_frames - 1
                            : static_cast<long long>(a.first_frame) - 1;
}
}  // namespace

FrameNeeds frame_needs(const AnimationSet& set) {
    FrameNeeds n;
    for (int i = 0; i < kAnimCount; ++i) {
        AnimId id = static_cast<AnimId>(i);
        AnimPart part = anim_part(id);
        if (part == AnimPart::Flag) continue;
        const Animation& a = set.anims[static_cast<size_t>(i)];
        const long long last = last_frame(a);
        int need = static_cast<int>(last > INT_MAX ? INT_MAX : last);
        if ((part == AnimPart::Both || part == AnimPart::Lower) && need > n.lower) {
            n.lower = need;
            n.lower_by = id;
        }
        if ((part == AnimPart::Both || part == AnimPart::Upper) && need > n.upper) {
            n.upper = need;
            n.upper_by = id;
        }
    }
    return n;
}

Expected<void> check_frame_ranges(const AnimationSet& set, int lower_frames, int upper_frames, std::string_view cfg_name) {
    // Report in table order so the message names the first offending record.
    for (int i = 0; i < kAnimCount; ++i) {
        AnimId id = static_cast<AnimId>(i);
        AnimPart part = anim_part(id);
        if (part == AnimPart::Flag) continue;
        const Animation& a = set.anims[static_cast<size_t>(i)];
        const long long last = last_frame(a);
        auto check = [&](int frames) { return last < 0 || last < frames; };
        SourceLoc loc = SourceLoc::at_line(std::string(cfg_name), a.line);
        if ((part == AnimPart::Both || part == AnimPart::Lower) && !check(lower_frames))
            return fail(loc, "anim " + name_of(i) + " needs frame " + std::to_string(last) + ", lower has " +
                                 std::to_string(lower_frames));
        if ((part == AnimPart::Both || part == AnimPart::Upper) && !check(upper_frames))
            return fail(loc, "anim " + name_of(i) + " needs frame " + std::to_string(last) + ", upper has " +
                                 std::to_string(upper_frames));
    }
    return {};
}

}  // namespace md3r
