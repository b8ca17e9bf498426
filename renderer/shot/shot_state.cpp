// renderer/shot/shot_state.cpp — building and updating the render-ready scene of a job.
#include "renderer/shot/shot_state.h"

#include <algorithm>
#include <chrono>

#include "loaders/image/image_reader.h"
#include "renderer/light/environment.h"
#include "renderer/light/sun.h"
#include "renderer/shot/object_ids.h"
#include "renderer/texture/texture.h"

namespace md3r {

namespace {

// Cryptomatte material name of a character surface: its shader (backslashes, which some weapon
// MD3s use, as '/'), else "<model>/<surface>".
std::string matte_material(const PlayerModel& model, const PlayerPart& part, int surface) {
    std::string shader = part.materials[surface].shader_name;
    std::replace(shader.begin(), shader.end(), '\\', '/');
    return shader.empty() ? model.name + "/" + part.model.surfaces[surface].name : shader;
}

// Cryptomatte asset name: the player model's folder, or the weapon's for weapon and barrel.
std::string matte_asset(const PlayerModel& model, PartId part) {
    if ((part == PartId::Weapon || part == PartId::Barrel) && !model.weapon_name.empty())
        return "models/weapons2/" + model.weapon_name;
    return "models/players/" + model.name;
}

}  // namespace

ShotState::ShotState(Vfs vfs) : vfs_(std::move(vfs)) {
    shaders_ = load_shader_library(vfs_, shader_diags_);
    default_texture_ = Texture::create(engine_default_image());
}

const ImageRGBA* ShotState::image(const std::string& vpath) {
    if (auto it = images_.find(vpath); it != images_.end()) return it->second.get();
    std::unique_ptr<ImageRGBA> decoded;
    auto bytes = vfs_.read(vpath);
    if (!bytes) {
        diags_.warn({}, bytes.error().str() + " (using the engine's default texture)");
    } else if (auto img = decode_image(*bytes, vpath); !img) {
        diags_.warn({}, img.error().str() + " (using the engine's default texture)");
    } else if (reserve_texture_pixels(*img)) {
        decoded = std::make_unique<ImageRGBA>(std::move(*img));
    }
    const ImageRGBA* p = decoded.get();
    images_[vpath] = std::move(decoded);
    return p;
}

bool ShotState::reserve_texture_pixels(const ImageRGBA& img) {
    const uint64_t n = static_cast<uint64_t>(img.width) * static_cast<uint64_t>(img.height);
    if (n > texture_budget_ - texture_pixels_) {
        diags_.warn({img.name}, std::to_string(img.width) + "x" + std::to_string(img.height) +
                                    " would take the shot's textures to " + std::to_string(texture_pixels_ + n) +
                                    " pixels, more than the budget of " + std::to_string(texture_budget_) +
                                    " (using the engine's default texture)");
        return false;
    }
    texture_pixels_ += n;
    return true;
}

std::shared_ptr<const Texture> ShotState::texture(const std::string& vpath) {
    if (auto it = textures_.find(vpath); it != textures_.end()) return it->second;
    const ImageRGBA* img = image(vpath);
    auto tex = img ? Texture::create(*img) : default_texture_;
    textures_[vpath] = tex;
    return tex;
}

const AlphaMask* ShotState::alpha_mask(const std::string& vpath, AlphaMask::Func func) {
    std::string key = vpath + "#" + std::to_string(static_cast<int>(func));
    if (auto it = masks_.find(key); it != masks_.end()) return it->second.get();
    const ImageRGBA* img = image(vpath);
    if (!img) return nullptr;
    auto mask = std::make_unique<AlphaMask>(make_alpha_mask(*img, func));
    const AlphaMask* p = mask.get();
    masks_[key] = std::move(mask);
    return p;
}

const AlphaMask* ShotState::own_mask(std::unique_ptr<AlphaMask> mask) {
    owned_masks_.push_back(std::move(mask));
    return owned_masks_.back().get();
}

Material ShotState::make_material(const SurfaceMaterial& sm) {
    Material m;
    m.two_sided = sm.two_sided;
    m.unlit = sm.unlit;
    m.roughness = 0.55f;
    m.specular = sm.environment_overlay ? 0.08f : 0.04f;  // shiny scripts get a stronger lobe
    bool textured = !sm.image.empty() && sm.image[0] != '$';
    switch (sm.kind) {
        case SurfaceMaterial::Kind::Opaque: m.kind = Material::Opaque; break;
        case SurfaceMaterial::Kind::Cutout: m.kind = Material::Cutout; break;
        case SurfaceMaterial::Kind::Additive:
            m.kind = Material::Additive;
            m.emission_uses_alpha = sm.additive_alpha;
            break;
        case SurfaceMaterial::Kind::Translucent: m.kind = Material::Translucent; break;
        case SurfaceMaterial::Kind::Hidden: m.kind = Material::Hidden; break;
        case SurfaceMaterial::Kind::DefaultGrey:
            m.kind = Material::Opaque;
            m.base = default_texture_;
            return m;
    }
    if (textured) m.base = texture(sm.image);
    return m;
}

Expected<ShotCharacter*> ShotState::add_character(const std::string& name, const PlayerLoadOptions& options,
                                                  int time_steps) {
    auto pm = load_player(vfs_, shaders_, options, diags_);
    if (!pm) return fail(pm.error().context("character '" + name + "'"));
    auto c = std::make_unique<ShotCharacter>();
    c->name = name;
    c->model = std::move(*pm);
    c->object_id = ObjectIds::character(characters_.size());
    const PlayerModel& model = c->model;
    c->rig.parts.lower = &model.lower.model;
    c->rig.parts.upper = &model.upper.model;
    c->rig.parts.head = &model.head.model;
    c->rig.parts.weapon = model.weapon ? &model.weapon->model : nullptr;
    c->rig.parts.barrel = model.barrel ? &model.barrel->model : nullptr;
    c->meshes = make_character_meshes(c->rig, time_steps, visible_surfaces(model));
    for (SurfaceBinding& b : c->meshes.surfaces) {
        const PlayerPart* part = player_part(model, b.part);
        const SurfaceMaterial& sm = part->materials[b.surface];
        Material mat = make_material(sm);
        b.mesh->object_id = c->object_id;
        mattes_.assign(*b.mesh, name, matte_material(model, *part, b.surface), matte_asset(model, b.part));
        b.mesh->material = static_cast<uint32_t>(scene_.materials.size());
        if (mat.kind == Material::Cutout) {
            AlphaMask::Func f = AlphaMask::Func::GE128;
            if (sm.alpha_func == ShaderStage::AlphaFunc::GT0) f = AlphaMask::Func::GT0;
            if (sm.alpha_func == ShaderStage::AlphaFunc::LT128) f = AlphaMask::Func::LT128;
            b.mesh->alpha = alpha_mask(sm.alpha_image.empty() ? sm.image : sm.alpha_image, f);
            if (!b.mesh->alpha) mat.kind = Material::Opaque;
        }
        b.mesh->visibility = mat.visibility();
        scene_.materials.push_back(std::move(mat));
    }
    characters_.push_back(std::move(c));
    return characters_.back().get();
}

ShotCharacter* ShotState::find_character(const std::string& name) {
    for (auto& c : characters_)
        if (c->name == name) return c.get();
    return nullptr;
}

uint32_t ShotState::add_static_mesh(std::unique_ptr<TriangleMesh> mesh, Material material) {
    uint32_t id = static_cast<uint32_t>(scene_.materials.size());
    scene_.materials.push_back(std::move(material));
    mesh->material = id;
    mesh->visibility = scene_.materials[id].visibility();
    static_meshes_.push_back(std::move(mesh));
    return id;
}

void ShotState::add_ground(const SceneGround& g) {
    if (!g.enabled) return;
    auto mesh = std::make_unique<TriangleMesh>();
    float h = g.size * 0.5f;
    mesh->allocate(4, 1, true);
    const vec3 corners[4] = {{-h, g.height, -h}, {h, g.height, -h}, {h, g.height, h}, {-h, g.height, h}};
    for (uint32_t i = 0; i < 4; ++i) {
        mesh->set_position(0, i, corners[i]);
        mesh->normals[0][i] = vec3(0, 1, 0);
    }
    mesh->indices = {0, 2, 1, 0, 3, 2};  // counter-clockwise seen from above (+Y)
    mesh->object_id = ObjectIds::kGround;
    mattes_.assign(*mesh, "ground", "ground", "ground");
    Material m;
    m.base_factor = g.color;
    m.roughness = 1.0f;
    m.specular = 0.0f;
    m.shadow_catcher = g.shadow_catcher;
    add_static_mesh(std::move(mesh), m);
}

void ShotState::add_default_lights() {
    scene_.lights.push_back(std::make_shared<ConstantEnvironment>(vec3(0.35f, 0.42f, 0.55f)));
    scene_.lights.push_back(
        std::make_shared<SunLight>(glm::normalize(vec3(0.6f, 0.9f, 0.8f)), 0.53f, vec3(2.6f, 2.4f, 2.1f)));
}

Expected<void> ShotState::build(BvhPolicy policy) {
    MD3R_TRY(accel_, Accel::create(policy));
    for (auto& c : characters_)
        for (auto& b : c->meshes.surfaces) accel_->add_dynamic_mesh(*b.mesh);
    for (auto& m : static_meshes_) accel_->add_static_mesh(*m);
    scene_.accel = accel_.get();
    return {};
}

Expected<void> ShotState::update(std::span<const double> times, const std::array<double, 2>& neighbour_ms) {
    const auto t0 = std::chrono::steady_clock::now();
    for (auto& c : characters_) {
        update_character_meshes(c->rig, times, c->meshes);
        update_character_frame_positions(c->rig, neighbour_ms, c->meshes);
    }
    last_pose_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!accel_) return fail(Error("internal: ShotState::update before build"));
    return accel_->commit_frame();
}

