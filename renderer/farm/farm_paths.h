// renderer/farm/farm_paths.h — where a scene's frames land: the output pattern a farm command
// checks (scene output.path resolved against the scene folder, or an explicit --out), and the
// frames found on disk for a pattern.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "loaders/base/expected.h"
#include "loaders/scene/scene_desc.h"

namespace md3r {

struct FarmScene {
    SceneDesc desc;
    std::filesystem::path path;  // absolute
};

// Reads and parses a scene file (errors as "scene.toml:3:1: ...").
Expected<FarmScene> load_farm_scene(const std::filesystem::path& scene_file);

// The absolute EXR pattern: `out_override` (relative to the working directory) when not empty,
// else the scene's output.path (relative to the scene folder).
std::filesystem::path resolve_output_pattern(const FarmScene& scene, const std::string& out_override);

// Frames for a command: the spec when given (clamped to the scene range: error if nothing is left),
// else the scene's whole range.
Expected<std::vector<int>> frames_for_scene(const FarmScene& scene, const std::string& spec);

// Frame numbers whose file exists for `pattern` (placeholder in the file name), sorted.
std::vector<int> frames_on_disk(const std::filesystem::path& pattern);

}  // namespace md3r
