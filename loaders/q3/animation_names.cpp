// loaders/q3/animation_names.cpp — AnimId names, lookup, typo suggestions and part mapping.
#include <array>

#include "loaders/q3/animation_cfg.h"
#include "loaders/q3/text_util.h"

namespace md3r {
namespace {

constexpr std::array<std::string_view, kAnimCount> kNames = {
    "BOTH_DEATH1",   "BOTH_DEAD1",    "BOTH_DEATH2",      "BOTH_DEAD2",        "BOTH_DEATH3",
    "BOTH_DEAD3",    "TORSO_GESTURE", "TORSO_ATTACK",     "TORSO_ATTACK2",     "TORSO_DROP",
    "TORSO_RAISE",   "TORSO_STAND",   "TORSO_STAND2",     "LEGS_WALKCR",       "LEGS_WALK",
    "LEGS_RUN",      "LEGS_BACK",     "LEGS_SWIM",        "LEGS_JUMP",         "LEGS_LAND",
    "LEGS_JUMPB",    "LEGS_LANDB",    "LEGS_IDLE",        "LEGS_IDLECR",       "LEGS_TURN",
    "TORSO_GETFLAG", "TORSO_GUARDBASE", "TORSO_PATROL",   "TORSO_FOLLOWME",    "TORSO_AFFIRMATIVE",
    "TORSO_NEGATIVE", "LEGS_BACKCR",  "LEGS_BACKWALK",    "FLAG_RUN",          "FLAG_STAND",
    "FLAG_STAND2RUN",
};

}  // namespace

std::string_view anim_name(AnimId id) {
    int i = static_cast<int>(id);
    if (i < 0 || i >= kAnimCount) return {};
    return kNames[static_cast<size_t>(i)];
}

std::optional<AnimId> anim_from_name(std::string_view name) {
    for (int i = 0; i < kAnimCount; ++i)
        if (q3text::iequals(kNames[static_cast<size_t>(i)], name)) return static_cast<AnimId>(i);
    return std::nullopt;
}

std::string suggest_anim_name(std::string_view typo) {
    size_t best = static_cast<size_t>(-1);
    std::string_view best_name;
    for (std::string_view n : kNames) {
        size_t d = q3text::edit_distance_ci(typo, n);
        if (d < best) {
            best = d;
            best_name = n;
        }
    }
    return std::string(best_name);
}

AnimPart anim_part(AnimId id) {
    int i = static_cast<int>(id);
    if (i <= static_cast<int>(AnimId::BOTH_DEAD3)) return AnimPart::Both;
    if (i <= static_cast<int>(AnimId::TORSO_STAND2)) return AnimPart::Upper;
    if (i <= static_cast<int>(AnimId::LEGS_TURN)) return AnimPart::Lower;
    if (i <= static_cast<int>(AnimId::TORSO_NEGATIVE)) return AnimPart::Upper;
    if (i <= static_cast<int>(AnimId::LEGS_BACKWALK)) return AnimPart::Lower;
    return AnimPart::Flag;
}

}  // namespace md3r
