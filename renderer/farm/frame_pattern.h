// renderer/farm/frame_pattern.h — output path patterns with a frame-number placeholder.
//
// Placeholders: a run of N '#' (zero-padded to N digits) and printf-style %d / %0Nd / %Nd (N <= 9);
// "%%" is a literal '%'. Every placeholder in the pattern is replaced. Negative frames follow
// printf: the width includes the sign (frame -5 with "####" -> "-005", with "%04d" -> "-005").
#pragma once

#include <string>
#include <string_view>

#include "loaders/base/expected.h"

namespace md3r {

Expected<std::string> expand_frame_pattern(std::string_view pattern, int frame);

// True when the pattern has at least one valid placeholder.
bool pattern_has_frame(std::string_view pattern);

// The pattern with every placeholder replaced by '*' (an fnmatch glob matching all frames).
std::string frame_pattern_glob(std::string_view pattern);

}  // namespace md3r
