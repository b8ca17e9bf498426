// tests/support/md3_builder.h — an in-memory MD3 writer for tests, renderer fixtures and fuzz seeds.
//
// Usage:
//   md3r::test::Md3Builder b;
//   b.add_frame();                                     // frame 0 (bounds default to 0; fine for tests)
//   b.add_tag(0, "tag_torso", {0, 0, 10});             // identity axes unless given
//   auto& s = b.add_surface("u_torso", 3);             // 3 vertices
//   s.triangles = {{0, 1, 2}};                         // FILE convention: clockwise front faces
//   s.st = {{0, 0}, {1, 0}, {0, 1}};
//   s.set_vertex(0, 0, {0, 0, 0}, encode_normal({0, 0, 1}));  // frame, vertex, xyz (1/64 units), code
//   std::vector<std::byte> bytes = b.build();
// Blocks are written contiguously: header, frames, tags, surfaces; inside a surface the payload order
// is chosen by `surface_order` (triangles first is what the Blender exporter writes).
// Corruption for tests: `patch_i32("surface[0].ofsEnd", 0)`, `patch_f32("surface[0].st[3]", NAN)`,
// or a free-form hook `patch([](bytes, layout) {...})`; all patches run at the end of build().
// Field names accepted by Md3FileLayout::field():
//   header:  ident version name flags numFrames numTags numSurfaces numSkins ofsFrames ofsTags
//            ofsSurfaces ofsEnd
//   "frame[F]" (+ ".mins" ".maxs" ".localOrigin" ".radius" ".name"), "tag[F][T]" (+ ".name" ".origin" ".axis")
//   "surface[S]" (+ ".ident" ".name" ".flags" ".numFrames" ".numShaders" ".numVerts" ".numTriangles"
//            ".ofsTriangles" ".ofsShaders" ".ofsSt" ".ofsXyzNormals" ".ofsEnd"),
//   "surface[S].triangle[T]" / "surface[S].triangle[T][K]" (index K of triangle T, file order),
//   "surface[S].shader[I]", "surface[S].st[V]", "surface[S].xyz[F][V]" (x; normal code at +6).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "loaders/base/math.h"

namespace md3r::test {

// The id tool encoder (q3 common/mathlib.c NormalToLatLong): angles in degrees * 255/360,
// truncated toward zero, masked to a byte; code = (lat << 8) | lng. +Z -> 0x0000, -Z -> 0x0080.
uint16_t encode_normal(vec3 n);

struct Md3BuilderSurface {
    std::string name;
    std::vector<std::string> shaders{"models/test/skin"};
    int num_verts = 0;
    std::vector<std::array<int32_t, 3>> triangles;  // file order: clockwise front faces
    std::vector<vec2> st;                           // num_verts entries (missing ones are written as 0)
    std::vector<std::array<int16_t, 3>> xyz;        // frame-major [frame * num_verts + v], 1/64 units
    std::vector<uint16_t> normals;                  // frame-major normal codes

    // Grows xyz/normals as needed so (frame, v) exists.
    void set_vertex(int frame, int v, std::array<int16_t, 3> p, uint16_t normal_code);
};

enum class SurfaceBlockOrder {
    TrianglesFirst,  // triangles, shaders, st, xyz (Blender exporter, 157/159 player surfaces)
    ShadersFirst,    // shaders, triangles, st, xyz (the other 2)
    Reversed,        // xyz, st, shaders, triangles (never seen; exercises offset-driven reading)
};

// Where build() put things (absolute byte offsets).
struct Md3FileLayout {
    struct Surface {
        uint64_t start = 0, triangles = 0, shaders = 0, st = 0, xyz = 0, end = 0;
        int num_verts = 0;
    };
    uint64_t frames = 0, tags = 0, surfaces = 0, end = 0;
    int num_frames = 0, num_tags = 0;
    std::vector<Surface> surface;

    // Offset of a named field (see the list at the top of this file), or nullopt if unknown.
    std::optional<uint64_t> field(std::string_view name) const;
};

class Md3Builder {
public:
    SurfaceBlockOrder surface_order = SurfaceBlockOrder::TrianglesFirst;
    std::string header_name;

    // Returns the new frame's index.
    int add_frame(vec3 mins = vec3(0.0f), vec3 maxs = vec3(0.0f), float radius = 0.0f, std::string name = "");
    // Tags of one frame, in order; numTags = the largest per-frame count (short frames padded with
    // unnamed identity tags). Axis rows default to identity.
    Md3Builder& add_tag(int frame, std::string name, vec3 origin, vec3 x = {1, 0, 0}, vec3 y = {0, 1, 0},
                        vec3 z = {0, 0, 1});
    // A surface with num_verts vertices; fill its fields directly. The reference stays valid until
    // the next add_surface.
    Md3BuilderSurface& add_surface(std::string name, int num_verts);
    Md3BuilderSurface& surface(int i) { return surfaces_[static_cast<size_t>(i)]; }
    int frame_count() const { return static_cast<int>(frames_.size()); }

    // Corruption hooks applied after writing, in the order given.
    using Patch = std::function<void(std::vector<std::byte>&, const Md3FileLayout&)>;
    Md3Builder& patch(Patch p);
    Md3Builder& patch_i32(std::string field, int32_t value, uint64_t extra_offset = 0);
    Md3Builder& patch_f32(std::string field, float value, uint64_t extra_offset = 0);
    Md3Builder& patch_bytes(std::string field, std::vector<std::byte> bytes, uint64_t extra_offset = 0);

    std::vector<std::byte> build(Md3FileLayout* layout = nullptr) const;

private:
    struct Frame {
        vec3 mins, maxs;
        float radius;
        std::string name;
    };
    struct Tag {
        std::string name;
        vec3 origin, axis[3];
    };
    std::vector<Frame> frames_;
    std::vector<std::vector<Tag>> tags_;  // per frame
    std::vector<Md3BuilderSurface> surfaces_;
    std::vector<Patch> patches_;
};

// Little-endian writes into a byte buffer (for hand-made corruption).
void put_i32(std::vector<std::byte>& b, uint64_t off, int32_t v);
void put_f32(std::vector<std::byte>& b, uint64_t off, float v);

// A closed test mesh: an octahedron subdivided `level` times (8 * 4^level triangles) and pushed onto
// a sphere of `radius` Quake units centred at the origin, written for every frame already added to
// `b` (frame f translated by (f, 0, 0) Quake units), triangles in the FILE convention (clockwise
// front seen from outside), st from longitude/latitude, and normals encoded from the exact outward
// sphere normal with encode_normal(). Handy for fix-up and renderer tests.
Md3BuilderSurface& add_sphere_surface(Md3Builder& b, std::string name, float radius, int level);

}  // namespace md3r::test
