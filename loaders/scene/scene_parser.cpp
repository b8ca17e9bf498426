// loaders/scene/scene_parser.cpp — parse_scene: TOML text (+ --set overrides) -> SceneDesc,
// section by section, every error gathered, sorted in file order.
#include "loaders/scene/scene_parser.h"

#include <algorithm>
#include <exception>
#include <fstream>
#include <optional>

#include "loaders/scene/scene_overrides.h"
#include "loaders/scene/scene_sections.h"

namespace md3r {

using namespace scene_detail;

namespace {

const toml::table* section(TableReader& top, const char* name) {
    const toml::node* n = top.take(name);
    if (!n) return nullptr;
    if (const auto* t = n->as_table()) return t;
    top.ctx().error(top.ctx().loc(*n), std::string(name) + ": expected a table ([" + name + "]), got " + type_phrase(*n));
    return nullptr;
}

std::vector<const toml::table*> array_section(TableReader& top, const char* name) {
    std::vector<const toml::table*> out;
    const toml::node* n = top.take(name);
    if (!n) return out;
    const auto* a = n->as_array();
    if (!a || !a->is_array_of_tables()) {
        top.ctx().error(top.ctx().loc(*n), std::string(name) + ": expected [[" + name + "]] tables, got " +
                                               (a ? std::string("an array of values") : type_phrase(*n)));
        return out;
    }
    if (a->size() > kMaxArrayTables) {
        top.ctx().error(top.ctx().loc(*n), std::string(name) + ": " + std::to_string(a->size()) + " [[" + name +
                                               "]] tables, more than the limit of " + std::to_string(kMaxArrayTables));
        return out;
    }
    for (const auto& e : *a) out.push_back(e.as_table());
    return out;
}

void convert(const toml::table& root, ParseCtx& ctx, SceneDesc& s) {
    TableReader top(root, "", "the scene file", ctx);
    if (const auto* t = section(top, "render")) {
        TableReader r(*t, "render", "[render]", ctx);
        parse_render(r, s.render);
    }
    if (const auto* t = section(top, "frames")) {
        TableReader r(*t, "frames", "[frames]", ctx);
        parse_frames(r, s.frames);
    }
    if (const auto* t = section(top, "output")) {
        TableReader r(*t, "output", "[output]", ctx);
        parse_output(r, s.frames, s.output);
    }
    if (const auto* t = section(top, "assets")) {
        TableReader r(*t, "assets", "[assets]", ctx);
        parse_assets(r, s.assets);
    }
    if (const auto* t = section(top, "ground")) {
        TableReader r(*t, "ground", "[ground]", ctx);
        parse_ground(r, s.ground);
    }
    for (const auto* t : array_section(top, "character")) {
        TableReader r(*t, "character", "[[character]]", ctx);
        SceneCharacter c;
        parse_character(r, s.frames.fps, c);
        auto dup = std::find_if(s.characters.begin(), s.characters.end(),
                                [&](const SceneCharacter& o) { return !c.name.empty() && o.name == c.name; });
        if (dup != s.characters.end()) {
            ctx.error(ctx.loc(*t->get("name")), "duplicate character name '" + c.name + "' (first defined at " +
                                                    dup->loc.str() + ")");
            continue;
        }
        s.characters.push_back(std::move(c));
    }
    if (const auto* t = section(top, "camera")) {
        TableReader r(*t, "camera", "[camera]", ctx);
        parse_camera(r, s, s.camera);
    } else if (!root.contains("camera")) {
        ctx.error(SourceLoc{ctx.file},
                  "the scene has no [camera] (give position + look_at, [[camera.key]] or [camera.turntable])");
    }
    std::optional<SourceLoc> env_loc;
    for (const auto* t : array_section(top, "light")) {
        TableReader r(*t, "light", "[[light]]", ctx);
        SceneLight l;
        parse_light(r, l);
        if (r.has("type") && l.type == SceneLightType::Environment) {
            if (env_loc) {
                ctx.error(l.loc, "only one environment light is allowed (the first is at " + env_loc->str() + ")");
                continue;
            }
            env_loc = l.loc;
        }
        s.lights.push_back(std::move(l));
    }
    for (const auto* t : array_section(top, "prop")) {
        TableReader r(*t, "prop", "[[prop]]", ctx);
        SceneProp p;
        parse_prop(r, p);
        s.props.push_back(std::move(p));
    }
    for (const auto* t : array_section(top, "material")) {
        TableReader r(*t, "material", "[[material]]", ctx);
        SceneMaterial m;
        parse_material(r, s, m);
        s.materials.push_back(std::move(m));
    }
    check_light_groups(s, ctx);
    check_aov_memory(s, ctx);
    top.finish();
}

}  // namespace

namespace scene_detail {

Expected<SceneDesc> build_scene(std::string_view text, std::string_view file_name,
                                const std::filesystem::path& scene_dir, const std::vector<std::string>& overrides,
                                std::vector<Error>* all_errors) {
    ParseCtx ctx;
    ctx.file = std::string(file_name);
    std::error_code ec;
    ctx.scene_dir = std::filesystem::absolute(scene_dir.empty() ? std::filesystem::path(".") : scene_dir, ec);
    if (ec) ctx.scene_dir = scene_dir;
    ctx.scene_dir = ctx.scene_dir.lexically_normal();
    if (!ctx.scene_dir.empty() && !ctx.scene_dir.has_filename()) ctx.scene_dir = ctx.scene_dir.parent_path();

    SceneDesc s;
    s.file_name = ctx.file;
    s.scene_dir = ctx.scene_dir;
    s.source_text = std::string(text);
    s.overrides = overrides;

    try {
        if (text.size() > kMaxSceneFileBytes) {
            ctx.error(SourceLoc{ctx.file}, "scene file is " + std::to_string(text.size()) + " bytes, more than the " +
                                               std::to_string(kMaxSceneFileBytes) + "-byte limit");
        } else {
            toml::table root;
            bool parsed = false;
#if TOML_EXCEPTIONS
            try {
                root = toml::parse(text, file_name);
                parsed = true;
            } catch (const toml::parse_error& e) {
                ctx.error(ctx.loc(e.source()), "TOML syntax error: " + std::string(e.description()));
            }
#else
            toml::parse_result res = toml::parse(text, file_name);
            if (res) {
                root = std::move(res).table();
                parsed = true;
            } else {
                ctx.error(ctx.loc(res.error().source()), "TOML syntax error: " + std::string(res.error().description()));
            }
#endif
            if (parsed) {
                for (const auto& o : overrides) apply_override_text(root, o, ctx);
                if (ctx.errors.empty()) convert(root, ctx, s);
            }
        }
    } catch (const std::exception& e) {
        ctx.error(SourceLoc{ctx.file}, std::string("internal error while reading the scene: ") + e.what());
    }

    std::stable_sort(ctx.errors.begin(), ctx.errors.end(), [](const Error& a, const Error& b) {
        if (a.where.line != b.where.line) return a.where.line < b.where.line;
        return a.where.column < b.where.column;
    });
    if (ctx.dropped)
        ctx.errors.emplace_back(SourceLoc{ctx.file}, std::to_string(ctx.dropped) + " more errors not shown");
    if (all_errors) *all_errors = ctx.errors;
    if (!ctx.errors.empty()) return fail(ctx.errors.front());
    return s;
}

}  // namespace scene_detail

Expected<SceneDesc> parse_scene(std::string_view text, std::string_view file_name,
                                const std::filesystem::path& scene_dir, std::vector<Error>* all_errors) {
    return build_scene(text, file_name, scene_dir, {}, all_errors);
}

Expected<std::string> read_scene_file(const std::filesystem::path& path) {
    const SourceLoc where{path.string()};
    std::error_code ec;
    const uint64_t size = std::filesystem::file_size(path, ec);
    if (ec) return fail(where, "cannot read scene file: " + ec.message());
    if (size > kMaxSceneFileBytes)
        return fail(where, "scene file is " + std::to_string(size) + " bytes, more than the " +
                               std::to_string(kMaxSceneFileBytes) + "-byte limit");
    std::ifstream f(path, std::ios::binary);
    std::string text(static_cast<size_t>(size), '\0');
    if (!f || !f.read(text.data(), static_cast<std::streamsize>(size)))
        return fail(where, "cannot read scene file");
    return text;
}

std::string format_errors(const std::vector<Error>& errors) {
    std::string out;
    for (const auto& e : errors) out += e.str() + "\n";
    return out;
}

}  // namespace md3r
