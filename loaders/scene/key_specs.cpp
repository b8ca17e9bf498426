// loaders/scene/key_specs.cpp — the list of every key the scene parser accepts.
//
// TableReader::finish() derives each table's allowed keys from this list, so a key missing here is
// rejected as unknown; docs/scene-format.md documents exactly this list (scene_docs_test checks).
#include <algorithm>

#include "loaders/scene/scene_parser.h"
#include "loaders/scene/toml_access.h"

namespace md3r {

namespace {

// [render]: sampling, film and output encoding.
void add_render_keys(std::vector<KeySpec>& v) {
    v.insert(v.end(), {
        {"render.resolution", "[int, int]", "[960, 540]", "image width and height in pixels (1..16384 each)"},
        {"render.spp", "int", "64", "samples per pixel (1..1048576)"},
        {"render.max_depth", "int", "8", "maximum path length in bounces (1..1024)"},
        {"render.light_samples", "int", "4", "shadow-ray samples at the first surface a camera ray hits (1..8): all to a lone light, shared among several by importance and size (at least 1 each, docs/sampling.md)"},
        {"render.seed", "int", "0", "random seed (>= 0); the same seed gives the same image"},
        {"render.threads", "int", "0", "worker threads, 0 = all hardware threads (0..1024)"},
        {"render.filter", "string", "\"gaussian\"", "pixel filter: box, gaussian, blackman-harris"},
        {"render.filter_radius", "float", "1.5", "filter radius in pixels (> 0 and <= 8)"},
        {"render.sampler", "string", "\"sobol\"", "sobol (Owen-scrambled, low discrepancy, per pixel), zsobol (the same shared by a tile in a scrambled Z order: blue-noise error) or independent"},
        {"render.adaptive", "bool", "true", "adaptive sampling: pixels stop when they and their neighbours have converged (spp is the cap; docs/sampling.md)"},
        {"render.noise_threshold", "float", "0.01", "adaptive: relative noise at which a pixel stops (> 0, <= 1)"},
        {"render.min_spp", "int", "0", "adaptive: samples before the first test, 0 = max(16, spp / 16)"},
        {"render.denoise", "bool", "false", "denoise the beauty (R,G,B; the noisy one is kept as noisy.R/G/B, docs/denoiser.md)"},
        {"render.bvh_update", "string", "\"auto\"", "per-frame BVH policy: auto, refit, rebuild"},
        {"render.transparent_film", "bool", "false", "background alpha 0 instead of the environment"},
        {"render.normal_decode", "string", "\"seed\"", "MD3 normal decoding: seed, engine, 256"},
        {"render.exposure", "float", "0.0", "exposure in stops applied to previews (-20..20)"},
        {"render.cryptomatte", "bool", "false", "write Cryptomatte object, material and asset mattes (docs/aovs.md)"},
        {"render.cryptomatte_levels", "int", "6", "Cryptomatte ids kept per pixel and layer (1..16)"},
        {"render.light_groups", "[string]", "-", "light group names in AOV order; when given, every group must be one of them"},
    });
}

// [output] and [frames].
void add_output_and_frame_keys(std::vector<KeySpec>& v) {
    v.insert(v.end(), {
        {"output.path", "string", "\"out/frame.####.exr\"", "EXR path pattern, #### or %04d = frame number"},
        {"output.preview", "bool", "true", "also write a PNG preview per frame"},
        {"output.view", "string", "\"standard\"", "previews' view transform: standard (sRGB, clipped) or filmic (docs/aovs.md)"},
        {"output.preview_path", "string", "output.path with .png", "PNG preview path pattern"},
        {"output.aovs", "[string]", "all", "AOVs to write: albedo, normal, depth, id, motion"},
        {"frames.range", "string", "\"1-1\"", "frame range \"A-B\" or \"N\" (exclusive with start/end)"},
        {"frames.start", "int", "1", "first frame (with frames.end, instead of range)"},
        {"frames.end", "int", "= start", "last frame, inclusive"},
        {"frames.fps", "float", "24", "frames per second; frame f is at time f / fps seconds"},
    });
}

// [camera], its keys and its turntable.
void add_camera_keys(std::vector<KeySpec>& v) {
    v.insert(v.end(), {
        {"camera.fov", "float", "40", "vertical field of view in degrees (exclusive with focal_length)"},
        {"camera.focal_length", "float", "-", "lens focal length in mm (instead of fov)"},
        {"camera.sensor_height", "float", "24", "sensor height in mm, used with focal_length"},
        {"camera.aperture", "float", "0", "f-stop, 0 = pinhole"},
        {"camera.focus_distance", "float", "0", "metres, 0 = distance to look_at"},
        {"camera.shutter", "[float, float]", "[-0.25, 0.25]", "shutter open/close in frames around the frame"},
        {"camera.time_samples", "int", "2", "motion time steps K (1..32)"},
        {"camera.up", "[float, float, float]", "[0, 1, 0]", "camera up vector"},
        {"camera.position", "[float, float, float]", "-", "static camera position (with look_at)"},
        {"camera.look_at", "[x,y,z] or string", "-", "static camera aim: a point, \"name\" or \"name:tag\""},
        {"camera.interpolation", "string", "\"linear\"", "camera key interpolation: linear, catmull-rom"},
        {"camera.key.frame", "float", "required", "frame of this camera key"},
        {"camera.key.position", "[float, float, float]", "required", "camera position at this key"},
        {"camera.key.look_at", "[x,y,z] or string", "required", "aim at this key (point, \"name\", \"name:tag\")"},
        {"camera.key.fov", "float", "camera.fov", "field of view at this key"},
        {"camera.key.focus_distance", "float", "camera.focus_distance", "focus distance at this key"},
        {"camera.key.aperture", "float", "camera.aperture", "f-stop at this key"},
        {"camera.turntable.target", "[x,y,z] or string", "required", "orbit centre: point, \"name\", \"name:tag\""},
        {"camera.turntable.radius", "float", "required", "orbit radius in metres (> 0)"},
        {"camera.turntable.height", "float", "0", "camera height above the target in metres"},
        {"camera.turntable.turns", "float", "1", "orbits over the frame range"},
        {"camera.turntable.start_angle", "float", "0", "start angle in degrees"},
        {"camera.turntable.tilt", "float", "0", "extra downward tilt in degrees"},
        {"camera.turntable.spin", "string", "\"camera\"", "what turns: camera, character"},
    });
}

// [assets] and [[character]] with its tracks.
void add_asset_and_character_keys(std::vector<KeySpec>& v) {
    v.insert(v.end(), {
        {"assets.base", "[string]", "[\"/usr/share/games/openarena/baseoa\"]", "game folders (all .pk3 inside)"},
        {"assets.pk3", "[string]", "[]", "extra .pk3 files, mounted after base"},
        {"assets.dirs", "[string]", "[]", "extra loose folders, mounted last (override)"},
        {"character.name", "string", "required", "unique name, referenced by camera and materials"},
        {"character.model", "string", "required", "player model name, e.g. \"sergei\""},
        {"character.skin", "string", "\"default\"", "skin name"},
        {"character.team", "string", "\"default\"", "team skin: default, red, blue"},
        {"character.weapon", "string", "\"\"", "weapon model name, \"\" = none"},
        {"character.position", "[float, float, float]", "[0, 0, 0]", "feet position in metres, Y up"},
        {"character.yaw", "float", "0", "heading in degrees (0 faces +Z)"},
        {"character.scale", "float", "1", "uniform scale (> 0)"},
        {"character.head_animates", "bool", "false", "apply the head tag's animation"},
        {"character.interpolation", "string", "\"linear\"", "vertex interpolation: linear, cubic"},
        {"character.lod", "int", "0", "level of detail: 0 full, 1 or 2 use lower_1.md3 / lower_2.md3 ..."},
        {"character.track.at", "float", "required*", "start time in seconds (or at_frame)"},
        {"character.track.at_frame", "float", "-", "start time as a frame number"},
        {"character.track.legs", "string", "-", "LEGS_* animation"},
        {"character.track.torso", "string", "-", "TORSO_* animation"},
        {"character.track.both", "string", "-", "BOTH_* animation (exclusive with legs/torso)"},
        {"character.track.speed", "float", "1", "playback speed (> 0)"},
    });
}

// [[light]].
void add_light_keys(std::vector<KeySpec>& v) {
    v.insert(v.end(), {
        {"light.type", "string", "required", "environment, sun, sphere, quad"},
        {"light.color", "[float, float, float]", "[1, 1, 1]", "linear RGB colour (>= 0)"},
        {"light.intensity", "float", "1 (sun 3)", "multiplier; sun: irradiance in W/m2"},
        {"light.map", "string", "-", "environment: .hdr/.exr map (instead of color)"},
        {"light.rotation", "float", "0", "environment: rotation about Y in degrees"},
        {"light.direction", "[float, float, float]", "required", "sun: direction towards the sun"},
        {"light.angular_diameter", "float", "0.53", "sun: angular diameter in degrees"},
        {"light.position", "[float, float, float]", "required", "sphere centre / quad corner"},
        {"light.radius", "float", "required", "sphere radius in metres (> 0)"},
        {"light.u", "[float, float, float]", "required", "quad: first edge vector"},
        {"light.v", "[float, float, float]", "required", "quad: second edge vector"},
        {"light.camera", "bool", "true", "seen by camera rays (false: lights the shot without showing)"},
        {"light.shadow", "bool", "true", "its light is shadowed by occluders (false: shines through them)"},
        {"light.diffuse", "bool", "true", "reflected by diffuse surfaces"},
        {"light.specular", "bool", "true", "reflected by the specular (GGX) lobes"},
        {"light.group", "string", "\"default\"", "light group: its light goes to the AOV lightgroup_<group> (docs/aovs.md)"},
    });
}

// [[prop]], [ground] and [[material]].
void add_prop_ground_material_keys(std::vector<KeySpec>& v) {
    v.insert(v.end(), {
        {"prop.file", "string", "required", "glTF (.gltf/.glb) file"},
        {"prop.position", "[float, float, float]", "[0, 0, 0]", "translation in metres"},
        {"prop.rotation", "[float, float, float]", "[0, 0, 0]", "degrees, matrix Ry * Rx * Rz"},
        {"prop.scale", "float or [float, float, float]", "1", "uniform or per-axis scale (> 0)"},
        {"ground.enabled", "bool", "true", "draw the ground plane"},
        {"ground.height", "float", "0", "ground height (Y) in metres"},
        {"ground.size", "float", "50", "side of the square ground in metres (> 0)"},
        {"ground.color", "[float, float, float]", "[0.5, 0.5, 0.5]", "albedo (0..1)"},
        {"ground.shadow_catcher", "bool", "false", "ground only catches shadows: the frame is a premultiplied layer for a plate (docs/material.md)"},
        {"material.character", "string", "required", "[[character]] name"},
        {"material.surface", "string", "required", "MD3 surface name or \"*\""},
        {"material.roughness", "float", "-", "roughness override (0..1)"},
        {"material.specular", "float", "-", "specular override (0..1)"},
        {"material.emission", "[float, float, float]", "-", "emitted radiance (>= 0)"},
        {"material.group", "string", "\"default\"", "light group of the light the surfaces emit (docs/aovs.md)"},
    });
}

std::vector<KeySpec> all_key_specs() {
    std::vector<KeySpec> v;
    add_render_keys(v);
    add_output_and_frame_keys(v);
    add_camera_keys(v);
    add_asset_and_character_keys(v);
    add_light_keys(v);
    add_prop_ground_material_keys(v);
    return v;
}

}  // namespace

const std::vector<KeySpec>& scene_key_specs() {
    static const std::vector<KeySpec> specs = all_key_specs();
    return specs;
}

namespace scene_detail {

std::vector<std::string> spec_children(std::string_view path) {
    std::vector<std::string> out;
    const std::string prefix = path.empty() ? std::string() : std::string(path) + ".";
    for (const auto& s : scene_key_specs()) {
        if (s.key.compare(0, prefix.size(), prefix) != 0) continue;
        std::string rest = s.key.substr(prefix.size());
        std::string child = rest.substr(0, rest.find('.'));
        if (std::find(out.begin(), out.end(), child) == out.end()) out.push_back(child);
    }
    return out;
}

}  // namespace scene_detail
}  // namespace md3r
