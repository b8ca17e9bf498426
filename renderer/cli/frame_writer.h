// renderer/cli/frame_writer.h — writing a rendered frame: EXR (all channels) plus an optional
// PNG preview, both through temp files + rename.
#pragma once

#include <filesystem>

#include "loaders/base/expected.h"
#include "renderer/core/frame_image.h"
#include "renderer/output/view_transform.h"

namespace md3r::cli {

struct FrameOutputs {
    std::filesystem::path exr;       // required
    std::filesystem::path preview;   // empty = none
    float exposure = 0.0f;
    bool keep_alpha = false;          // PNG keeps the film's alpha (transparent film)
    bool over_backdrop = false;       // preview = the frame composited over kPreviewBackdrop (shadow catcher)
    ViewTransform view = ViewTransform::Standard;  // the preview's tone curve
};

Expected<void> write_frame_outputs(const FrameImage& image, const FrameOutputs& out);

// "WxH" → width, height (1..16384).
Expected<void> parse_resolution(const std::string& s, int& w, int& h);

}  // namespace md3r::cli
