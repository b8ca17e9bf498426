// loaders/md3/tag_lerp.h — evaluation of an MD3 tag between two frames as a clean orientation.
//
// Tags are kept as stored by the reader (OpenArena has uniformly scaled tag axes, up to x30).
// This lerps origin and axis rows (like ioq3 R_LerpTag), normalises each row (like the engine),
// then re-orthonormalises with Gram-Schmidt (x kept, y orthogonalised against x, z = cross(x, y),
// flipped if the tag was mirrored so the handedness is kept), so a tag never scales or shears a part.
#pragma once

#include "loaders/base/math.h"
#include "loaders/md3/md3_model.h"

namespace md3r {

// frac = weight of b (0 -> a, 1 -> b). Degenerate rows fall back to the identity axis.
Orientation normalized_tag_lerp(const Md3Tag& a, const Md3Tag& b, float frac);

// Gram-Schmidt of already lerped rows (exposed for callers that lerp themselves).
Orientation orthonormalize(const vec3& origin, const vec3 rows[3]);

}  // namespace md3r
