// renderer/anim/character_frame.h — a character's per-frame geometry: one TriangleMesh per visible
// (part, surface), K time steps, rewritten in place each frame (the Embree buffers stay bound).
//
// Per frame and time sample: animation clock (legs, torso channels) → tag chain → world vertices.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "renderer/anim/character_pose.h"
#include "renderer/core/mesh.h"

namespace md3r {

struct CharacterRig {
    CharacterParts parts;
    std::vector<AnimPlay> legs;    // legs channel timeline (lower.md3 frames)
    std::vector<AnimPlay> torso;   // torso channel timeline (upper.md3 frames)
    CharacterPlacement placement;
    // Optional placement per time (turntables that spin the character); overrides `placement`.
    std::function<CharacterPlacement(double t_ms)> placement_at;
    bool head_animates = false;
    bool cubic = false;  // Catmull-Rom across four MD3 keyframes instead of the engine's lerp
};

struct SurfaceBinding {
    PartId part = PartId::Lower;
    int surface = 0;                        // index into that part's Md3Model::surfaces
    std::unique_ptr<TriangleMesh> mesh;     // stable address (bound to Embree)
};

struct CharacterMeshes {
    std::vector<SurfaceBinding> surfaces;
    int time_steps = 1;
};

// Which surfaces become geometry (e.g. skip hidden materials). Surfaces with no triangles are
// always skipped.
using SurfaceFilter = std::function<bool(PartId, int surface_index)>;

// Allocates meshes (indices, UVs, K padded vertex arrays) for every accepted surface.
CharacterMeshes make_character_meshes(const CharacterRig& rig, int time_steps, const SurfaceFilter& accept = {});

// The pose at one time (ms).
CharacterPose pose_at(const CharacterRig& rig, double t_ms);
mat4 placement_at(const CharacterRig& rig, double t_ms);

// Writes time step k of every mesh from the pose at sample_times_ms[k] (K = meshes.time_steps).
void update_character_meshes(const CharacterRig& rig, std::span<const double> sample_times_ms, CharacterMeshes& meshes);
// Writes every mesh's frame_positions from the poses at the previous and the next frame's shutter
// centres (ms): what the motion vectors measure against (docs/aovs.md).
void update_character_frame_positions(const CharacterRig& rig, const std::array<double, 2>& neighbour_ms,
                                      CharacterMeshes& meshes);

// World position of a tag ("tag_head", "tag_weapon", "tag_torso", or "lower:tag_torso") at a time.
// Returns false when no part carries it.
bool tag_world_position(const CharacterRig& rig, std::string_view tag, double t_ms, vec3& out);

}  // namespace md3r
