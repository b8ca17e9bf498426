// loaders/scene/parse_settings.cpp — the singular settings sections: [render], [frames],
// [output], [assets], [ground].
#include <algorithm>
#include <cctype>

#include "loaders/scene/scene_parser.h"
#include "loaders/scene/scene_sections.h"

namespace md3r::scene_detail {

namespace {

bool ends_with_ci(const std::string& s, std::string_view suffix) {
    if (s.size() < suffix.size()) return false;
    for (size_t i = 0; i < suffix.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i]) return false;
    return true;
}

// "A-B" or "N" (non-negative integers, optional spaces around the parts).
bool parse_range_text(const std::string& text, int& a, int& b) {
    size_t i = 0;
    auto skip = [&] { while (i < text.size() && text[i] == ' ') ++i; };
    auto number = [&](int& out) {
        size_t start = i;
        long long v = 0;
        while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])) && i - start < 9)
            v = v * 10 + (text[i++] - '0');
        if (i == start || (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])))) return false;
        out = static_cast<int>(v);
        return true;
    };
    skip();
    if (!number(a)) return false;
    skip();
    if (i == text.size()) {
        b = a;
        return true;
    }
    if (text[i] != '-') return false;
    ++i;
    skip();
    if (!number(b)) return false;
    skip();
    return i == text.size();
}

}  // namespace

void parse_render(TableReader& r, SceneRender& out) {
    ParseCtx& ctx = r.ctx();
    out.loc = r.loc();
    if (const toml::node* n = r.take("resolution")) {
        const auto* a = n->as_array();
        if (!a) {
            ctx.error(ctx.loc(*n), "render.resolution: expected [width, height], got " + type_phrase(*n));
        } else if (a->size() != 2) {
            ctx.error(ctx.loc(*n), "render.resolution: expected [width, height], got " + std::to_string(a->size()) +
                                       (a->size() == 1 ? " element" : " elements"));
        } else {
            auto w = node_int((*a)[0], "render.resolution width", between(1, 16384), ctx);
            auto h = node_int((*a)[1], "render.resolution height", between(1, 16384), ctx);
            if (w && h && static_cast<uint64_t>(*w) * static_cast<uint64_t>(*h) > kMaxRenderPixels) {
                ctx.error(ctx.loc(*n), "render.resolution " + std::to_string(*w) + "x" + std::to_string(*h) + " has " +
                                           std::to_string(static_cast<uint64_t>(*w) * static_cast<uint64_t>(*h)) +
                                           " pixels, more than the limit of " + std::to_string(kMaxRenderPixels) +
                                           " (7680x4320)");
            } else if (w && h) {
                out.width = static_cast<int>(*w);
                out.height = static_cast<int>(*h);
            }
        }
    }
    r.get_int("spp", out.spp, between(1, 1 << 20));
    r.get_int("max_depth", out.max_depth, between(1, 1024));
    r.get_int("light_samples", out.light_samples, between(1, 8));
    r.get_u64("seed", out.seed);
    r.get_int("threads", out.threads, between(0, 1024));
    r.get_enum("filter", out.filter,
               {{"box", FilterKind::Box}, {"gaussian", FilterKind::Gaussian}, {"blackman-harris", FilterKind::BlackmanHarris}});
    r.get_float("filter_radius", out.filter_radius, {0.0, 8.0, false, true});
    r.get_enum("sampler", out.sampler, {{"sobol", SamplerKind::Sobol}, {"zsobol", SamplerKind::ZSobol}, {"independent", SamplerKind::Independent}});
    r.get_enum("bvh_update", out.bvh_update,
               {{"auto", SceneBvhUpdate::Auto}, {"refit", SceneBvhUpdate::Refit}, {"rebuild", SceneBvhUpdate::Rebuild}});
    r.get_bool("transparent_film", out.transparent_film);
    r.get_bool("adaptive", out.adaptive);
    r.get_bool("denoise", out.denoise);
    r.get_float("noise_threshold", out.noise_threshold, {0.0, 1.0, false, true});
    r.get_int("min_spp", out.min_spp, between(0, 1 << 20));
    r.get_enum("normal_decode", out.normal_decode,
               {{"seed", SceneNormalDecode::Seed}, {"engine", SceneNormalDecode::Engine}, {"256", SceneNormalDecode::Div256}});
    r.get_float("exposure", out.exposure, between(-20, 20));
    r.get_bool("cryptomatte", out.cryptomatte);
    r.get_int("cryptomatte_levels", out.cryptomatte_levels, between(1, 16));
    if (const toml::node* n = r.take("light_groups"))
        if (auto list = node_string_list(*n, "render.light_groups", ctx))
            for (auto& [name, loc] : *list) out.light_groups.push_back({name, loc});
    r.finish();
}

