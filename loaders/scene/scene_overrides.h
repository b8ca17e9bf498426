// loaders/scene/scene_overrides.h — internal: `--set key=value` applied to the parsed TOML tree
// before conversion, and the whole-scene rebuild used by apply_override and the setters.
#pragma once

#include <string>
#include <vector>

#include "loaders/base/expected.h"
#include "loaders/scene/scene_desc.h"
#include "loaders/scene/toml_access.h"

namespace md3r::scene_detail {

// Sets one key of `root` from "key=value"; errors are located at "--set key=value".
void apply_override_text(toml::table& root, const std::string& key_eq_value, ParseCtx& ctx);

// Parses text, applies overrides in order, converts; all errors gathered and sorted.
Expected<SceneDesc> build_scene(std::string_view text, std::string_view file_name,
                                const std::filesystem::path& scene_dir, const std::vector<std::string>& overrides,
                                std::vector<Error>* all_errors);

// A TOML basic string literal for `s` ("..." with escapes).
std::string toml_quote(const std::string& s);

}  // namespace md3r::scene_detail
