// loaders/scene/suggest.h — "did you mean ...?" suggestions for misspelled names.
//
// Public so that callers checking names later (animation names, tags) phrase errors the same way.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace md3r {

// Optimal-string-alignment edit distance (a swap of two neighbours counts 1), case-insensitive.
size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `name` if it is close enough to be a plausible typo
// (distance <= max(1, len/3), at most 3), else nullopt. Ties go to the first candidate.
std::optional<std::string> closest_name(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace md3r