void parse_frames(TableReader& r, SceneFrames& out) {
    ParseCtx& ctx = r.ctx();
    out.loc = r.loc();
    const bool has_range = r.has("range");
    const bool has_start_end = r.has("start") || r.has("end");
    if (has_range && has_start_end) {
        ctx.error(r.key_loc(r.has("start") ? "start" : "end"),
                  "frames.range and frames.start/end are both given; use one of them");
        r.mark_used("start");
        r.mark_used("end");
    }
    if (const toml::node* n = r.take("range")) {
        if (auto s = node_string(*n, "frames.range", ctx)) {
            int a = 0, b = 0;
            if (!parse_range_text(*s, a, b)) {
                ctx.error(ctx.loc(*n), "frames.range '" + *s + "' is not a frame range (expected \"A-B\" or \"N\", e.g. \"1-48\")");
            } else if (a > b) {
                ctx.error(ctx.loc(*n), "frames.range '" + *s + "': start " + std::to_string(a) + " is after end " +
                                           std::to_string(b));
            } else {
                out.start = a;
                out.end = b;
            }
        }
    } else if (has_start_end) {
        int start = out.start;
        const bool got_start = r.get_int("start", start, between(0, 99999999));
        int end = start;
        const bool got_end = r.get_int("end", end, between(0, 99999999));
        if ((got_start || !r.has("start")) && (got_end || !r.has("end"))) {
            if (end < start) {
                ctx.error(r.key_loc("end"), "frames.end " + std::to_string(end) + " is before frames.start " +
                                                std::to_string(start));
            } else {
                out.start = start;
                out.end = end;
            }
        }
    }
    r.get_double("fps", out.fps, {0.0, 1000.0, false, true});
    r.finish();
}

void parse_output(TableReader& r, const SceneFrames& frames, SceneOutput& out) {
    ParseCtx& ctx = r.ctx();
    out.loc = r.loc();
    const bool multi = frames.end > frames.start;
    const std::string frame_count = std::to_string(static_cast<long long>(frames.end) - frames.start + 1);
    auto check_pattern = [&](const std::string& key, const std::string& s, std::string_view ext) {
        const SourceLoc loc = ctx.loc(*r.table().get(key));
        if (s.empty()) {
            ctx.error(loc, "output." + key + " is empty (expected a path pattern such as \"out/frame.####" +
                               std::string(ext) + "\")");
            return false;
        }
        if (!check_output_pattern(s, loc, "output." + key, ctx)) return false;
        if (!ends_with_ci(s, ext)) {
            ctx.error(loc, "output." + key + " '" + s + "' must end in " + std::string(ext));
            return false;
        }
        if (multi && !has_frame_placeholder(s)) {
            ctx.error(loc, "output." + key + " '" + s + "' has no frame number (#### or %04d) but " + frame_count +
                               " frames are rendered");
            return false;
        }
        return true;
    };
    std::string path;
    bool path_ok = false;
    if (r.get_string("path", path) && check_pattern("path", path, ".exr")) {
        out.path = path;
        path_ok = true;
    }
    r.get_bool("preview", out.preview);
    r.get_enum("view", out.view, {{"standard", SceneView::Standard}, {"filmic", SceneView::Filmic}});
    std::string preview;
    if (r.get_string("preview_path", preview)) {
        if (check_pattern("preview_path", preview, ".png")) out.preview_path = preview;
    } else if (path_ok) {
        out.preview_path = std::filesystem::path(path).replace_extension(".png");
    }
    if (const toml::node* n = r.take("aovs")) {
        if (const auto* a = n->as_array()) {
            std::vector<SceneAov> aovs;
            for (size_t i = 0; i < a->size(); ++i) {
                auto s = node_string((*a)[i], "output.aovs[" + std::to_string(i) + "]", ctx);
                if (!s) continue;
                static const std::pair<const char*, SceneAov> names[] = {
                    {"albedo", SceneAov::Albedo}, {"normal", SceneAov::Normal}, {"depth", SceneAov::Depth}, {"id", SceneAov::Id},
                    {"motion", SceneAov::Motion}};
                bool found = false;
                for (const auto& [name, aov] : names) {
                    if (*s != name) continue;
                    found = true;
                    if (std::find(aovs.begin(), aovs.end(), aov) != aovs.end())
                        ctx.error(ctx.loc((*a)[i]), "output.aovs lists '" + *s + "' twice");
                    else
                        aovs.push_back(aov);
                }
                if (!found)
                    ctx.error(ctx.loc((*a)[i]), "unknown aov '" + *s + "' (expected albedo, normal, depth, id, motion)");
            }
            out.aovs = aovs;
        } else {
            ctx.error(ctx.loc(*n), "output.aovs: expected an array of strings, got " + type_phrase(*n));
        }
    }
    r.finish();
}

void parse_assets(TableReader& r, SceneAssets& out) {
    ParseCtx& ctx = r.ctx();
    out.loc = r.loc();
    auto list = [&](const char* key, std::vector<std::filesystem::path>& dst) {
        const toml::node* n = r.take(key);
        if (!n) return;
        auto items = node_string_list(*n, r.full(key), ctx);
        if (!items) return;
        std::vector<std::filesystem::path> paths;
        for (const auto& [s, loc] : *items)
            if (auto p = resolve_input_path(s, loc, r.full(key), ctx)) paths.push_back(*p);
        dst = paths;
    };
    out.base_from_file = r.table().get("base") != nullptr;
    list("base", out.base);
    list("pk3", out.pk3);
    list("dirs", out.dirs);
    r.finish();
}

void parse_ground(TableReader& r, SceneGround& out) {
    out.loc = r.loc();
    r.get_bool("enabled", out.enabled);
    r.get_float("height", out.height, between(-1e6, 1e6));
    r.get_float("size", out.size, {0.0, 1e6, false, true});
    r.get_vec3("color", out.color, between(0, 1));
    r.get_bool("shadow_catcher", out.shadow_catcher);
    r.finish();
}

}  // namespace md3r::scene_detail
