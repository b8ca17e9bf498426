// renderer/shot/shot_state.h — the render-ready scene that persists across the frames of a job:
// loaded characters with their per-frame meshes, static geometry (ground, props), materials,
// textures and the accel. Each frame: set sample times → rewrite vertices → commit → render.
//
// This is composition (loaders → renderer data), not an algorithm: posing lives in renderer/anim,
// BVH work in renderer/accel, shading in renderer/integrator.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "loaders/q3/player_model.h"
#include "loaders/scene/scene_desc.h"
#include "loaders/vfs/vfs.h"
#include "renderer/anim/character_frame.h"
#include "renderer/integrator/render_scene.h"
#include "renderer/shot/matte_names.h"
#include "renderer/shot/player_rig.h"

namespace md3r {

// The most texture pixels one shot decodes (skins, shader stages, props): 128 Mi pixels, i.e. about
// 2 GiB of linear float RGBA (+ a third for MIP levels). Images past it get the default texture.
inline constexpr uint64_t kMaxShotTexturePixels = 128ull << 20;

struct ShotCharacter {
    std::string name;
    PlayerModel model;
    CharacterRig rig;
    CharacterMeshes meshes;
    uint32_t object_id = 0;
};

class ShotState {
public:
    explicit ShotState(Vfs vfs);

    const Vfs& vfs() const { return vfs_; }
    Diagnostics& diagnostics() { return diags_; }

    // Loads a player and prepares its meshes with `time_steps` steps. The rig's timeline and
    // placement are set by the caller through the returned character.
    Expected<ShotCharacter*> add_character(const std::string& name, const PlayerLoadOptions& options, int time_steps);
    ShotCharacter* find_character(const std::string& name);
    const std::vector<std::unique_ptr<ShotCharacter>>& characters() const { return characters_; }

    void add_ground(const SceneGround& ground);
    // The default lighting of shots that name none: a blue-grey sky and a warm sun.
    void add_default_lights();
    // A static triangle mesh with its material (props). Returns the material index.
    uint32_t add_static_mesh(std::unique_ptr<TriangleMesh> mesh, Material material);

    // Creates the accel and registers every mesh (call once after adding everything).
    Expected<void> build(BvhPolicy policy);
    // Poses every character at the sample times (ms, K of them) and at the previous and the next
    // frame's shutter centres (ms; the meshes' frame_positions, for the motion vectors), and commits
    // the accel.
    Expected<void> update(std::span<const double> sample_times_ms, const std::array<double, 2>& neighbour_ms);
    // Wall time of the last update's posing (vertex writes of every character, all K samples), ms;
    // the BVH part is accel()->stats().last_commit_ms. Reported per frame in the stats sidecar.
    double last_pose_ms() const { return last_pose_ms_; }

    RenderScene& scene() { return scene_; }
    // The Cryptomatte names of every mesh added so far (props name theirs through it).
    MatteNames& mattes() { return mattes_; }
    const Accel* accel() const { return accel_.get(); }
    // World-space bounds of every character at time step 0 (after update).
    bool character_bounds(vec3& lo, vec3& hi) const;
    // The same at the previous (0) or the next (1) frame's shutter centre (update's neighbour_ms);
    // false when a character mesh has no such positions.
    bool character_bounds_at_neighbour(int which, vec3& lo, vec3& hi) const;

    // A virtual image path decoded once (linear, straight alpha); nullptr (with a warning) on failure
    // or when it would take the shot's textures past the pixel budget.
    const ImageRGBA* image(const std::string& vpath);
    // Counts a decoded image against the shot's texture budget; false (with a warning naming it) when
    // it does not fit. image() calls it; so do props' embedded textures.
    bool reserve_texture_pixels(const ImageRGBA& img);
    void set_texture_pixel_budget(uint64_t pixels) { texture_budget_ = pixels; }
    uint64_t texture_pixels() const { return texture_pixels_; }
    // Texture of a virtual image path (linear, MIP); the engine's default texture when it fails.
    std::shared_ptr<const Texture> texture(const std::string& vpath);
    const AlphaMask* alpha_mask(const std::string& vpath, AlphaMask::Func func);
    // Keeps a mask alive as long as the accel that filters with it (props' masks).
    const AlphaMask* own_mask(std::unique_ptr<AlphaMask> mask);

private:
    Material make_material(const SurfaceMaterial& sm);

    Vfs vfs_;
    ShaderLibrary shaders_;
    Diagnostics diags_, shader_diags_;
    std::vector<std::unique_ptr<ShotCharacter>> characters_;
    std::vector<std::unique_ptr<TriangleMesh>> static_meshes_;
    std::map<std::string, std::unique_ptr<ImageRGBA>> images_;
    std::map<std::string, std::shared_ptr<const Texture>> textures_;
    std::map<std::string, std::unique_ptr<AlphaMask>> masks_;
    std::vector<std::unique_ptr<AlphaMask>> owned_masks_;
    std::shared_ptr<const Texture> default_texture_;
    uint64_t texture_budget_ = kMaxShotTexturePixels, texture_pixels_ = 0;
    std::unique_ptr<Accel> accel_;
    double last_pose_ms_ = 0.0;
    RenderScene scene_;
    MatteNames mattes_;
};

}  // namespace md3r
