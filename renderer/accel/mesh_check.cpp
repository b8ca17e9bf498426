// renderer/accel/mesh_check.cpp — validation of mesh arrays against the shared-buffer contract.
#include "renderer/accel/mesh_check.h"

#include <embree3/rtcore.h>

namespace md3r {

std::string check_mesh(const TriangleMesh& m) {
    const int k = m.time_steps();
    if (k < 1 || k > RTC_MAX_TIME_STEP_COUNT)
        return "time step count " + std::to_string(k) + " outside [1, " + std::to_string(RTC_MAX_TIME_STEP_COUNT) + "]";
    if (m.indices.size() % 3 != 0) return "index count " + std::to_string(m.indices.size()) + " is not a multiple of 3";
    const size_t need = 3 * static_cast<size_t>(m.num_vertices) + 1;
    for (int s = 0; s < k; ++s)
        if (m.positions[s].size() < need)
            return "positions[" + std::to_string(s) + "] has " + std::to_string(m.positions[s].size()) +
                   " floats, need " + std::to_string(need) + " (3 per vertex + 1 padding)";
    for (size_t i = 0; i < m.indices.size(); ++i)
        if (m.indices[i] >= m.num_vertices)
            return "triangle " + std::to_string(i / 3) + " index " + std::to_string(m.indices[i]) +
                   " >= " + std::to_string(m.num_vertices) + " vertices";
    if (m.alpha && m.uvs.size() < m.num_vertices)
        return "alpha-tested mesh has " + std::to_string(m.uvs.size()) + " uvs for " +
               std::to_string(m.num_vertices) + " vertices";
    return "";
}

}  // namespace md3r
