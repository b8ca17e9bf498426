// renderer/integrator/shading.h — turning an accel Hit into a SurfaceHit from the mesh data.
//
// Positions and shading normals are lerped between the two time steps bracketing
// ray.time * (K - 1), then interpolated with the barycentrics; UVs are time-independent.
// The geometric normal (Hit.ng) decides back faces and ray offsets.
#pragma once

#include "renderer/accel/accel.h"
#include "renderer/camera/camera.h"
#include "renderer/core/surface_hit.h"

namespace md3r {

// Interpolated position of a triangle point at time step `step` (an exact step index).
vec3 mesh_point_at_step(const TriangleMesh& m, uint32_t prim, float b1, float b2, int step);
// Its position at shutter time t in [0, 1], lerped between the bracketing steps as rays see it.
vec3 mesh_point_at_time(const TriangleMesh& m, uint32_t prim, float b1, float b2, float t);
// The same point in a position array laid out as m.positions[k] (e.g. m.frame_positions[i]).
vec3 mesh_point_in(const TriangleMesh& m, const std::vector<float>& positions, uint32_t prim, float b1, float b2);

// Shading record for `hit` on mesh `m` along `ray`. Normals are flipped to face the ray
// (back_face records whether the flip happened).
SurfaceHit make_surface_hit(const TriangleMesh& m, const Hit& hit, const Ray& ray);

// Screen-space st derivatives at `sh` from the camera ray differentials (scale multiplies them,
// e.g. 1/sqrt(spp)). Leaves them zero when the triangle has no usable uv parameterisation.
void compute_st_derivatives(SurfaceHit& sh, const CameraRay& cr, float scale);

}  // namespace md3r
