// renderer/cli/frame_writer.cpp — EXR + preview output of one frame.
#include "renderer/cli/frame_writer.h"

#include <cstdio>

#include "renderer/output/exr_writer.h"
#include "renderer/output/preview_writer.h"

namespace md3r::cli {

Expected<void> write_frame_outputs(const FrameImage& image, const FrameOutputs& out) {
    if (auto r = write_exr(image, out.exr); !r) return fail(r.error());
    if (!out.preview.empty()) {
        PreviewOptions p;
        p.exposure = out.exposure;
        p.keep_alpha = out.keep_alpha && !out.over_backdrop;
        if (out.over_backdrop) p.background = vec3(kPreviewBackdrop);
        p.view = out.view;
        if (auto r = write_preview(image, out.preview, p); !r) return fail(r.error());
    }
    return {};
}

Expected<void> parse_resolution(const std::string& s, int& w, int& h) {
    int a = 0, b = 0;
    char x = 0, extra = 0;
    if (std::sscanf(s.c_str(), "%d%c%d%c", &a, &x, &b, &extra) != 3 || (x != 'x' && x != 'X') || a < 1 || b < 1 ||
        a > 16384 || b > 16384)
        return fail(Error("bad resolution '" + s + "' (expected WxH, e.g. 640x480, each 1..16384)"));
    w = a;
    h = b;
    return {};
}

}  // namespace md3r::cli
