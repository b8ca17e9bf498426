// loaders/scene/scene_sections.h — internal: one parse function per scene-file section.
//
// Each reads its TOML table(s) into the SceneDesc and reports every problem into the ParseCtx;
// none stops at the first error. Called by scene_parser.cpp in dependency order (frames before
// characters, characters before camera and materials).
#pragma once

#include <optional>
#include <string>

#include "loaders/scene/scene_desc.h"
#include "loaders/scene/toml_access.h"

namespace md3r::scene_detail {

void parse_render(TableReader& r, SceneRender& out);
void parse_frames(TableReader& r, SceneFrames& out);
void parse_output(TableReader& r, const SceneFrames& frames, SceneOutput& out);
void parse_assets(TableReader& r, SceneAssets& out);
void parse_ground(TableReader& r, SceneGround& out);
void parse_character(TableReader& r, double fps, SceneCharacter& out);
void parse_camera(TableReader& r, const SceneDesc& scene, SceneCamera& out);
void parse_light(TableReader& r, SceneLight& out);
void parse_prop(TableReader& r, SceneProp& out);
void parse_material(TableReader& r, const SceneDesc& scene, SceneMaterial& out);

// Light group names: valid channel names, declared ones unique, references declared (when
// render.light_groups is given), at most kMaxSceneLightGroups named groups.
void check_light_groups(const SceneDesc& scene, ParseCtx& ctx);

// Cryptomatte and light group AOVs of one frame stay under kMaxAovMiB: per pixel a Cryptomatte
// level takes 3 layers x (id, coverage) floats in the film and again in the frame image, a light
// group 3 floats in each.
inline constexpr uint64_t kCryptoBytesPerLevel = 3 * 2 * 4 * 2;
inline constexpr uint64_t kLightGroupBytes = 3 * 4 * 2;
inline constexpr uint64_t kMaxAovMiB = 4096;
void check_aov_memory(const SceneDesc& scene, ParseCtx& ctx);

// "name" / "name:tag" / [x, y, z] with the character name checked against the scene.
std::optional<SceneTarget> parse_target(const toml::node& n, const std::string& what, const SceneDesc& scene,
                                         ParseCtx& ctx);
// Error (with suggestion) unless `name` is a [[character]] of the scene.
bool check_character_name(const std::string& name, const SourceLoc& loc, const std::string& what,
                          const SceneDesc& scene, ParseCtx& ctx);

// Bounds on any typed path (bytes): the whole path (PATH_MAX) and one component (NAME_MAX).
inline constexpr size_t kMaxPathChars = 4096;
inline constexpr size_t kMaxComponentChars = 255;

// Error (located at `loc`, `what` names the key) for a NUL byte or an overlong path/component.
bool check_path_text(const std::string& typed, const SourceLoc& loc, const std::string& what, ParseCtx& ctx);

// A user-typed input path (asset, prop, environment map): absolute paths are kept as typed
// (normalized); relative ones are resolved against the scene folder and must stay inside it,
// also after following symbolic links.
std::optional<std::filesystem::path> resolve_input_path(const std::string& typed, const SourceLoc& loc,
                                                        const std::string& what, ParseCtx& ctx);

// An output pattern (output.path / preview_path): check_path_text, and a relative pattern must not
// climb out of the scene folder (lexically). Absolute patterns may point anywhere.
bool check_output_pattern(const std::string& typed, const SourceLoc& loc, const std::string& what, ParseCtx& ctx);

// "####" run or printf "%d" / "%0Nd" present.
bool has_frame_placeholder(const std::string& pattern);

}  // namespace md3r::scene_detail
