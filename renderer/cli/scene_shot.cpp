// renderer/cli/scene_shot.cpp — SceneDesc → Shot (assets, timelines, camera, lights) and per-frame rendering.
#include "renderer/cli/scene_shot.h"

#include "renderer/cli/frame_metadata.h"

#include <algorithm>
#include <cctype>

#include "loaders/gltf/gltf_reader.h"
#include "loaders/image/image_reader.h"
#include "loaders/q3/player_files.h"
#include "loaders/q3/player_model.h"
#include "loaders/scene/suggest.h"
#include "renderer/denoise/frame_denoise.h"
#include "renderer/light/area_lights.h"
#include "renderer/light/environment.h"
#include "renderer/light/sun.h"
#include "renderer/texture/texture.h"

namespace md3r::cli {

namespace {

Error located(const SourceLoc& loc, const std::string& msg) { return Error(loc, msg); }

// " (did you mean 'y'?); available: a, b, c" for a name that is not among `known`.
std::string suggestion(const std::string& name, const std::vector<std::string>& known) {
    std::string msg;
    if (auto s = closest_name(name, known)) msg += " (did you mean '" + *s + "'?)";
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    return msg + "; available: " + (list.empty() ? "none" : list);
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

bool contains(const std::vector<std::string>& v, const std::string& name) {
    return std::any_of(v.begin(), v.end(), [&](const std::string& k) { return lower(k) == lower(name); });
}

// The player, skin and weapon names of a character exist, checked before loading so each error sits
// on its own key of the scene file and suggests the closest existing name.
bool check_character_names(const Vfs& vfs, const SceneCharacter& sc, std::vector<Error>& errors) {
    std::string model = sc.model, skin = sc.skin;
    if (auto slash = model.find('/'); slash != std::string::npos) {
        if (skin == "default") skin = model.substr(slash + 1);
        model = model.substr(0, slash);
    }
    const std::string who = "character '" + sc.name + "': ";
    if (!find_player_files(vfs, model)) {
        errors.push_back(located(sc.model_loc, who + "unknown player '" + model + "'" + suggestion(model, list_players(vfs))));
        return false;
    }
    bool ok = true;
    const auto skins = list_skins(vfs, model);
    // "default" is optional: a model without it uses its first skin (with a warning).
    if (skin != "default" && !contains(skins, skin)) {
        errors.push_back(located(sc.skin_loc, who + "player '" + model + "' has no skin '" + skin + "'" + suggestion(skin, skins)));
        ok = false;
    }
    if (!sc.weapon.empty()) {
        const auto weapons = list_weapons(vfs);
        if (!contains(weapons, sc.weapon)) {
            errors.push_back(located(sc.weapon_loc, who + "unknown weapon '" + sc.weapon + "'" + suggestion(lower(sc.weapon), weapons)));
            ok = false;
        }
    }
    return ok;
}

// The animation timeline of one character → AnimPlay lists per channel.
void build_timeline(const SceneCharacter& sc, ShotCharacter& c, std::vector<Error>& errors) {
    std::vector<AnimStart> legs, torso;
    auto add = [&](const SceneName& n, bool is_legs, double at, double speed, std::vector<AnimStart>& dst) {
        auto id = parse_channel_anim(n.name, is_legs);
        if (!id) { errors.push_back(located(n.loc, id.error().message)); return; }
        dst.push_back({*id, at, speed});
    };
    for (const SceneTrack& t : sc.tracks) {
        if (t.both) {
            auto id = anim_from_name(t.both->name);
            if (!id || anim_part(*id) != AnimPart::Both) {
                std::string hint = id ? "'both' takes a BOTH_* animation" : "did you mean " + suggest_anim_name(t.both->name) + "?";
                errors.push_back(located(t.both->loc, "unknown animation '" + t.both->name + "' (" + hint + ")"));
                continue;
            }
            legs.push_back({*id, t.at_seconds, t.speed});
            torso.push_back({*id, t.at_seconds, t.speed});
        }
        if (t.legs) add(*t.legs, true, t.at_seconds, t.speed, legs);
        if (t.torso) add(*t.torso, false, t.at_seconds, t.speed, torso);
    }
    if (legs.empty()) legs.push_back({AnimId::LEGS_IDLE, 0.0, 1.0});
    if (torso.empty()) torso.push_back({AnimId::TORSO_STAND, 0.0, 1.0});
    CharacterRig timeline = make_rig(c.model, legs, torso, {});
    c.rig.legs = timeline.legs;
    c.rig.torso = timeline.torso;
}

Material material_from_gltf(const GltfScene& g, int index, ShotState& state, const AlphaMask** mask) {
    Material m;
    if (index < 0 || index >= static_cast<int>(g.materials.size())) return m;
    const GltfMaterial& gm = g.materials[index];
    m.base_factor = vec3(gm.base_color_factor);
    m.roughness = gm.roughness;
    m.two_sided = gm.double_sided;
    m.emission = gm.emissive_factor;
    if (gm.base_color_image >= 0 && gm.base_color_image < static_cast<int>(g.images.size())) {
        const GltfImage& gi = g.images[gm.base_color_image];
        std::string name = gi.name + (gi.mime_type == "image/jpeg" ? ".jpg" : ".png");
        auto img = decode_image(gi.encoded, name);
        if (img && state.reserve_texture_pixels(*img)) {
            m.base = Texture::create(*img);
            if (gm.alpha_mode == GltfMaterial::AlphaMode::Mask) {
                *mask = state.own_mask(std::make_unique<AlphaMask>(make_alpha_mask(*img, AlphaMask::Func::GE128)));
                m.kind = Material::Cutout;
                m.alpha_cutoff = gm.alpha_cutoff;
            }
        } else if (!img) {
            state.diagnostics().warn({}, img.error().str());
        }
    }
    if (gm.alpha_mode == GltfMaterial::AlphaMode::Blend) m.kind = Material::Translucent;
    return m;
}

mat4 prop_matrix(const SceneProp& p) {
    mat4 m = glm::translate(mat4(1.0f), p.position);
    m = glm::rotate(m, glm::radians(p.rotation_deg.y), vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(p.rotation_deg.x), vec3(1, 0, 0));
    m = glm::rotate(m, glm::radians(p.rotation_deg.z), vec3(0, 0, 1));
    return glm::scale(m, p.scale);
}

void add_props(const SceneDesc& desc, ShotState& state, std::vector<Error>& errors) {
    for (const SceneProp& p : desc.props) {
        Diagnostics d;
        auto g = read_gltf(p.file, GltfLimits{}, d);
        state.diagnostics().append(d);  // the prop's warnings (skipped primitives, dropped normals, ...)
        if (!g) { errors.push_back(located(p.loc, g.error().str())); continue; }
        const mat4 m = prop_matrix(p);
        const std::string object = state.mattes().prop_object(p.file.stem().string());
        const mat3 nm = glm::transpose(glm::inverse(mat3(m)));
        for (const GltfPrimitive& prim : g->primitives) {
            if (prim.indices.empty() || prim.positions.empty()) continue;
            auto mesh = std::make_unique<TriangleMesh>();
            const bool has_n = prim.normals.size() == prim.positions.size();
            mesh->allocate(static_cast<uint32_t>(prim.positions.size()), 1, has_n);
            for (size_t i = 0; i < prim.positions.size(); ++i) {
                mesh->set_position(0, static_cast<uint32_t>(i), vec3(m * vec4(prim.positions[i], 1.0f)));
                if (has_n) mesh->normals[0][i] = glm::normalize(nm * prim.normals[i]);
            }
            if (glm::determinant(mat3(m)) < 0.0f) {
                std::vector<uint32_t> idx = prim.indices;
                for (size_t t = 0; t + 2 < idx.size(); t += 3) std::swap(idx[t + 1], idx[t + 2]);
                mesh->indices = idx;
            } else {
                mesh->indices = prim.indices;
            }
            if (prim.uvs.size() == prim.positions.size()) mesh->uvs = prim.uvs;
            const AlphaMask* mask = nullptr;
            Material mat = material_from_gltf(*g, prim.material, state, &mask);
            if (mask && mesh->uvs.empty()) { mask = nullptr; mat.kind = Material::Opaque; }
            mesh->alpha = mask;
            mesh->object_id = 2000;
            const int mi = prim.material;
            const bool named = mi >= 0 && mi < static_cast<int>(g->materials.size()) && !g->materials[mi].name.empty();
            state.mattes().assign(*mesh, object,
                                  named ? g->materials[mi].name : p.file.stem().string() + "/material" + std::to_string(mi),
                                  p.file.filename().string());
            state.add_static_mesh(std::move(mesh), std::move(mat));
        }
    }
}

// A world-space target (point, character centre, or tag) as a function of frame.
TargetFn make_target(const SceneTarget& t, Shot& shot, std::vector<Error>& errors) {
    if (t.kind == SceneTarget::Kind::Point) {
        vec3 p = t.point;
        return [p](double) { return p; };
    }
    ShotCharacter* c = shot.state->find_character(t.character);
    if (!c) {
        errors.push_back(located(t.loc, "unknown character '" + t.character + "'"));
        return [](double) { return vec3(0.0f); };
    }
    Shot* s = &shot;
    if (t.kind == SceneTarget::Kind::Character) {
        // The character's chest: tag_torso's world position, or the placement when missing.
        return [c, s](double frame) {
            vec3 p;
            if (tag_world_position(c->rig, "tag_torso", s->frame_to_ms(frame), p)) return p;
            return c->rig.placement.position;
        };
    }
    vec3 probe;
    if (!tag_world_position(c->rig, t.tag, 0.0, probe)) {
        errors.push_back(located(t.loc, "character '" + t.character + "' has no tag '" + t.tag +
                                            "' (tags: tag_torso, tag_head" + (c->rig.parts.weapon ? ", tag_weapon, tag_barrel" : ", tag_weapon") + ")"));
        return [](double) { return vec3(0.0f); };
    }
    std::string tag = t.tag;
    return [c, s, tag](double frame) {
        vec3 p(0.0f);
        tag_world_position(c->rig, tag, s->frame_to_ms(frame), p);
        return p;
    };
}

float fov_of(const SceneCamera& c) {
    if (c.focal_length_mm > 0.0f && c.sensor_height_mm > 0.0f) return fov_from_focal_length(c.focal_length_mm, c.sensor_height_mm);
    return c.fov_deg;
}
float aperture_of(const SceneCamera& c, float fstop) {
    if (fstop <= 0.0f) return 0.0f;
    float focal = c.focal_length_mm > 0.0f ? c.focal_length_mm
                                           : 0.5f * (c.sensor_height_mm > 0.0f ? c.sensor_height_mm : 24.0f) /
                                                 std::tan(glm::radians(fov_of(c)) * 0.5f);
    return aperture_radius_from_fstop(focal, fstop);
}

// Index of a light.group / material.group in the scene's group list (0 = "default").
uint8_t group_index(const std::vector<std::string>& groups, const std::optional<SceneName>& group) {
    if (!group) return 0;
    const auto it = std::find(groups.begin(), groups.end(), group->name);
    return it == groups.end() ? 0 : static_cast<uint8_t>(it - groups.begin());
}

void add_lights(const SceneDesc& desc, ShotState& state, std::vector<Error>& errors) {
    if (desc.lights.empty()) {
        state.add_default_lights();
        return;
    }
    RenderScene& scene = state.scene();
    for (const SceneLight& l : desc.lights) {
        const vec3 rad = l.color * l.intensity;
        std::shared_ptr<Light> light;
        switch (l.type) {
            case SceneLightType::Environment:
                if (l.map) {
                    auto img = read_image_file(*l.map);
                    if (!img) { errors.push_back(located(l.loc, img.error().str())); break; }
                    if (img->nonfinite_values > 0)
                        state.diagnostics().warn(SourceLoc{l.map->string()},
                                                 "environment map: " + std::to_string(img->nonfinite_values) +
                                                     " NaN/Inf channel values are treated as 0 (black)");
                    light = std::make_shared<EnvironmentMap>(*img, l.rotation_deg, l.intensity);
                } else {
                    light = std::make_shared<ConstantEnvironment>(rad);
                }
                break;
            case SceneLightType::Sun:
                light = std::make_shared<SunLight>(glm::normalize(l.direction), l.angular_diameter_deg, rad);
                break;
            case SceneLightType::Sphere:
                light = std::make_shared<SphereLight>(l.position, l.radius, rad);
                break;
            case SceneLightType::Quad:
                light = std::make_shared<QuadLight>(l.position, l.u, l.v, rad);
                break;
        }
        if (!light) continue;
        light->visibility = LightVisibility{l.camera, l.shadow, l.diffuse, l.specular};
        light->group = group_index(scene.light_groups, l.group);
        scene.lights.push_back(std::move(light));
    }
}

}  // namespace

std::vector<double> Shot::sample_frames(int frame) const {
    const auto& c = desc.camera;
    std::vector<double> out;
    if (time_samples <= 1) {
        out.push_back(frame + 0.5 * (c.shutter_open + c.shutter_close));
        return out;
    }
    for (int k = 0; k < time_samples; ++k)
        out.push_back(frame + c.shutter_open + (c.shutter_close - c.shutter_open) * k / double(time_samples - 1));
    return out;
}

std::unique_ptr<Shot> build_shot(const SceneDesc& desc, std::vector<Error>& errors) {
    auto shot = std::make_unique<Shot>();
    shot->desc = desc;
    shot->time_samples = std::max(1, desc.camera.time_samples);
    if (desc.camera.shutter_close <= desc.camera.shutter_open) shot->time_samples = 1;

    Vfs vfs;
    for (const auto& b : desc.assets.base)
        if (auto r = vfs.mount_base(b); !r) errors.push_back(located(desc.assets.loc, r.error().str()));
    for (const auto& p : desc.assets.pk3)
        if (auto r = vfs.mount_pk3(p); !r) errors.push_back(located(desc.assets.loc, r.error().str()));
    for (const auto& d : desc.assets.dirs)
        if (auto r = vfs.mount_dir(d); !r) errors.push_back(located(desc.assets.loc, r.error().str()));
    shot->state = std::make_unique<ShotState>(std::move(vfs));
    ShotState& st = *shot->state;

    Md3Options md3;
    md3.decode = desc.render.normal_decode == SceneNormalDecode::Engine   ? NormalDecode::Engine
                 : desc.render.normal_decode == SceneNormalDecode::Div256 ? NormalDecode::Div256
                                                                           : NormalDecode::Seed;
    for (const SceneCharacter& sc : desc.characters) {
        PlayerLoadOptions o;
        o.model = sc.model;
        o.skin = sc.skin == "default" ? "" : sc.skin;
        o.team = sc.team;
        o.weapon = sc.weapon;
        o.lod = sc.lod;
        o.md3 = md3;
        if (!check_character_names(st.vfs(), sc, errors)) continue;
        auto c = st.add_character(sc.name, o, shot->time_samples);
        if (!c) { errors.push_back(located(sc.model_loc, c.error().str())); continue; }  // keeps the file + offset
        (*c)->rig.placement = {sc.position, sc.yaw_deg, sc.scale};
        (*c)->rig.head_animates = sc.head_animates;
        (*c)->rig.cubic = sc.interpolation == SceneCharInterp::Cubic;
        build_timeline(sc, **c, errors);
    }
    st.scene().light_groups = scene_light_groups(desc);
    // Material overrides.
    for (const SceneMaterial& mo : desc.materials) {
        ShotCharacter* c = st.find_character(mo.character);
        if (!c) continue;  // the parser reported it
        int matched = 0;
        for (const auto& b : c->meshes.surfaces) {
            const PlayerPart* part = player_part(c->model, b.part);
            if (mo.surface != "*" && part->model.surfaces[b.surface].name != mo.surface) continue;
            Material& m = st.scene().materials[b.mesh->material];
            if (mo.roughness) m.roughness = *mo.roughness;
            if (mo.specular) m.specular = *mo.specular;
            if (mo.emission) m.emission = *mo.emission;
            if (mo.group) m.light_group = group_index(st.scene().light_groups, mo.group);
            ++matched;
        }
        if (matched == 0) errors.push_back(located(mo.loc, "character '" + mo.character + "' has no visible surface '" + mo.surface + "'"));
    }
    st.add_ground(desc.ground);
    add_props(desc, st, errors);
    add_lights(desc, st, errors);

    // Camera.
    const SceneCamera& cam = desc.camera;
    const float fov = fov_of(cam);
    switch (cam.mode) {
        case SceneCameraMode::Static:
            shot->camera = CameraPath::fixed(cam.position, make_target(cam.look_at, *shot, errors), fov);
            break;
        case SceneCameraMode::Keys: {
            std::vector<CameraKey> keys;
            for (const SceneCameraKey& k : cam.keys) {
                CameraKey ck;
                ck.frame = k.frame;
                ck.position = k.position;
                ck.look_at = make_target(k.look_at, *shot, errors);
                ck.fov_deg = k.fov_deg.value_or(fov);
                ck.focus_distance = k.focus_distance.value_or(cam.focus_distance);
                ck.aperture_radius = aperture_of(cam, k.aperture.value_or(cam.aperture));
                keys.push_back(std::move(ck));
            }
            shot->camera = CameraPath::keyed(std::move(keys), cam.interpolation == SceneKeyInterp::CatmullRom
                                                                  ? CameraPath::Interp::CatmullRom
                                                                  : CameraPath::Interp::Linear);
            break;
        }
        case SceneCameraMode::Turntable: {
            const SceneTurntable& tt = cam.turntable;
            Turntable t;
            t.target = make_target(tt.target, *shot, errors);
            t.radius = tt.radius;
            t.height = tt.height;
            t.turns = tt.turns;
            t.start_angle_deg = tt.start_angle;
            t.tilt_deg = tt.tilt;
            t.start_frame = desc.frames.start;
            t.end_frame = desc.frames.end;
            if (tt.spin == SceneSpin::Character) {
                // The camera stays at the start angle; every character turns the other way.
                Turntable fixed_t = t;
                fixed_t.turns = 0.0f;
                const double fps = desc.frames.fps;
                for (auto& c : st.characters()) {
                    CharacterPlacement base = c->rig.placement;
                    Turntable spin = t;
                    c->rig.placement_at = [base, spin, fps](double t_ms) {
                        CharacterPlacement p = base;
                        p.yaw_degrees = base.yaw_degrees - static_cast<float>(spin.angle_deg(t_ms * fps / 1000.0) - spin.start_angle_deg);
                        return p;
                    };
                }
                shot->camera = CameraPath::orbit(fixed_t, fov);
            } else {
                shot->camera = CameraPath::orbit(t, fov);
            }
            break;
        }
    }
    shot->camera.up = cam.up;
    shot->camera.focus_distance = cam.focus_distance;
    shot->camera.aperture_radius = aperture_of(cam, cam.aperture);

    RenderSettings& s = shot->settings;
    s.width = desc.render.width;
    s.height = desc.render.height;
    s.spp = desc.render.spp;
    s.max_depth = desc.render.max_depth;
    s.light_samples = desc.render.light_samples;
    s.seed = desc.render.seed;
    s.threads = desc.render.threads;
    s.transparent_film = desc.render.transparent_film;
    s.filter = desc.render.filter == SceneFilter::Box        ? FilterKind::Box
               : desc.render.filter == SceneFilter::Gaussian ? FilterKind::Gaussian
                                                             : FilterKind::BlackmanHarris;
    s.filter_radius = desc.render.filter_radius;
    s.sampler = desc.render.sampler == SceneSampler::Independent ? SamplerKind::Independent : SamplerKind::Sobol;
    s.adaptive = desc.render.adaptive;
    s.noise_threshold = desc.render.noise_threshold;
    s.min_spp = desc.render.min_spp;
    s.cryptomatte_levels = desc.render.cryptomatte ? desc.render.cryptomatte_levels : 0;
    s.half_buffers = desc.render.denoise;
    if (!errors.empty()) return shot;
    BvhPolicy policy = desc.render.bvh_update == SceneBvhUpdate::Refit     ? BvhPolicy::Refit
                       : desc.render.bvh_update == SceneBvhUpdate::Rebuild ? BvhPolicy::Rebuild
                                                                           : BvhPolicy::Auto;
    if (auto r = st.build(policy); !r) errors.push_back(r.error());
    return shot;
}

Expected<FrameImage> render_shot_frame(Shot& shot, int frame, RenderProgress* progress, RenderStats* stats) {
    const std::vector<double> frames = shot.sample_frames(frame);
    std::vector<double> ms;
    for (double f : frames) ms.push_back(shot.frame_to_ms(f));
    if (auto r = shot.state->update(ms); !r) return fail(r.error());
    RenderScene& scene = shot.state->scene();
    scene.camera.poses.clear();
    for (double f : frames) scene.camera.poses.push_back(shot.camera.at(f).pose);
    const CameraState mid = shot.camera.at(frame + 0.5 * (shot.desc.camera.shutter_open + shot.desc.camera.shutter_close));
    scene.camera.width = shot.settings.width;
    scene.camera.height = shot.settings.height;
    scene.camera.focus_distance = mid.focus_distance;
    scene.camera.shutter_frames =
        shot.time_samples > 1 ? shot.desc.camera.shutter_close - shot.desc.camera.shutter_open : 0.0f;
    scene.camera.aperture_radius = mid.aperture_radius;
    RenderSettings s = shot.settings;
    s.frame = frame;
    auto img = render_frame(scene, s, progress, stats);
    if (!img) return img;
    img->frames_per_second = shot.desc.frames.fps;
    if (s.cryptomatte_levels > 0) shot.state->mattes().add_metadata(*img, scene.crypto_layers);
    add_frame_metadata(shot, mid, scene.camera, *img);
    if (shot.desc.render.denoise) {
        DenoiseOptions opt;
        opt.threads = s.threads;
        if (auto r = denoise_frame(*img, opt, "frame " + std::to_string(frame)); !r) return fail(r.error());
    }
    select_aovs(shot.desc.output, *img, shot.desc.render.denoise);
    return img;
}

void select_aovs(const SceneOutput& out, FrameImage& image, bool denoised) {
    auto wanted = [&](const std::string& name) {
        if (name == "R" || name == "G" || name == "B" || name == "A") return true;
        // A denoised frame keeps the features the denoiser used, so `md3render denoise` can redo it.
        if (denoised && (name.rfind("albedo.", 0) == 0 || name.rfind("N.", 0) == 0 || name == "Z")) return true;
        auto has = [&](SceneAov a) { return std::find(out.aovs.begin(), out.aovs.end(), a) != out.aovs.end(); };
        if (name.rfind("albedo.", 0) == 0) return has(SceneAov::Albedo);
        if (name.rfind("N.", 0) == 0) return has(SceneAov::Normal);
        if (name == "Z") return has(SceneAov::Depth);
        if (name.rfind("id.", 0) == 0) return has(SceneAov::Id);
        if (name.rfind("forward.", 0) == 0 || name.rfind("backward.", 0) == 0) return has(SceneAov::Motion);
        return true;
    };
    std::vector<OutputChannel> kept;
    for (auto& c : image.channels)
        if (wanted(c.name)) kept.push_back(std::move(c));
    image.channels = std::move(kept);
}

}  // namespace md3r::cli
