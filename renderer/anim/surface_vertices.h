// renderer/anim/surface_vertices.h — world-space vertices of one MD3 surface at one pose, written
// into time step k of that surface's TriangleMesh (the per-frame frame state), or into its positions
// at a neighbouring frame (for the motion vectors).
#pragma once

#include "loaders/md3/md3_model.h"
#include "renderer/anim/anim_clock.h"
#include "renderer/core/mesh.h"

namespace md3r {

// Part-local → character-local matrix of an orientation (column vectors).
mat4 orientation_matrix(const Orientation& o);

// Fixed topology and UVs of a surface, with K time steps of positions and normals allocated.
void init_surface_mesh(const Md3Surface& surface, int time_steps, TriangleMesh& mesh);

// Lerp positions (×1/64) and decoded normals between the blend's frames (like the engine:
// p = a·(1-α) + b·α; normals lerped then renormalised), transform by `to_world`, store as step k.
// With `cubic`, positions follow a uniform Catmull-Rom spline through the sequence's four frames
// (before, a, b, after), which passes exactly through every keyframe (for slow motion).
void write_surface_vertices(const Md3Surface& surface, const FrameBlend& blend, const mat4& to_world, int step,
                            TriangleMesh& mesh, bool cubic = false);
// The same positions (no normals) as mesh.frame_positions[which] (0: the previous frame's shutter
// centre, 1: the next's), allocated on first use: what the motion vectors measure against.
void write_surface_frame_positions(const Md3Surface& surface, const FrameBlend& blend, const mat4& to_world, int which,
                                   TriangleMesh& mesh, bool cubic = false);

}  // namespace md3r
