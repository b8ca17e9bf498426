// loaders/md3/md3_model.h — the validated, decoded contents of one MD3 file (plain data).
//
// Conventions after loading:
//  * positions stay in MD3 integer units (xyz); position() applies the 1/64 scale → Quake units;
//  * triangles are counter-clockwise seen from the front (MD3 stores clockwise front faces; the
//    reader swaps indices 1 and 2 once), so (v1-v0)x(v2-v0) points outward;
//  * normals are decoded with the chosen table and fixed up (see md3_reader.h), unit length;
//  * surface names are lowercased with the engine's "_X" suffix strip applied.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "loaders/base/math.h"

namespace md3r {

struct Md3Frame {
    vec3 mins{0.0f}, maxs{0.0f}, local_origin{0.0f};
    float radius = 0.0f;
    std::string name;
};

// A tag as stored (origin in Quake units; axis rows as stored, possibly scaled).
struct Md3Tag {
    std::string name;
    vec3 origin{0.0f};
    vec3 axis[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
};

// What the reader did to one surface's normals (filled by the normal fix-ups, see normal_fixups.h).
struct Md3NormalReport {
    int minus_z_fixed = 0;          // vertex-frames whose code 0x8000 was mapped to -Z
    int rotation_deg = 0;           // 0, +90 or -90: rotation about +Z applied to the stored normals
    bool recomputed = false;        // smooth normals recomputed from geometry for every frame
    bool fitted = false;            // the frame-0 fit ran (surface has faces)
    float fit_error_deg[4] = {0, 0, 0, 0};  // frame-0 mean angle vs geometry after rotating 0, +90, -90, 180
};

struct Md3Surface {
    std::string name;                          // lowercased, "_X" stripped
    std::vector<std::string> shaders;          // shader names as stored (may be junk)
    int num_frames = 0;
    int num_verts = 0;
    std::vector<std::array<uint32_t, 3>> triangles;  // CCW front faces
    std::vector<vec2> st;                      // per vertex, (s, t) with t = 0 at the image top
    std::vector<std::array<int16_t, 3>> xyz;   // frame-major: [frame * num_verts + v]
    std::vector<uint16_t> normal_codes;        // raw codes, frame-major
    std::vector<vec3> normals;                 // decoded + fixed, frame-major, unit length
    uint64_t file_offset = 0;                  // byte offset of the surface header in the file
    std::string stored_name;                   // name as stored (to the first NUL), for messages
    Md3NormalReport normal_report;

    vec3 position(int frame, int v) const {
        const auto& p = xyz[static_cast<size_t>(frame) * num_verts + v];
        return vec3(p[0], p[1], p[2]) * (1.0f / 64.0f);
    }
    const vec3& normal(int frame, int v) const { return normals[static_cast<size_t>(frame) * num_verts + v]; }
};

struct Md3Model {
    std::string file_name;                     // as given to the reader, used in messages
    int num_frames = 0;
    int num_tags = 0;                          // tags per frame
    std::vector<Md3Frame> frames;
    std::vector<Md3Tag> tags;                  // frame-major: [frame * num_tags + t]
    std::vector<Md3Surface> surfaces;

    // Tag by exact (case-sensitive, like the engine) name in one frame, or nullptr.
    const Md3Tag* find_tag(int frame, std::string_view name) const {
        if (frame < 0 || frame >= num_frames) return nullptr;
        for (int t = 0; t < num_tags; ++t) {
            const Md3Tag& tag = tags[static_cast<size_t>(frame) * num_tags + t];
            if (tag.name == name) return &tag;
        }
        return nullptr;
    }
    bool has_tag(std::string_view name) const { return num_frames > 0 && find_tag(0, name) != nullptr; }
    const Md3Surface* find_surface(std::string_view name) const {
        for (const auto& s : surfaces)
            if (s.name == name) return &s;
        return nullptr;
    }
};

}  // namespace md3r
