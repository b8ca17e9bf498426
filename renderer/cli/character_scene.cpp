// renderer/cli/character_scene.cpp — the one-character scene description of preview and export.
#include "renderer/cli/character_scene.h"

namespace md3r::cli {

Expected<SceneDesc> character_scene(const CharacterArgs& a) {
    SceneDesc d;
    if (auto r = apply_asset_options(a.assets, d.assets); !r) return fail(r.error());
    SceneCharacter c;
    c.name = "player";
    c.model = a.player;
    c.skin = a.skin.empty() ? "default" : a.skin;
    c.team = a.team;
    c.weapon = a.weapon;
    c.lod = a.lod;
    SceneTrack t;
    t.at_seconds = -a.time;  // started `time` seconds before frame 0 (the clock's time 0)
    t.legs = SceneName{a.legs, {}};
    t.torso = SceneName{a.torso, {}};
    c.tracks.push_back(t);
    d.characters.push_back(std::move(c));
    d.frames.start = d.frames.end = 0;
    d.camera.shutter_open = d.camera.shutter_close = 0.0f;
    d.camera.time_samples = 1;
    return d;
}

}  // namespace md3r::cli
