// loaders/q3/animation_cfg.h — animation.cfg: the animation table of a Quake III player model.
//
// Owns the AnimId enumeration (the engine's bg_public.h order, including the derived records),
// name lookup with typo suggestions, the CG_ParseAnimationFile grammar with its checks
// (docs/md3-format.md §animcfg), and the frame-range check against the MD3 parts (§animcfg.skip).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "loaders/base/error.h"
#include "loaders/base/expected.h"
#include "loaders/base/math.h"

namespace md3r {

enum class AnimId : int {
    BOTH_DEATH1 = 0,
    BOTH_DEAD1,
    BOTH_DEATH2,
    BOTH_DEAD2,
    BOTH_DEATH3,
    BOTH_DEAD3,
    TORSO_GESTURE,  // 6
    TORSO_ATTACK,
    TORSO_ATTACK2,
    TORSO_DROP,
    TORSO_RAISE,
    TORSO_STAND,
    TORSO_STAND2,   // 12
    LEGS_WALKCR,    // 13: the legs skip is computed here
    LEGS_WALK,
    LEGS_RUN,
    LEGS_BACK,
    LEGS_SWIM,
    LEGS_JUMP,
    LEGS_LAND,
    LEGS_JUMPB,
    LEGS_LANDB,
    LEGS_IDLE,
    LEGS_IDLECR,
    LEGS_TURN = 24,
    TORSO_GETFLAG = 25,  // Team Arena records 25..30, copied from TORSO_GESTURE when absent
    TORSO_GUARDBASE,
    TORSO_PATROL,
    TORSO_FOLLOWME,
    TORSO_AFFIRMATIVE,
    TORSO_NEGATIVE = 30,
    LEGS_BACKCR,    // derived: LEGS_WALKCR reversed
    LEGS_BACKWALK,  // derived: LEGS_WALK reversed
    FLAG_RUN,       // derived: CTF flag model animations
    FLAG_STAND,
    FLAG_STAND2RUN,
    Count
};

inline constexpr int kAnimCount = static_cast<int>(AnimId::Count);
inline constexpr int kMaxFileAnimations = 31;      // MAX_ANIMATIONS: records read from the file
inline constexpr int kRequiredAnimations = 25;     // records 0..24 must be present
inline constexpr size_t kMaxAnimationCfgBytes = 19999;  // files of this size or more are rejected

// "LEGS_RUN"; "" for out-of-range values.
std::string_view anim_name(AnimId id);
// Case-insensitive; any of the kAnimCount names.
std::optional<AnimId> anim_from_name(std::string_view name);
// The closest name by (case-insensitive) edit distance, for "did you mean LEGS_RUN?".
std::string suggest_anim_name(std::string_view typo);

// Which MD3 part an animation's frame numbers index: BOTH_* both, TORSO_* upper, LEGS_* lower,
// FLAG_* the flag model (neither player part).
enum class AnimPart { Both, Upper, Lower, Flag };
AnimPart anim_part(AnimId id);

enum class Sex { Male, Female, Neuter };

struct Animation {
    int first_frame = 0;      // after the legs skip (records 13..24)
    int num_frames = 0;       // absolute value of the file's count
    int loop_frames = 0;
    float fps = 0.0f;         // after the engine's 0 -> 1 fix
    int frame_lerp_ms = 0;    // (int)(1000 / fps), truncated like the engine
    int initial_lerp_ms = 0;  // same value as frame_lerp_ms (the engine sets both)
    bool reversed = false;    // negative numFrames in the file, or a derived backwards record
    // Frame duration to animate with: frame_lerp_ms when truncate_ms, else exactly 1000 / fps.
    double frame_duration_ms = 0.0;
    int line = 0;             // line of the record's first token; 0 for derived/copied records
};

struct AnimationCfgOptions {
    bool truncate_ms = true;  // frameLerp in whole milliseconds like the engine; false: exact 1000/fps
};

struct AnimationSet {
    Sex sex = Sex::Male;
    std::string footsteps = "normal";
    vec3 head_offset{0.0f};   // HUD head icon only; not used in 3D assembly
    bool fixed_legs = false;
    bool fixed_torso = false;
    int legs_skip = 0;        // first(LEGS_WALKCR) - first(TORSO_GESTURE) as written in the file
    std::array<Animation, kAnimCount> anims{};
    int records_read = 0;     // records actually present in the file (25..31)

    const Animation& operator[](AnimId id) const { return anims[static_cast<size_t>(id)]; }
    Animation& operator[](AnimId id) { return anims[static_cast<size_t>(id)]; }
};

// Parse animation.cfg text. Errors: file too long, fewer than 25 records, a record cut off,
// a negative first frame after the skip. Everything else the engine tolerates is a warning/info.
Expected<AnimationSet> parse_animation_cfg(std::string_view text, std::string_view file_name, Diagnostics& diags,
                                           const AnimationCfgOptions& options = {});

// Highest frame each player part must have for the table to be valid.
struct FrameNeeds {
    int lower = -1;   // highest lower.md3 frame index used (-1: none)
    int upper = -1;   // highest upper.md3 frame index used
    AnimId lower_by = AnimId::BOTH_DEATH1;  // the animation that needs it
    AnimId upper_by = AnimId::BOTH_DEATH1;
};
// The frame an animation reaches at its end: first + num - 1, or first - 1 for num == 0 (the
// engine shows frame first-1 then); FLAG_* records are excluded.
FrameNeeds frame_needs(const AnimationSet& set);
// ERROR "anim X needs frame N, lower has M" for the first animation out of range.
Expected<void> check_frame_ranges(const AnimationSet& set, int lower_frames, int upper_frames, std::string_view cfg_name);

}  // namespace md3r
