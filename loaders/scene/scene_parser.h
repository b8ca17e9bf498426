// loaders/scene/scene_parser.h — public entry points of the scene-file module.
//
// parse_scene turns TOML text into a SceneDesc, gathering ALL errors of the file (unknown or
// unused keys with suggestions, type, range and enum errors, missing/conflicting keys) as
// located "shot.toml:14:9: message" errors. Nothing throws out of this module.
// apply_override / the setters change a parsed scene the way `--set key=value` and CLI flags do:
// the scene is re-validated as a whole, and the SceneDesc is left unchanged on error.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "loaders/base/expected.h"
#include "loaders/scene/scene_desc.h"

namespace md3r {

// Returns the scene or the first error (in file order); `all_errors` (if given) receives every
// error. `file_name` is the name used in messages; `scene_dir` is the folder relative paths are
// resolved against (made absolute here).
Expected<SceneDesc> parse_scene(std::string_view text, std::string_view file_name,
                                const std::filesystem::path& scene_dir,
                                std::vector<Error>* all_errors = nullptr);

// The most pixels a frame may have (8K UHD, 7680 x 4320): film + frame image take about 180 bytes a
// pixel, so a frame stays under 6 GiB whatever the scene file says.
inline constexpr uint64_t kMaxRenderPixels = 7680ull * 4320ull;

// The largest scene file read or parsed (16 MiB).
inline constexpr uint64_t kMaxSceneFileBytes = 16u << 20;

// Reads a scene file's text, refusing files over kMaxSceneFileBytes from their size before reading:
// "big.toml: scene file is N bytes, more than the 16777216-byte limit".
Expected<std::string> read_scene_file(const std::filesystem::path& path);

// One error per line, "file:line:col: message".
std::string format_errors(const std::vector<Error>& errors);

// Every key the parser accepts ("render.resolution", "character.track.legs", ...), with the
// documentation facts; docs/scene-format.md documents exactly this list (a test checks it).
struct KeySpec {
    std::string key;
    std::string type;
    std::string default_value;
    std::string meaning;
};
const std::vector<KeySpec>& scene_key_specs();

// `--set render.spp=16`: the value is TOML (`16`, `[1280, 720]`, `"out/a.####.exr"`); a value that
// is not valid TOML is taken as a bare string (`render.filter=box`). Keys inside arrays of tables
// ([[character]], [[light]], ...) cannot be overridden. Setting one of a group of alternatives
// replaces the others (frames.range vs start/end, camera.fov vs focal_length/sensor_height).
Expected<void> apply_override(SceneDesc& scene, std::string_view key_eq_value);

// Typed setters for CLI flags (same validation as the scene file).
Expected<void> set_spp(SceneDesc& scene, int spp);
Expected<void> set_resolution(SceneDesc& scene, int width, int height);
Expected<void> set_frames(SceneDesc& scene, int start, int end);
// --out: like output.path (relative = relative to the scene folder), except that a relative pattern
// climbing out of the scene folder is allowed (made absolute); NUL bytes / overlong still refused.
Expected<void> set_output_path(SceneDesc& scene, const std::string& pattern);
Expected<void> set_threads(SceneDesc& scene, int threads);

}  // namespace md3r
