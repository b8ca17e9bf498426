// renderer/shot/build_steps.h — the steps of build_shot, one file each: props (shot_props.cpp),
// lights (shot_lights.cpp), camera path and render settings (shot_camera.cpp). Internal to the module.
#pragma once

#include <string>
#include <vector>

#include "renderer/shot/shot.h"

namespace md3r {

// The error of a scene record at its source location.
inline Error located(const SourceLoc& loc, const std::string& msg) { return Error(loc, msg); }

// Index of a light.group / material.group in the scene's group list (0 = "default").
uint8_t group_index(const std::vector<std::string>& groups, const std::optional<SceneName>& group);

void add_props(const SceneDesc& desc, ShotState& state, std::vector<Error>& errors);
void add_lights(const SceneDesc& desc, ShotState& state, std::vector<Error>& errors);
// The camera path of desc.camera (characters must be loaded: targets may follow them); a
// turntable that spins the characters sets their placement over time.
void build_camera(Shot& shot, std::vector<Error>& errors);
RenderSettings render_settings_of(const SceneRender& render);

}  // namespace md3r
