// loaders/gltf/gltf_finite.h — the rule for non-finite numbers in a glTF primitive: a NaN/Inf position
// (as read, or after its node transform is baked) refuses the file with the vertex named; NaN/Inf or
// zero-length normals drop the primitive's normals (face normals are used) with a warning; NaN/Inf
// texture coordinates become 0 with a warning. So no NaN reaches the accel or a shading normal.
#pragma once

#include <string>

#include "loaders/base/error.h"
#include "loaders/base/expected.h"
#include "loaders/gltf/gltf_mesh.h"

namespace md3r {

// Refuses a primitive with a NaN/Inf position (`when`: "" for the file's values, " after its node
// transform" once baked). `who` names the primitive ("mesh/1"); errors are located at `loc`.
Expected<void> refuse_nonfinite_positions(const GltfPrimitive& prim, const std::string& who, const SourceLoc& loc,
                                          const char* when);
// Drops NaN/Inf/zero normals and zeroes NaN/Inf texture coordinates, each with one warning.
void sanitize_normals_and_uvs(GltfPrimitive& prim, const std::string& who, const SourceLoc& loc, Diagnostics& diag);

}  // namespace md3r
