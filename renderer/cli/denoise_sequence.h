// renderer/cli/denoise_sequence.h — `md3render denoise 'in.####.exr' --out 'out.####.exr'`: the
// denoiser over a rendered frame sequence, optionally temporal (each frame with its previous/next
// frames' buffers, docs/denoiser.md "Animation"). Every output depends only on the files on disk, so
// it is the same however a farm splits the frames.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "renderer/denoise/denoise.h"

namespace md3r::cli {

struct SequenceDenoiseJob {
    std::string in_pattern, out_pattern, preview_pattern;  // frame patterns (#### or %04d); preview optional
    std::vector<int> frames;  // the outputs to write, ascending; neighbours may lie outside them
    bool temporal = false;
    float exposure = 0.0f;
    DenoiseOptions opt;
};

// Denoises every frame of job.frames whose input exists (missing ones are reported on `err` and
// skipped; a temporal frame uses the neighbours that exist, said on `out`). Returns the exit status:
// 0, 2 for a bad input (another size, missing channels: the file is named) or no input at all, 1 / 75
// when an output cannot be written.
int run_denoise_sequence(const SequenceDenoiseJob& job, std::ostream& out, std::ostream& err);

}  // namespace md3r::cli
