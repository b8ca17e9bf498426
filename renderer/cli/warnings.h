// renderer/cli/warnings.h — how commands show the loaders' warnings. With --verbose every warning
// in full; otherwise the MD3 reader's notes about a model file (warnings located at a byte offset
// inside an .md3: tag axis scaling, 0x8000 normals — stock data a user cannot act on) as one summary
// line per model file, and every other warning (missing textures, skins, budgets) in full.
#pragma once

#include <iosfwd>

#include "loaders/base/error.h"

namespace md3r::cli {

void print_warnings(const Diagnostics& diagnostics, std::ostream& os, bool verbose);

}  // namespace md3r::cli
