// renderer/cli/denoise_sequence.cpp — the denoiser over a frame sequence (denoise_sequence.h): a
// window of loaded and prepared frames slides along the frame numbers, so each frame is read and
// prepared once and serves up to 2 * temporal_frames + 1 outputs.
#include "renderer/cli/denoise_sequence.h"

#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>

#include "renderer/cli/command_registry.h"
#include "renderer/cli/frame_writer.h"
#include "renderer/denoise/frame_denoise.h"
#include "renderer/farm/frame_pattern.h"
#include "renderer/output/exr_writer.h"

namespace md3r::cli {

namespace {

struct LoadedFrame {
    std::string path;
    FrameImage img;
    PreparedDenoiseFrame prepared;  // only in a temporal pass
};

// Frames by number, read (and prepared) on first use; nullopt = not on disk. Every frame must have
// the size of the first one read.
class FrameWindow {
public:
    FrameWindow(const SequenceDenoiseJob& job) : job_(job) {}

    // The frame, nullptr when its file does not exist; an error (located at the file) when it cannot
    // be read, has another size or lacks the denoiser's channels.
    Expected<const LoadedFrame*> get(int frame) {
        auto it = cache_.find(frame);
        if (it == cache_.end()) {
            MD3R_TRY(std::optional<LoadedFrame> f, load(frame));
            it = cache_.emplace(frame, std::move(f)).first;
        }
        return it->second ? &*it->second : nullptr;
    }

    std::string path_of(int frame) const { return *expand_frame_pattern(job_.in_pattern, frame); }

    // Drops the frames below `frame` (the frames are visited in ascending order).
    void forget_below(int frame) { cache_.erase(cache_.begin(), cache_.lower_bound(frame)); }

private:
    Expected<std::optional<LoadedFrame>> load(int frame) {
        LoadedFrame f;
        f.path = path_of(frame);
        std::error_code ec;
        if (!std::filesystem::exists(f.path, ec)) return std::optional<LoadedFrame>{};
        MD3R_TRY(f.img, read_exr(f.path));
        if (size_from_.empty()) {
            size_from_ = f.path;
            width_ = f.img.width;
            height_ = f.img.height;
        } else if (f.img.width != width_ || f.img.height != height_) {
            return fail(SourceLoc{f.path}, "frame is " + std::to_string(f.img.width) + "x" + std::to_string(f.img.height) +
                                               ", but " + size_from_ + " is " + std::to_string(width_) + "x" +
                                               std::to_string(height_) + " (a sequence must have one size)");
        }
        if (job_.temporal) {
            MD3R_TRY(DenoiseInput in, denoise_input_of(f.img, f.path));
            MD3R_TRY(f.prepared, prepare_denoise(std::move(in), job_.opt, f.path));
        }
        return std::optional<LoadedFrame>(std::move(f));
    }

    const SequenceDenoiseJob& job_;
    std::map<int, std::optional<LoadedFrame>> cache_;
    std::string size_from_;
    int width_ = 0, height_ = 0;
};

int status_of(const Error& e, std::ostream& err) {
    err << "md3render denoise: " << e.str() << "\n";
    return e.transient() ? kExitTransient : kExitUsage;
}

// The neighbours of `cur` (frame f) that exist, prev before next, nearest first; `note` lists the
// missing ones.
Expected<std::vector<TemporalNeighbour>> neighbours_of(FrameWindow& window, const LoadedFrame& cur, int f,
                                                       int radius, std::string& note) {
    std::vector<TemporalNeighbour> nbs;
    for (int d = 1; d <= radius; ++d)
        for (int g : {f - d, f + d}) {
            MD3R_TRY(const LoadedFrame* nb, window.get(g));
            if (!nb) {
                note += (note.empty() ? "" : ", ") + std::string("frame ") + std::to_string(g) + " not on disk";
                continue;
            }
            MD3R_TRY(std::vector<float> offset, reprojection_offsets(cur.img, g - f, cur.path));
            nbs.push_back({&nb->prepared, std::move(offset)});
        }
    return nbs;
}

// Denoises frame f (already loaded as cur) and writes it; the line on `out` says what was used.
int denoise_one(const SequenceDenoiseJob& job, FrameWindow& window, const LoadedFrame& cur, int f, std::ostream& out,
                std::ostream& err) {
    FrameImage img = cur.img;
    std::string note;
    size_t used = 0;
    if (job.temporal) {
        auto nbs = neighbours_of(window, cur, f, std::max(job.opt.temporal_frames, 1), note);
        if (!nbs) return status_of(nbs.error(), err);
        used = nbs->size();
        if (auto r = denoise_frame_temporal(img, cur.prepared, *nbs, job.opt, cur.path); !r)
            return status_of(r.error(), err);
    } else if (auto r = denoise_frame(img, job.opt, cur.path); !r) {
        return status_of(r.error(), err);
    }
    FrameOutputs o;
    o.exr = *expand_frame_pattern(job.out_pattern, f);
    if (!job.preview_pattern.empty()) o.preview = *expand_frame_pattern(job.preview_pattern, f);
    o.exposure = job.exposure;
    if (auto r = write_frame_outputs(img, o); !r) {
        err << "md3render denoise: " << r.error().str() << "\n";
        return r.error().transient() ? kExitTransient : kExitRenderError;
    }
    out << "wrote " << o.exr.string() << " (frame " << f;
    if (job.temporal) out << ", " << used << " neighbour frame(s)" << (note.empty() ? "" : ": " + note);
    out << "; denoised in " << img.extra["denoise_seconds"] << " s)" << std::endl;
    return kExitOk;
}

}  // namespace

int run_denoise_sequence(const SequenceDenoiseJob& job, std::ostream& out, std::ostream& err) {
    FrameWindow window(job);
    const int radius = job.temporal ? std::max(job.opt.temporal_frames, 1) : 0;
    size_t written = 0, missing = 0;
    for (int f : job.frames) {
        window.forget_below(f - radius);
        auto cur = window.get(f);
        if (!cur) return status_of(cur.error(), err);
        if (!*cur) {
            err << "md3render denoise: frame " << f << ": " << window.path_of(f) << " not on disk, skipped\n";
            ++missing;
            continue;
        }
        if (const int s = denoise_one(job, window, **cur, f, out, err); s != kExitOk) return s;
        ++written;
    }
    if (written == 0) {
        err << "md3render denoise: none of the " << job.frames.size() << " frame(s) of " << job.in_pattern
            << " is on disk\n";
        return kExitUsage;
    }
    out << "denoised " << written << " frame(s)" << (job.temporal ? " (temporal)" : "");
    if (missing) out << ", " << missing << " missing";
    out << std::endl;
    return kExitOk;
}

}  // namespace md3r::cli
