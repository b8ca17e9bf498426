// loaders/md3/normal_fixups.h — detection and repair of the known MD3 normal defects.
//
// Owns: area-weighted geometric vertex normals (vertices welded by identical integer xyz within the
// surface), the frame-0 fit of stored normals against them under rotations about +Z, and the
// decisions (each reported as a warning naming the surface, each switchable via Md3Options):
//  * rotated: if +90 or -90 beats identity by more than 15 deg mean error, rotate every frame's
//    normals by it ("true = stored rotated +90": (x,y,z) -> (-y,x,z));
//  * recompute: if the normals as kept still have a mean error above 45 deg, replace them in every
//    frame by smooth area-weighted normals from that frame's geometry.
// The 0x8000 -> -Z mapping happens at decode time in the reader (it needs the raw codes).
#pragma once

#include <string>
#include <vector>

#include "loaders/base/error.h"
#include "loaders/md3/md3_model.h"
#include "loaders/md3/md3_reader.h"

namespace md3r {

enum class ZRotation { None = 0, Plus90 = 1, Minus90 = 2, Half = 3 };

// Rotate a direction about +Z: Plus90 (x,y,z)->(-y,x,z), Minus90 (x,y,z)->(y,-x,z), Half (-x,-y,z).
vec3 rotate_about_z(const vec3& n, ZRotation r);

// Smooth, area-weighted vertex normals of one frame from the (CCW-front) triangles, with vertices
// welded by identical integer position. out[v] is unit length, or zero for a vertex on no face
// with area.
void geometric_vertex_normals(const Md3Surface& s, int frame, std::vector<vec3>& out);

// Mean angle (degrees) between rotate_about_z(s.normals[frame 0], r) and the geometric normals, for
// r = None, Plus90, Minus90, Half. Returns false when no vertex has a geometric normal.
bool fit_normal_rotation(const Md3Surface& s, float mean_error_deg[4]);

inline constexpr float kRotationGainDeg = 15.0f;   // ±90 must beat identity by this much
inline constexpr float kInconsistentDeg = 45.0f;   // kept normals worse than this -> recompute

// Runs the fit and applies the enabled fix-ups to s.normals, filling s.normal_report.
void apply_normal_fixups(Md3Surface& s, const std::string& file_name, const Md3Options& options,
                         Diagnostics& diagnostics);

}  // namespace md3r