namespace {

// Bounds of every character vertex, its position read by at(mesh, v); false when there is no vertex
// or when usable(mesh) is false for a mesh with vertices.
template <class Characters, class Usable, class At>
bool bounds_of_characters(const Characters& characters, Usable usable, At at, vec3& lo, vec3& hi) {
    lo = vec3(1e30f);
    hi = vec3(-1e30f);
    bool any = false;
    for (auto& c : characters)
        for (auto& b : c->meshes.surfaces) {
            if (b.mesh->num_vertices == 0) continue;
            if (!usable(*b.mesh)) return false;
            for (uint32_t v = 0; v < b.mesh->num_vertices; ++v) {
                const vec3 p = at(*b.mesh, v);
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
                any = true;
            }
        }
    return any;
}

}  // namespace

bool ShotState::character_bounds(vec3& lo, vec3& hi) const {
    return bounds_of_characters(
        characters_, [](const auto&) { return true; }, [](const auto& mesh, uint32_t v) { return mesh.position(0, v); },
        lo, hi);
}

bool ShotState::character_bounds_at_neighbour(int which, vec3& lo, vec3& hi) const {
    return bounds_of_characters(
        characters_, [which](const auto& mesh) { return mesh.has_frame_positions(which); },
        [which](const auto& mesh, uint32_t v) {
            const std::vector<float>& p = mesh.frame_positions[static_cast<size_t>(which)];
            return vec3(p[3 * v], p[3 * v + 1], p[3 * v + 2]);
        },
        lo, hi);
}

}  // namespace md3r
