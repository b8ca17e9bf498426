// tests/support/md3_builder.cpp — the in-memory MD3 writer, its layout/field lookup, and the sphere mesh.
#include "tests/support/md3_builder.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include "loaders/md3/md3_layout.h"

namespace md3r::test {

using namespace md3r::md3_layout;

uint16_t encode_normal(vec3 n) {
    // id common/mathlib.c NormalToLatLong.
    if (n.x == 0.0f && n.y == 0.0f) return n.z > 0.0f ? 0x0000 : 0x0080;
    constexpr double kRad2Deg = 180.0 / 3.14159265358979323846;
    int a = static_cast<int>(std::atan2(static_cast<double>(n.y), static_cast<double>(n.x)) * kRad2Deg * (255.0 / 360.0));
    int b = static_cast<int>(std::acos(std::clamp(static_cast<double>(n.z), -1.0, 1.0)) * kRad2Deg * (255.0 / 360.0));
    a &= 0xff;
    b &= 0xff;
    return static_cast<uint16_t>((a << 8) | b);
}

void Md3BuilderSurface::set_vertex(int frame, int v, std::array<int16_t, 3> p, uint16_t normal_code) {
    const size_t i = static_cast<size_t>(frame) * static_cast<size_t>(num_verts) + static_cast<size_t>(v);
    if (xyz.size() <= i) xyz.resize(i + 1, {0, 0, 0});
    if (normals.size() <= i) normals.resize(i + 1, 0);
    xyz[i] = p;
    normals[i] = normal_code;
}

int Md3Builder::add_frame(vec3 mins, vec3 maxs, float radius, std::string name) {
    frames_.push_back({mins, maxs, radius, std::move(name)});
    tags_.emplace_back();
    return static_cast<int>(frames_.size()) - 1;
}

Md3Builder& Md3Builder::add_tag(int frame, std::string name, vec3 origin, vec3 x, vec3 y, vec3 z) {
    if (static_cast<size_t>(frame) >= tags_.size()) tags_.resize(static_cast<size_t>(frame) + 1);
    tags_[static_cast<size_t>(frame)].push_back({std::move(name), origin, {x, y, z}});
    return *this;
}

Md3BuilderSurface& Md3Builder::add_surface(std::string name, int num_verts) {
    surfaces_.emplace_back();
    surfaces_.back().name = std::move(name);
    surfaces_.back().num_verts = num_verts;
    return surfaces_.back();
}

Md3Builder& Md3Builder::patch(Patch p) {
    patches_.push_back(std::move(p));
    return *this;
}

Md3Builder& Md3Builder::patch_bytes(std::string field, std::vector<std::byte> bytes, uint64_t extra_offset) {
    return patch([field = std::move(field), bytes = std::move(bytes), extra_offset](std::vector<std::byte>& b,
                                                                                   const Md3FileLayout& l) {
        const auto off = l.field(field);
        if (!off) return;  // unknown field: leave the file alone (the test's expectation will fail)
        const uint64_t at = *off + extra_offset;
        if (at + bytes.size() > b.size()) b.resize(at + bytes.size());
        std::memcpy(b.data() + at, bytes.data(), bytes.size());
    });
}

Md3Builder& Md3Builder::patch_i32(std::string field, int32_t value, uint64_t extra_offset) {
    std::vector<std::byte> v(4);
    std::memcpy(v.data(), &value, 4);
    return patch_bytes(std::move(field), std::move(v), extra_offset);
}

Md3Builder& Md3Builder::patch_f32(std::string field, float value, uint64_t extra_offset) {
    std::vector<std::byte> v(4);
    std::memcpy(v.data(), &value, 4);
    return patch_bytes(std::move(field), std::move(v), extra_offset);
}

void put_i32(std::vector<std::byte>& b, uint64_t off, int32_t v) {
    if (off + 4 > b.size()) b.resize(off + 4);
    std::memcpy(b.data() + off, &v, 4);
}
void put_f32(std::vector<std::byte>& b, uint64_t off, float v) {
    if (off + 4 > b.size()) b.resize(off + 4);
    std::memcpy(b.data() + off, &v, 4);
}

namespace {

void put_i16(std::vector<std::byte>& b, uint64_t off, int16_t v) { std::memcpy(b.data() + off, &v, 2); }
void put_u16(std::vector<std::byte>& b, uint64_t off, uint16_t v) { std::memcpy(b.data() + off, &v, 2); }
void put_str(std::vector<std::byte>& b, uint64_t off, const std::string& s, size_t field) {
    std::memcpy(b.data() + off, s.data(), std::min(s.size(), field - 1));  // always NUL-terminated
}
void put_v3(std::vector<std::byte>& b, uint64_t off, vec3 v) {
    put_f32(b, off, v.x);
    put_f32(b, off + 4, v.y);
    put_f32(b, off + 8, v.z);
}

// Parses "word" or "word[1]" or "word[1][2]" into name and indices.
bool parse_part(std::string_view part, std::string& name, std::vector<long>& idx) {
    const size_t br = part.find('[');
    name = std::string(part.substr(0, br));
    idx.clear();
    while (br != std::string_view::npos && !part.empty()) {
        const size_t open = part.find('[');
        if (open == std::string_view::npos) break;
        const size_t close = part.find(']', open);
        if (close == std::string_view::npos) return false;
        idx.push_back(std::stol(std::string(part.substr(open + 1, close - open - 1))));
        part = part.substr(close + 1);
    }
    return true;
}

}  // namespace

std::optional<uint64_t> Md3FileLayout::field(std::string_view name) const {
    static const std::map<std::string, uint64_t> header = {
        {"ident", kHdrIdent}, {"version", kHdrVersion}, {"name", kHdrName}, {"flags", kHdrFlags},
        {"numFrames", kHdrNumFrames}, {"numTags", kHdrNumTags}, {"numSurfaces", kHdrNumSurfaces},
        {"numSkins", kHdrNumSkins}, {"ofsFrames", kHdrOfsFrames}, {"ofsTags", kHdrOfsTags},
        {"ofsSurfaces", kHdrOfsSurfaces}, {"ofsEnd", kHdrOfsEnd}};
    static const std::map<std::string, uint64_t> surf = {
        {"ident", kSrfIdent}, {"name", kSrfName}, {"flags", kSrfFlags}, {"numFrames", kSrfNumFrames},
        {"numShaders", kSrfNumShaders}, {"numVerts", kSrfNumVerts}, {"numTriangles", kSrfNumTriangles},
        {"ofsTriangles", kSrfOfsTriangles}, {"ofsShaders", kSrfOfsShaders}, {"ofsSt", kSrfOfsSt},
        {"ofsXyzNormals", kSrfOfsXyzNormals}, {"ofsEnd", kSrfOfsEnd}};
    static const std::map<std::string, uint64_t> frame = {
        {"mins", kFrmMins}, {"maxs", kFrmMaxs}, {"localOrigin", kFrmLocalOrigin}, {"radius", kFrmRadius}, {"name", kFrmName}};
    static const std::map<std::string, uint64_t> tag = {{"name", kTagName}, {"origin", kTagOrigin}, {"axis", kTagAxis}};

    if (auto it = header.find(std::string(name)); it != header.end()) return it->second;
    std::vector<std::string_view> parts;
    for (size_t pos = 0;;) {
        const size_t dot = name.find('.', pos);
        parts.push_back(name.substr(pos, dot == std::string_view::npos ? std::string_view::npos : dot - pos));
        if (dot == std::string_view::npos) break;
        pos = dot + 1;
    }
    std::string n0, n1, n2;
    std::vector<long> i0, i1;
    if (!parse_part(parts[0], n0, i0)) return std::nullopt;
    if (n0 == "frame" && i0.size() == 1 && parts.size() <= 2) {
        const uint64_t at = frames + static_cast<uint64_t>(i0[0]) * kFrameSize;
        if (parts.size() == 1) return at;
        auto it = frame.find(std::string(parts[1]));
        return it == frame.end() ? std::nullopt : std::optional<uint64_t>(at + it->second);
    }
    if (n0 == "tag" && i0.size() == 2 && parts.size() <= 2) {
        const uint64_t at = tags + (static_cast<uint64_t>(i0[0]) * num_tags + static_cast<uint64_t>(i0[1])) * kTagSize;
        if (parts.size() == 1) return at;
        auto it = tag.find(std::string(parts[1]));
        return it == tag.end() ? std::nullopt : std::optional<uint64_t>(at + it->second);
    }
    if (n0 == "surface" && i0.size() == 1 && parts.size() <= 2) {
        if (i0[0] < 0 || static_cast<size_t>(i0[0]) >= surface.size()) return std::nullopt;
        const Surface& s = surface[static_cast<size_t>(i0[0])];
        if (parts.size() == 1) return s.start;
        if (auto it = surf.find(std::string(parts[1])); it != surf.end()) return s.start + it->second;
        if (!parse_part(parts[1], n1, i1)) return std::nullopt;
        if (n1 == "triangle" && (i1.size() == 1 || i1.size() == 2))
            return s.triangles + static_cast<uint64_t>(i1[0]) * kTriangleSize + (i1.size() == 2 ? 4u * i1[1] : 0u);
        if (n1 == "shader" && i1.size() == 1) return s.shaders + static_cast<uint64_t>(i1[0]) * kShaderSize;
        if (n1 == "st" && i1.size() == 1) return s.st + static_cast<uint64_t>(i1[0]) * kStSize;
        if (n1 == "xyz" && i1.size() == 2)
            return s.xyz + (static_cast<uint64_t>(i1[0]) * s.num_verts + static_cast<uint64_t>(i1[1])) * kXyzNormalSize;
    }
    return std::nullopt;
}

std::vector<std::byte> Md3Builder::build(Md3FileLayout* layout_out) const {
    Md3FileLayout L;
    const int nf = static_cast<int>(frames_.size());
    int nt = 0;
    for (const auto& t : tags_) nt = std::max(nt, static_cast<int>(t.size()));
    L.num_frames = nf;
    L.num_tags = nt;
    L.frames = kHeaderSize;
    L.tags = L.frames + nf * kFrameSize;
    L.surfaces = L.tags + static_cast<uint64_t>(nf) * nt * kTagSize;
    uint64_t pos = L.surfaces;
    for (const auto& s : surfaces_) {
        Md3FileLayout::Surface ls;
        ls.start = pos;
        ls.num_verts = s.num_verts;
        const uint64_t tri = s.triangles.size() * kTriangleSize, sh = s.shaders.size() * kShaderSize;
        const uint64_t st = static_cast<uint64_t>(s.num_verts) * kStSize;
        const uint64_t xyz = static_cast<uint64_t>(s.num_verts) * nf * kXyzNormalSize;
        uint64_t p = pos + kSurfaceHeaderSize;
        auto place = [&p](uint64_t& where, uint64_t size) { where = p; p += size; };
        switch (surface_order) {
            case SurfaceBlockOrder::TrianglesFirst: place(ls.triangles, tri); place(ls.shaders, sh); place(ls.st, st); place(ls.xyz, xyz); break;
            case SurfaceBlockOrder::ShadersFirst: place(ls.shaders, sh); place(ls.triangles, tri); place(ls.st, st); place(ls.xyz, xyz); break;
            case SurfaceBlockOrder::Reversed: place(ls.xyz, xyz); place(ls.st, st); place(ls.shaders, sh); place(ls.triangles, tri); break;
        }
        ls.end = p;
        pos = p;
        L.surface.push_back(ls);
    }
    L.end = pos;

    std::vector<std::byte> b(L.end, std::byte{0});
    std::memcpy(b.data(), "IDP3", 4);
    put_i32(b, kHdrVersion, kVersion);
    put_str(b, kHdrName, header_name, kNameSize);
    put_i32(b, kHdrNumFrames, nf);
    put_i32(b, kHdrNumTags, nt);
    put_i32(b, kHdrNumSurfaces, static_cast<int32_t>(surfaces_.size()));
    put_i32(b, kHdrOfsFrames, static_cast<int32_t>(L.frames));
    put_i32(b, kHdrOfsTags, static_cast<int32_t>(L.tags));
    put_i32(b, kHdrOfsSurfaces, static_cast<int32_t>(L.surfaces));
    put_i32(b, kHdrOfsEnd, static_cast<int32_t>(L.end));
    for (int f = 0; f < nf; ++f) {
        const uint64_t at = L.frames + f * kFrameSize;
        const Frame& fr = frames_[static_cast<size_t>(f)];
        put_v3(b, at + kFrmMins, fr.mins);
        put_v3(b, at + kFrmMaxs, fr.maxs);
        put_f32(b, at + kFrmRadius, fr.radius);
        put_str(b, at + kFrmName, fr.name, kFrameNameSize);
        for (int t = 0; t < nt; ++t) {
            const uint64_t ta = L.tags + (static_cast<uint64_t>(f) * nt + t) * kTagSize;
            const auto& ft = tags_[static_cast<size_t>(f)];
            const Tag tag = static_cast<size_t>(t) < ft.size() ? ft[static_cast<size_t>(t)]
                                                               : Tag{"", vec3(0.0f), {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
            put_str(b, ta + kTagName, tag.name, kNameSize);
            put_v3(b, ta + kTagOrigin, tag.origin);
            for (int r = 0; r < 3; ++r) put_v3(b, ta + kTagAxis + 12 * r, tag.axis[r]);
        }
    }
    for (size_t si = 0; si < surfaces_.size(); ++si) {
        const Md3BuilderSurface& s = surfaces_[si];
        const Md3FileLayout::Surface& ls = L.surface[si];
        const uint64_t at = ls.start;
        std::memcpy(b.data() + at, "IDP3", 4);
        put_str(b, at + kSrfName, s.name, kNameSize);
        put_i32(b, at + kSrfNumFrames, nf);
        put_i32(b, at + kSrfNumShaders, static_cast<int32_t>(s.shaders.size()));
        put_i32(b, at + kSrfNumVerts, s.num_verts);
        put_i32(b, at + kSrfNumTriangles, static_cast<int32_t>(s.triangles.size()));
        put_i32(b, at + kSrfOfsTriangles, static_cast<int32_t>(ls.triangles - at));
        put_i32(b, at + kSrfOfsShaders, static_cast<int32_t>(ls.shaders - at));
        put_i32(b, at + kSrfOfsSt, static_cast<int32_t>(ls.st - at));
        put_i32(b, at + kSrfOfsXyzNormals, static_cast<int32_t>(ls.xyz - at));
        put_i32(b, at + kSrfOfsEnd, static_cast<int32_t>(ls.end - at));
        for (size_t i = 0; i < s.shaders.size(); ++i) {
            put_str(b, ls.shaders + i * kShaderSize, s.shaders[i], kNameSize);
            put_i32(b, ls.shaders + i * kShaderSize + 64, static_cast<int32_t>(i));
        }
        for (size_t t = 0; t < s.triangles.size(); ++t)
            for (int k = 0; k < 3; ++k) put_i32(b, ls.triangles + t * kTriangleSize + 4 * k, s.triangles[t][static_cast<size_t>(k)]);
        for (size_t v = 0; v < s.st.size() && v < static_cast<size_t>(s.num_verts); ++v) {
            put_f32(b, ls.st + v * kStSize, s.st[v].x);
            put_f32(b, ls.st + v * kStSize + 4, s.st[v].y);
        }
        const size_t nvf = static_cast<size_t>(s.num_verts) * nf;
        for (size_t i = 0; i < nvf; ++i) {
            const uint64_t va = ls.xyz + i * kXyzNormalSize;
            if (i < s.xyz.size())
                for (int k = 0; k < 3; ++k) put_i16(b, va + 2 * k, s.xyz[i][static_cast<size_t>(k)]);
            if (i < s.normals.size()) put_u16(b, va + 6, s.normals[i]);
        }
    }
    for (const auto& p : patches_) p(b, L);
    if (layout_out) *layout_out = L;
    return b;
}

Md3BuilderSurface& add_sphere_surface(Md3Builder& b, std::string name, float radius, int level) {
    std::vector<vec3> pts = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    std::vector<std::array<int32_t, 3>> ccw;  // counter-clockwise seen from outside
    for (int sx = 0; sx < 2; ++sx)
        for (int sy = 0; sy < 2; ++sy)
            for (int sz = 0; sz < 2; ++sz) {
                const int x = sx, y = 2 + sy, z = 4 + sz;
                const bool flip = (sx + sy + sz) % 2 == 1;  // an odd number of negative axes flips the order
                ccw.push_back(flip ? std::array<int32_t, 3>{x, z, y} : std::array<int32_t, 3>{x, y, z});
            }
    for (int l = 0; l < level; ++l) {
        std::map<std::pair<int, int>, int> mid;
        auto midpoint = [&](int a, int c) {
            const auto key = std::minmax(a, c);
            auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            pts.push_back(glm::normalize(pts[static_cast<size_t>(a)] + pts[static_cast<size_t>(c)]));
            const int id = static_cast<int>(pts.size()) - 1;
            mid.emplace(key, id);
            return id;
        };
        std::vector<std::array<int32_t, 3>> next;
        for (const auto& t : ccw) {
            const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
            next.push_back({t[0], ab, ca});
            next.push_back({ab, t[1], bc});
            next.push_back({ca, bc, t[2]});
            next.push_back({ab, bc, ca});
        }
        ccw = std::move(next);
    }
    Md3BuilderSurface& s = b.add_surface(std::move(name), static_cast<int>(pts.size()));
    for (const auto& t : ccw) s.triangles.push_back({t[0], t[2], t[1]});  // file: clockwise front
    for (const vec3& p : pts)
        s.st.push_back({0.5f + std::atan2(p.y, p.x) / 6.2831853f, std::acos(std::clamp(p.z, -1.0f, 1.0f)) / 3.1415927f});
    for (int f = 0; f < std::max(1, b.frame_count()); ++f)
        for (size_t v = 0; v < pts.size(); ++v) {
            const vec3 q = pts[v] * radius * 64.0f + vec3(64.0f * f, 0, 0);
            s.set_vertex(f, static_cast<int>(v),
                         {static_cast<int16_t>(std::lround(q.x)), static_cast<int16_t>(std::lround(q.y)),
                          static_cast<int16_t>(std::lround(q.z))},
                         encode_normal(pts[v]));
        }
    return s;
}

}  // namespace md3r::test
