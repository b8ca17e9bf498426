// renderer/farm/farm_paths.h — which frames a command renders or checks and where they land: the one
// resolution of --frames / --frame-start/end/step / --out against a scene that `render`, `submit` and
// `farm-status` all use, and the frames found on disk for a pattern.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "loaders/base/expected.h"
#include "loaders/scene/scene_desc.h"

namespace md3r {

struct FarmScene {
    SceneDesc desc;
    std::filesystem::path path;  // absolute
};

// Reads and parses a scene file (errors as "scene.toml:3:1: ...") and applies `--set key=value`
// overrides as `render` does, so that frames and outputs resolve like the tasks' own.
Expected<FarmScene> load_farm_scene(const std::filesystem::path& scene_file,
                                    const std::vector<std::string>& overrides = {});

// What the command line asked for.
struct FrameRequest {
    std::string spec;                    // --frames (empty: not given)
    std::optional<int> start, end;       // --frame-start / --frame-end
    int step = 1;                        // --frame-step
    std::string out;                     // --out: EXR pattern, relative to the working directory
};

struct FramePlan {
    std::vector<int> frames;               // ascending, inside the scene's [frames] range
    std::vector<int> dropped;              // requested frames outside the range (not rendered)
    std::filesystem::path exr_pattern;     // absolute
    std::filesystem::path preview_pattern; // absolute (--out's name with .png, else output.preview_path)
    std::filesystem::path exr(int frame) const;
    std::filesystem::path preview(int frame) const;
};

// Frames: --frames (expanded, frames outside the scene range dropped), else --frame-start/end/step
// clamped to the range, else the whole range; an error (usage) when nothing is left. Outputs: --out
// when given (any folder; a still name without #### is fine for one frame), else output.path and
// output.preview_path relative to scene.scene_dir. A pattern without a frame number for more than one
// frame is an error.
Expected<FramePlan> plan_frames(const SceneDesc& scene, const FrameRequest& request);

// Frame numbers whose file exists for `pattern` (placeholder in the file name), sorted.
std::vector<int> frames_on_disk(const std::filesystem::path& pattern);

// The frames a command over a pattern's files works on: `spec` parsed (docs/cli.md) when given, else
// every frame on disk; fails (a usage error) on a bad spec or when no file matches.
Expected<std::vector<int>> requested_frames(const std::string& spec, const std::filesystem::path& pattern);

}  // namespace md3r
