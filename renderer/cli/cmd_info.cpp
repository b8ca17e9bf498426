// renderer/cli/cmd_info.cpp — `md3render info PATH`: a readable (or --json) summary of an MD3 file
// or a whole player: parts, frames, surfaces, counts, tags, skins and the texture each surface
// resolves to (and from which archive), animations with effective frame ranges, and warnings.
#include <filesystem>
#include <iostream>

#include "loaders/q3/player_model.h"
#include "renderer/cli/asset_options.h"
#include "renderer/cli/command_registry.h"
#include "renderer/cli/json_writer.h"

namespace md3r::cli {

namespace {

struct InfoArgs {
    std::string path;
    std::string skin;
    std::string team = "default";
    std::string weapon;
    int lod = 0;
    std::string normals = "seed";
    bool json = false;
    bool verbose = false;
    AssetOptions assets;
};

std::string tag_list(const Md3Model& m) {
    std::string s;
    for (int t = 0; t < m.num_tags; ++t) s += (s.empty() ? "" : ", ") + m.tags[t].name;
    return s.empty() ? "-" : s;
}
size_t total_verts(const Md3Model& m) { size_t n = 0; for (auto& s : m.surfaces) n += s.num_verts; return n; }
size_t total_tris(const Md3Model& m) { size_t n = 0; for (auto& s : m.surfaces) n += s.triangles.size(); return n; }

void json_model(JsonWriter& j, const Md3Model& m, const Vfs& vfs, const std::string& vpath) {
    j.field("path", vpath).field("source", vfs.describe(vpath));
    j.field("frames", m.num_frames).field("tags_per_frame", m.num_tags);
    j.key("tags").begin_array();
    for (int t = 0; t < m.num_tags; ++t) j.value(m.tags[t].name);
    j.end_array();
    j.field("vertices", total_verts(m)).field("triangles", total_tris(m));
}

void json_part(JsonWriter& j, const char* name, const PlayerPart& p, const Vfs& vfs) {
    j.begin_object().field("part", name);
    json_model(j, p.model, vfs, p.vpath);
    j.field("skin", p.skin_path);
    j.key("surfaces").begin_array();
    for (size_t i = 0; i < p.model.surfaces.size(); ++i) {
        const auto& s = p.model.surfaces[i];
        const auto& m = p.materials[i];
        j.begin_object().field("name", s.name).field("vertices", s.num_verts).field("triangles", s.triangles.size());
        j.field("skin_value", p.skin_values[i]).field("class", kind_name(m.kind)).field("image", m.image);
        j.field("image_source", m.image.empty() || m.image[0] == '$' ? std::string() : vfs.describe(m.image));
        j.field("two_sided", m.two_sided).field("shader", m.shader_name).field("note", m.note);
        j.end_object();
    }
    j.end_array().end_object();
}

void print_part(std::ostream& os, const char* name, const PlayerPart& p, const Vfs& vfs) {
    const Md3Model& m = p.model;
    os << "  " << name << ": " << vfs.describe(p.vpath) << "\n"
       << "    " << m.num_frames << " frames, " << m.surfaces.size() << " surfaces, " << total_verts(m)
       << " vertices, " << total_tris(m) << " triangles; tags: " << tag_list(m) << "\n";
    if (!p.skin_path.empty()) os << "    skin: " << vfs.describe(p.skin_path) << "\n";
    for (size_t i = 0; i < m.surfaces.size(); ++i) {
        const auto& s = m.surfaces[i];
        const auto& mat = p.materials[i];
        os << "    surface " << s.name << ": " << s.num_verts << " verts, " << s.triangles.size() << " tris -> "
           << kind_name(mat.kind);
        if (mat.two_sided) os << ", two-sided";
        if (!mat.image.empty()) os << ", " << (mat.image[0] == '$' ? mat.image : vfs.describe(mat.image));
        if (!mat.shader_name.empty() && mat.shader) os << " (shader " << mat.shader_name << ")";
        if (!mat.note.empty()) os << "  [" << mat.note << "]";
        os << "\n";
    }
}

std::string range(int first, int num) {
    if (num <= 0) return std::to_string(first - 1);
    return std::to_string(first) + "-" + std::to_string(first + num - 1);
}

// A file or folder on disk (`./mymod/models/players/x/lower.md3`, `~/q3/models/players/x`): its game
// root (the folder above `models/`, else the file's own folder) is mounted as the top loose folder and
// the matching virtual path returned. Anything not on disk is a virtual path and returned unchanged.
std::string disk_path_to_vpath(const std::string& path, AssetOptions& assets) {
    std::error_code ec;
    const bool md3 = path.size() > 4 && (path.compare(path.size() - 4, 4, ".md3") == 0 || path.compare(path.size() - 4, 4, ".MD3") == 0);
    if (path.empty() || !(std::filesystem::is_directory(path, ec) || (md3 && std::filesystem::is_regular_file(path, ec))))
        return path;  // not an MD3 or a folder on disk: a virtual path
    const std::filesystem::path abs = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
    const std::string s = abs.generic_string();
    const size_t models = s.rfind("/models/");
    if (models != std::string::npos) {
        assets.dirs.push_back(s.substr(0, models));
        return s.substr(models + 1);
    }
    if (std::filesystem::is_directory(abs, ec)) return path;  // a folder without models/: not a player folder
    assets.dirs.push_back(abs.parent_path().string());
    return abs.filename().string();
}

int run_info(const InfoArgs& args) {
    InfoArgs a = args;
    a.path = disk_path_to_vpath(a.path, a.assets);
    auto vfs = mount_assets(a.assets);
    if (!vfs) { std::cerr << "md3render info: " << vfs.error().str() << "\n"; return kExitUsage; }
    Md3Options md3;
    if (auto d = parse_normal_decode(a.normals)) md3.decode = *d;
    else { std::cerr << "md3render info: unknown --normals '" << a.normals << "' (seed, engine, 256)\n"; return kExitUsage; }
    Diagnostics diags;

    auto ends_with = [](const std::string& s, const std::string& suf) {
        return s.size() >= suf.size() && std::equal(suf.rbegin(), suf.rend(), s.rbegin(),
                   [](char x, char y) { return std::tolower((unsigned char)x) == std::tolower((unsigned char)y); });
    };
    if (ends_with(a.path, ".md3")) {
        auto m = load_md3(*vfs, a.path, md3, diags);
        if (!m) { std::cerr << "md3render info: " << m.error().str() << "\n"; return kExitUsage; }
        if (a.json) {
            JsonWriter j;
            j.begin_object();
            json_model(j, *m, *vfs, a.path);
            j.key("surfaces").begin_array();
            for (auto& s : m->surfaces)
                j.begin_object().field("name", s.name).field("vertices", s.num_verts)
                    .field("triangles", s.triangles.size()).field("shader", s.shaders.empty() ? "" : s.shaders[0]).end_object();
            j.end_array().key("warnings").begin_array();
            for (auto& d : diags.items()) j.value(d.str());
            j.end_array().end_object();
            std::cout << j.str() << "\n";
        } else {
            std::cout << vfs->describe(a.path) << "\n  " << m->num_frames << " frames, " << m->surfaces.size()
                      << " surfaces, " << total_verts(*m) << " vertices, " << total_tris(*m)
                      << " triangles; tags: " << tag_list(*m) << "\n";
            for (auto& s : m->surfaces)
                std::cout << "  surface " << s.name << ": " << s.num_verts << " verts, " << s.triangles.size()
                          << " tris, shader '" << (s.shaders.empty() ? "" : s.shaders[0]) << "'\n";
            for (auto& d : diags.items()) std::cout << "  " << d.str() << "\n";
        }
        return kExitOk;
    }

    std::string model = a.path;
    if (auto p = model.find("models/players/"); p != std::string::npos) model = model.substr(p + 15);
    while (!model.empty() && model.back() == '/') model.pop_back();
    Diagnostics shader_diags;  // about every script in the search path; shown only with --verbose
    ShaderLibrary shaders = load_shader_library(*vfs, shader_diags);
    if (a.verbose) diags.append(shader_diags);
    PlayerLoadOptions o;
    o.model = model;
    o.skin = a.skin;
    o.team = a.team;
    o.weapon = a.weapon;
    o.lod = a.lod;
    o.md3 = md3;
    auto pm = load_player(*vfs, shaders, o, diags);
    if (!pm) {
        std::cerr << "md3render info: " << pm.error().str() << "\n";
        auto players = list_players(*vfs);
        if (!players.empty()) {
            std::cerr << "  players available:";
            for (auto& p : players) std::cerr << " " << p;
            std::cerr << "\n";
        }
        return kExitUsage;
    }
    const PlayerPart* parts[5] = {&pm->lower, &pm->upper, &pm->head, pm->weapon ? &*pm->weapon : nullptr,
                                  pm->barrel ? &*pm->barrel : nullptr};
    const char* names[5] = {"lower", "upper", "head", "weapon", "barrel"};
    const AnimationSet& an = pm->anims;
    if (a.json) {
        JsonWriter j;
        j.begin_object().field("player", pm->name).field("skin", pm->skin).field("team", pm->team);
        j.key("skins").begin_array();
        for (auto& s : list_skins(*vfs, pm->name)) j.value(s);
        j.end_array();
        j.key("parts").begin_array();
        for (int i = 0; i < 5; ++i)
            if (parts[i]) json_part(j, names[i], *parts[i], *vfs);
        j.end_array();
        j.field("animation_cfg", pm->animation_cfg_path).field("legs_skip", an.legs_skip);
        j.key("animations").begin_array();
        for (int i = 0; i < kAnimCount; ++i) {
            const Animation& r = an.anims[i];
            j.begin_object().field("name", anim_name(static_cast<AnimId>(i))).field("first", r.first_frame)
                .field("frames", r.num_frames).field("loop", r.loop_frames).field("fps", static_cast<double>(r.fps))
                .field("frame_ms", r.frame_duration_ms).field("reversed", r.reversed).end_object();
        }
        j.end_array().key("warnings").begin_array();
        for (auto& d : diags.items()) j.value(d.str());
        j.end_array().end_object();
        std::cout << j.str() << "\n";
        return kExitOk;
    }
    std::cout << "player " << pm->name << " (skin " << pm->skin << ", team " << pm->team << ")\n";
    std::cout << "  skins available:";
    for (auto& s : list_skins(*vfs, pm->name)) std::cout << " " << s;
    std::cout << "\n";
    for (int i = 0; i < 5; ++i)
        if (parts[i]) print_part(std::cout, names[i], *parts[i], *vfs);
    std::cout << "  animations (" << vfs->describe(pm->animation_cfg_path) << ", legs skip " << an.legs_skip
              << "):\n";
    for (int i = 0; i < kAnimCount; ++i) {
        AnimId id = static_cast<AnimId>(i);
        if (anim_part(id) == AnimPart::Flag) continue;
        const Animation& r = an.anims[i];
        char line[160];
        std::snprintf(line, sizeof line, "    %-18s frames %-9s loop %-3d %5.1f fps (%.0f ms/frame)%s\n",
                      std::string(anim_name(id)).c_str(), range(r.first_frame, r.num_frames).c_str(), r.loop_frames,
                      static_cast<double>(r.fps), r.frame_duration_ms, r.reversed ? " reversed" : "");
        std::cout << line;
    }
    if (!diags.items().empty()) {
        std::cout << "  diagnostics:\n";
        for (auto& d : diags.items()) std::cout << "    " << d.str() << "\n";
    }
    return kExitOk;
}

}  // namespace

void add_info_command(CLI::App& root, std::vector<Command>& out) {
    auto args = std::make_shared<InfoArgs>();
    CLI::App* sub = root.add_subcommand("info", "summarise an MD3 file or a player model");
    sub->add_option("path", args->path, "an MD3 in the VFS (models/.../x.md3) or a player (sergei, models/players/sergei)")
        ->required();
    sub->add_option("--skin", args->skin, "skin name (default: default)");
    sub->add_option("--team", args->team, "default, red or blue");
    sub->add_option("--weapon", args->weapon, "weapon folder under models/weapons2 (e.g. bfg)");
    sub->add_option("--normals", args->normals, "normal decoding: seed (default), engine, 256");
    sub->add_flag("--json", args->json, "machine-readable output");
    sub->add_flag("-v,--verbose", args->verbose, "also list diagnostics about every shader script in the search path");
    sub->add_option("--lod", args->lod, "level of detail: 0 full (default), 1, 2 (the _1 / _2 MD3s)")->check(CLI::Range(0, 2));
    add_asset_options(*sub, args->assets);
    out.push_back({sub, [args] { return run_info(*args); }});
}

}  // namespace md3r::cli
