// loaders/md3/md3_frames_tags.cpp — reading frames and tags with their checks
// (docs/md3-format.md §layout.frame, §layout.tag, §checks.frames). Tags are kept as stored; scaled
// axes are only reported here and are normalised at evaluation time (tag_lerp.h).
#include <algorithm>
#include <cmath>
#include <map>

#include "loaders/md3/md3_internal.h"
#include "loaders/md3/md3_layout.h"

namespace md3r::md3_detail {

using namespace md3_layout;

namespace {
bool finite(const vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

Expected<void> read_frames(const ReadContext& c, uint64_t ofs, Md3Model& m) {
    m.frames.resize(static_cast<size_t>(m.num_frames));
    for (int f = 0; f < m.num_frames; ++f) {
        const uint64_t at = ofs + static_cast<uint64_t>(f) * kFrameSize;
        Md3Frame& fr = m.frames[static_cast<size_t>(f)];
        fr.mins = c.v3(at + kFrmMins);
        fr.maxs = c.v3(at + kFrmMaxs);
        fr.local_origin = c.v3(at + kFrmLocalOrigin);
        fr.radius = c.f32(at + kFrmRadius);
        fr.name = c.name(at + kFrmName, kFrameNameSize);
        if (!finite(fr.mins) || !finite(fr.maxs) || !finite(fr.local_origin) || !std::isfinite(fr.radius))
            return c.error(at, "frame " + std::to_string(f) + ": bounds, origin or radius not finite");
    }
    return {};
}

Expected<void> read_tags(const ReadContext& c, uint64_t ofs, Md3Model& m) {
    const size_t n = static_cast<size_t>(m.num_frames) * static_cast<size_t>(m.num_tags);
    m.tags.resize(n);
    struct Stats {
        uint64_t first_at = 0;
        int scaled_frames = 0;
        float max_dev_scale = 1.0f;  // the scale furthest from 1
        bool non_orthogonal = false, mirrored = false;
    };
    std::map<std::string, Stats> stats;
    for (int f = 0; f < m.num_frames; ++f) {
        for (int t = 0; t < m.num_tags; ++t) {
            const uint64_t at = ofs + (static_cast<uint64_t>(f) * m.num_tags + t) * kTagSize;
            Md3Tag& tag = m.tags[static_cast<size_t>(f) * m.num_tags + t];
            tag.name = c.name(at + kTagName, kNameSize);
            tag.origin = c.v3(at + kTagOrigin);
            for (int r = 0; r < 3; ++r) tag.axis[r] = c.v3(at + kTagAxis + 12 * r);
            const std::string label = "tag '" + tag.name + "' frame " + std::to_string(f) + ": ";
            if (!finite(tag.origin) || !finite(tag.axis[0]) || !finite(tag.axis[1]) || !finite(tag.axis[2]))
                return c.error(at, label + "origin or axis not finite");
            auto [it, fresh] = stats.try_emplace(tag.name);
            Stats& st = it->second;
            if (fresh) st.first_at = at;
            vec3 unit[3];
            bool scaled = false;
            for (int r = 0; r < 3; ++r) {
                const float len = glm::length(tag.axis[r]);
                if (!(len >= 1e-6f) || len > 1e6f)
                    return c.error(at + kTagAxis + 12 * r, label + "zero axis (row " + std::to_string(r) +
                                                               " length " + fmt_float(len) + ")");
                if (std::fabs(len - 1.0f) > 1e-3f) {
                    scaled = true;
                    if (std::fabs(len - 1.0f) > std::fabs(st.max_dev_scale - 1.0f)) st.max_dev_scale = len;
                }
                unit[r] = tag.axis[r] / len;
            }
            st.scaled_frames += scaled;
            const float d01 = glm::dot(unit[0], unit[1]), d02 = glm::dot(unit[0], unit[2]),
                        d12 = glm::dot(unit[1], unit[2]);
            if (std::max({std::fabs(d01), std::fabs(d02), std::fabs(d12)}) > 1e-3f) st.non_orthogonal = true;
            if (glm::dot(glm::cross(unit[0], unit[1]), unit[2]) < 0.0f) st.mirrored = true;
        }
    }
    // One warning per tag name, not per frame (a scaled tag is usually scaled in every frame).
    for (const auto& [name, st] : stats) {
        const std::string label = "tag '" + name + "': ";
        if (st.scaled_frames > 0)
            c.warn(st.first_at, label + "axis scaled (x" + fmt_float(st.max_dev_scale) + ") in " +
                                    std::to_string(st.scaled_frames) + " frame(s) - normalised at evaluation");
        if (st.non_orthogonal)
            c.warn(st.first_at, label + "axis rows not orthogonal after normalisation - re-orthogonalised at evaluation");
        if (st.mirrored) c.warn(st.first_at, label + "axis is mirrored (det < 0)");
    }
    // The set of tag names must be the same in every frame (order may differ).
    if (m.num_tags > 0 && m.num_frames > 1) {
        auto names_of = [&](int f) {
            std::vector<std::string> v;
            for (int t = 0; t < m.num_tags; ++t) v.push_back(m.tags[static_cast<size_t>(f) * m.num_tags + t].name);
            std::sort(v.begin(), v.end());
            return v;
        };
        const auto first = names_of(0);
        for (int f = 1; f < m.num_frames; ++f) {
            if (names_of(f) != first) {
                c.warn(ofs + static_cast<uint64_t>(f) * m.num_tags * kTagSize,
                       "tag names of frame " + std::to_string(f) + " differ from frame 0");
                break;
            }
        }
    }
    return {};
}

}  // namespace md3r::md3_detail
