// renderer/accel/alpha_filter.h — Embree intersect/occluded filter that applies a mesh's AlphaMask.
#pragma once

#include <embree3/rtcore.h>

#include "renderer/core/mesh.h"

namespace md3r {

// Geometry user data of an alpha-tested geometry (the mesh has validated indices and uvs).
struct AlphaFilterData {
    const TriangleMesh* mesh = nullptr;
};

// True if the cut-out keeps the surface at (prim, u, v).
bool alpha_keeps(const TriangleMesh& mesh, uint32_t prim, float u, float v);

// Pure and idempotent: rejects (valid[i] = 0) lanes whose interpolated UV fails the mask.
void alpha_filter(const RTCFilterFunctionNArguments* args);

}  // namespace md3r
