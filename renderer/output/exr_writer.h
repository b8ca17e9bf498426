// renderer/output/exr_writer.h — the frame's multi-channel EXR (OpenEXR 3.1 directly) and reading it back.
//
// One single-part scanline file per frame, lossless compression, every FrameImage channel under its
// own name as half or float, standard camera attributes plus render:* metadata. Written atomically.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "loaders/base/expected.h"
#include "renderer/core/frame_image.h"

namespace md3r {

struct ExrOptions {
    enum class Compression { None, Zip, Zips, Piz };  // lossless only: data AOVs must survive exactly
    Compression compression = Compression::Zip;
    // zlib level of Zip/Zips (1 fastest .. 9 smallest). 1, not OpenEXR's 4: on a 640x360 frame
    // with every AOV it encodes in 0.6x the time for a 6 % larger file (docs/performance.md).
    int zip_level = 1;
    int threads = 0;  // OpenEXR global thread pool size for compression; 0 = hardware threads
};

// Writes fb to path (atomically: temp file + rename). Requires width, height > 0, at least one
// channel, unique non-empty channel names and width*height values per channel. Half channels:
// finite values are clamped to +-65504, NaN is written as 0.
// Attributes: worldToCamera, worldToNDC (m44f, Imath row-vector layout of the glm matrices),
// framesPerSecond (rational), render:frame (int), render:spp (int), render:seconds (float),
// render:<key> (string) for every fb.extra entry, render:<key> (float) for every fb.extra_floats
// entry, chromaticities (Rec.709 primaries, D65 white) and every fb.attributes entry as a string
// attribute under its own name (cryptomatte/<key>/manifest, software, ...; a name the header
// already has is skipped).
Expected<void> write_exr(const FrameImage& fb, const std::filesystem::path& path, const ExrOptions& options = {});

struct ExrReadOptions {
    std::vector<std::string> channels;      // read only these (those the file has); empty = all
    uint64_t max_samples = uint64_t{1} << 30;  // width * height * channels read, checked from the header
};

// Reads any scanline/tiled single-part EXR: the channels as float (in file order, i.e. sorted by
// name), half flag from the file, and the attributes above back into the FrameImage fields (other
// string attributes into fb.attributes, render:<key> floats into fb.extra_floats).
Expected<FrameImage> read_exr(const std::filesystem::path& path, const ExrReadOptions& options = {});

}  // namespace md3r
