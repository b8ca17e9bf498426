// renderer/anim/character_frame.cpp — per-frame world geometry of one character.
#include "renderer/anim/character_frame.h"

#include "renderer/anim/surface_vertices.h"

namespace md3r {

namespace {
const Md3Model* part_model(const CharacterParts& p, PartId id) {
    switch (id) {
        case PartId::Lower: return p.lower;
        case PartId::Upper: return p.upper;
        case PartId::Head: return p.head;
        case PartId::Weapon: return p.weapon;
        case PartId::Barrel: return p.barrel;
        default: return nullptr;
    }
}
}  // namespace

CharacterMeshes make_character_meshes(const CharacterRig& rig, int time_steps, const SurfaceFilter& accept) {
    CharacterMeshes out;
    out.time_steps = std::max(1, time_steps);
    for (int pi = 0; pi < static_cast<int>(PartId::Count); ++pi) {
        PartId id = static_cast<PartId>(pi);
        const Md3Model* m = part_model(rig.parts, id);
        if (!m) continue;
        for (int si = 0; si < static_cast<int>(m->surfaces.size()); ++si) {
            const Md3Surface& s = m->surfaces[si];
            if (s.triangles.empty() || s.num_verts == 0) continue;
            if (accept && !accept(id, si)) continue;
            SurfaceBinding b;
            b.part = id;
            b.surface = si;
            b.mesh = std::make_unique<TriangleMesh>();
            init_surface_mesh(s, out.time_steps, *b.mesh);
            b.mesh->part_id = static_cast<uint32_t>(pi);
            b.mesh->surface_id = static_cast<uint32_t>(si);
            out.surfaces.push_back(std::move(b));
        }
    }
    return out;
}

CharacterPose pose_at(const CharacterRig& rig, double t_ms) {
    FrameBlend legs = evaluate_channel(rig.legs, t_ms);
    FrameBlend torso = evaluate_channel(rig.torso, t_ms);
    return evaluate_pose(rig.parts, legs, torso, rig.head_animates);
}

mat4 placement_at(const CharacterRig& rig, double t_ms) {
    return placement_matrix(rig.placement_at ? rig.placement_at(t_ms) : rig.placement);
}

namespace {

// write(surface, blend, to_world, mesh) for every present surface at the pose of time t (ms).
template <class Write>
void for_each_posed_surface(const CharacterRig& rig, double t, CharacterMeshes& meshes, Write&& write) {
    CharacterPose pose = pose_at(rig, t);
    mat4 world = placement_at(rig, t);
    for (auto& b : meshes.surfaces) {
        const PartPose& pp = pose[b.part];
        const Md3Model* m = part_model(rig.parts, b.part);
        if (!m || !pp.present) continue;
        write(m->surfaces[b.surface], pp.blend, world * orientation_matrix(pp.orient), *b.mesh);
    }
}

}  // namespace

void update_character_meshes(const CharacterRig& rig, std::span<const double> times, CharacterMeshes& meshes) {
    for (int k = 0; k < meshes.time_steps; ++k) {
        double t = times.empty() ? 0.0 : times[std::min<size_t>(k, times.size() - 1)];
        for_each_posed_surface(rig, t, meshes, [&](const Md3Surface& s, const FrameBlend& blend, const mat4& to_world,
                                                   TriangleMesh& mesh) {
            write_surface_vertices(s, blend, to_world, k, mesh, rig.cubic);
        });
    }
}

void update_character_frame_positions(const CharacterRig& rig, const std::array<double, 2>& neighbour_ms,
                                      CharacterMeshes& meshes) {
    for (int which = 0; which < 2; ++which)
        for_each_posed_surface(rig, neighbour_ms[which], meshes,
                               [&](const Md3Surface& s, const FrameBlend& blend, const mat4& to_world, TriangleMesh& mesh) {
                                   write_surface_frame_positions(s, blend, to_world, which, mesh, rig.cubic);
                               });
}

bool tag_world_position(const CharacterRig& rig, std::string_view tag, double t_ms, vec3& out) {
    CharacterPose pose = pose_at(rig, t_ms);
    mat4 world = placement_at(rig, t_ms);
    // Parent part of each tag in the engine's chain.
    struct Candidate { PartId parent; const char* name; };
    const Candidate order[] = {{PartId::Lower, "tag_torso"}, {PartId::Upper, "tag_head"},
                               {PartId::Upper, "tag_weapon"}, {PartId::Weapon, "tag_barrel"},
                               {PartId::Weapon, "tag_flash"}};
    for (const auto& c : order) {
        if (tag != c.name) continue;
        const Md3Model* m = part_model(rig.parts, c.parent);
        if (!m || !pose[c.parent].present || !m->has_tag(c.name)) continue;
        Orientation o = pose[c.parent].orient.compose_child(tag_at(*m, pose[c.parent].blend, c.name));
        out = vec3(world * vec4(o.origin, 1.0f));
        return true;
    }
    return false;
}

}  // namespace md3r
