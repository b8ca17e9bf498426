// tests/fuzz/make_fuzz_seeds.cpp — writes the unit-test fixtures as fuzz seeds: MD3s from the
// in-memory builder (all three surface block orders, tags, several frames, a sphere), pk3s from the zip
// builder (deflated, stored, folders, an entry with '..'), and TGA images (uncompressed, RLE,
// top-down) with fuzz_image's format byte, and the textured crate prop as a GLB. Usage:
// make_fuzz_seeds <corpus-root> (writes <root>/{md3,pk3,image,gltf}/fixture_*). scripts/fuzz.sh runs it.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "loaders/gltf/builtin_props.h"
#include "loaders/gltf/gltf_writer.h"
#include "tests/support/md3_builder.h"
#include "tests/support/zip_builder.h"

namespace {

using namespace md3r;
using namespace md3r::test;
namespace fs = std::filesystem;

std::vector<std::byte> triangle_md3(SurfaceBlockOrder order, int frames) {
    Md3Builder b;
    b.surface_order = order;
    for (int f = 0; f < frames; ++f) {
        b.add_frame({-8, -8, 0}, {8, 8, 16}, 12.0f, "frame" + std::to_string(f));
        b.add_tag(f, "tag_torso", {0, 0, 10.0f + f});
        b.add_tag(f, "tag_weapon", {4, 0, 8}, {0, 1, 0}, {-1, 0, 0}, {0, 0, 1});
    }
    auto& s = b.add_surface("u_torso", 3);
    s.triangles = {{0, 1, 2}};
    s.st = {{0, 0}, {1, 0}, {0, 1}};
    for (int f = 0; f < frames; ++f) {
        s.set_vertex(f, 0, {0, 0, 0}, encode_normal({0, 0, 1}));
        s.set_vertex(f, 1, {static_cast<int16_t>(640 + f), 0, 0}, encode_normal({0, 1, 0}));
        s.set_vertex(f, 2, {0, 640, 64}, encode_normal({1, 0, 0}));
    }
    return b.build();
}

std::vector<std::byte> sphere_md3() {
    Md3Builder b;
    b.add_frame({-16, -16, -16}, {16, 16, 16}, 16.0f);
    b.add_frame({-16, -16, -16}, {17, 16, 16}, 16.0f);
    add_sphere_surface(b, "h_head", 16.0f, 1);
    return b.build();
}

// An 18-byte TGA header (+ image ID) with the given type, size, depth and descriptor.
std::vector<std::byte> tga_header(int type, int w, int h, int bpp, int descriptor, const std::string& id = "") {
    std::vector<std::byte> t(18, std::byte(0));
    t[0] = std::byte(id.size());
    t[2] = std::byte(type);
    t[12] = std::byte(w & 0xff);
    t[13] = std::byte(w >> 8);
    t[14] = std::byte(h & 0xff);
    t[15] = std::byte(h >> 8);
    t[16] = std::byte(bpp);
    t[17] = std::byte(descriptor);
    for (char c : id) t.push_back(std::byte(c));
    return t;
}

bool write(const fs::path& p, std::vector<std::byte> data, int prefix = -1) {
    if (prefix >= 0) data.insert(data.begin(), std::byte(prefix));
    write_file(p, data);
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_fuzz_seeds <corpus-root>\n");
        return 2;
    }
    const fs::path root = argv[1];
    for (const char* d : {"md3", "pk3", "image", "gltf"}) fs::create_directories(root / d);
    try {
        write(root / "md3/fixture_tri_first", triangle_md3(SurfaceBlockOrder::TrianglesFirst, 1));
        write(root / "md3/fixture_shaders_first_3frames", triangle_md3(SurfaceBlockOrder::ShadersFirst, 3));
        write(root / "md3/fixture_reversed_2frames", triangle_md3(SurfaceBlockOrder::Reversed, 2));
        write(root / "md3/fixture_sphere", sphere_md3());

        const std::string cfg = "sex m\nheadoffset 0 0 0\nfootsteps normal\n0 30 0 20\n";
        const std::string skin = "h_head,models/players/x/head.tga\ntag_head,\n";
        const std::string shader = "models/players/x/head\n{\n{\nmap models/players/x/head.tga\nrgbGen identity\n}\n}\n";
        write(root / "pk3/fixture_deflated", make_zip({{"models/players/x/animation.cfg", cfg},
                                                       {"models/players/x/head_default.skin", skin},
                                                       {"scripts/x.shader", shader}}));
        write(root / "pk3/fixture_stored_dirs", make_zip({{"models/", ""}, {"models/players/", ""},
                                                          {"models/players/x/head_default.skin", skin}}, false));
        write(root / "pk3/fixture_dotdot", make_zip({{"../evil.cfg", cfg}, {"ok/a.skin", skin}}));

        std::vector<std::byte> raw = tga_header(2, 2, 2, 32, 8);
        for (int i = 0; i < 16; ++i) raw.push_back(std::byte(i * 16));
        write(root / "image/fixture_tga_raw", raw, 0);
        std::vector<std::byte> top = tga_header(2, 2, 1, 24, 0x20, "id");
        for (int i = 0; i < 6; ++i) top.push_back(std::byte(200 - i));
        write(root / "image/fixture_tga_topdown", top, 0);
        std::vector<std::byte> rle = tga_header(10, 4, 2, 24, 0);
        for (int v : {0x83, 10, 20, 30, 0x03, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}) rle.push_back(std::byte(v));
        write(root / "image/fixture_tga_rle", rle, 0);
        std::vector<std::byte> grey = tga_header(3, 3, 1, 8, 0);
        for (int v : {0, 128, 255}) grey.push_back(std::byte(v));
        write(root / "image/fixture_tga_grey", grey, 0);

        if (auto r = write_glb(make_crate_prop(1.0f), root / "gltf/fixture_crate.glb"); !r.ok()) {
            std::fprintf(stderr, "make_fuzz_seeds: %s\n", r.error().str().c_str());
            return 1;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "make_fuzz_seeds: %s\n", e.what());
        return 1;
    }
    std::printf("make_fuzz_seeds: wrote fixtures under %s\n", root.string().c_str());
    return 0;
}
