// loaders/q3/shader_script.cpp — the shader-script subset parser (ParseShader/ParseStage semantics
// for the keywords of docs/md3-format.md §shaders) and the first-definition-wins library.
#include "loaders/q3/shader_script.h"

#include <algorithm>
#include <cstdlib>

#include "loaders/q3/com_tokenizer.h"
#include "loaders/q3/file_limits.h"
#include "loaders/q3/text_util.h"
#include "loaders/vfs/vfs.h"

namespace md3r {
namespace {

constexpr size_t kMaxShaderStages = 8;  // MAX_SHADER_STAGES
constexpr size_t kMaxImageAnimations = 8;

using q3text::iequals;

struct Line {
    std::string keyword;
    std::vector<std::string> args;
    int line = 0;
};

class BodyParser {
public:
    BodyParser(ComTokenizer tok, std::string file, Diagnostics& diags) : tok_(std::move(tok)), file_(std::move(file)), diags_(diags) {}

    void parse(ShaderDef& def) {
        for (;;) {
            ComToken t = tok_.next(true);
            if (t.end) return;
            if (t.text == "}") return;  // cannot happen inside the limited section, kept for safety
            if (t.text == "{") {
                ShaderStage st;
                st.line = t.line;
                parse_stage(def, st);
                if (def.stages.size() < kMaxShaderStages) def.stages.push_back(std::move(st));
                else warn(t, "too many stages in shader '" + def.name + "' (max 8; the engine fails the shader)");
                continue;
            }
            std::vector<std::string> args = line_args();
            if (iequals(t.text, "cull")) {
                if (args.empty()) warn(t, "missing cull parms in shader '" + def.name + "'");
                else if (iequals(args[0], "none") || iequals(args[0], "twosided") || iequals(args[0], "disable"))
                    def.cull = ShaderDef::Cull::TwoSided;
                else if (iequals(args[0], "back") || iequals(args[0], "backside") || iequals(args[0], "backsided"))
                    def.cull = ShaderDef::Cull::Back;
                else
                    warn(t, "invalid cull parm '" + args[0] + "' in shader '" + def.name + "' (keeping the default)");
            } else if (!known_general(t.text)) {
                warn(t, "unknown general shader parameter '" + t.text + "' in shader '" + def.name + "'");
            }
        }
    }

private:
    static bool known_general(std::string_view k) {
        static const char* const kKnown[] = {"surfaceparm", "sort",          "nopicmip",   "nomipmaps",  "polygonoffset",
                                             "deformvertexes", "skyparms",   "fogparms",   "portal",     "entitymergable",
                                             "light",       "tesssize",      "clamptime",  "fogonly",    "nomipmap"};
        for (const char* kk : kKnown)
            if (iequals(k, kk)) return true;
        std::string l = q3text::to_lower(k);
        return l.rfind("q3map_", 0) == 0 || l.rfind("qer_", 0) == 0;
    }

    void warn(const ComToken& t, std::string msg) { diags_.warn(SourceLoc::at_line(file_, t.line, t.column), std::move(msg)); }

    // Arguments on the keyword's line (COM_ParseExt(text, qfalse) until it returns empty), never a brace.
    std::vector<std::string> line_args() {
        std::vector<std::string> args;
        for (;;) {
            ComToken p = tok_.peek(false);
            if (p.end || p.text.empty() || p.text == "}" || p.text == "{") break;
            args.push_back(tok_.next(false).text);
        }
        return args;
    }

    static std::string canon_gl(std::string_view s) { 
        std::string u(s);
        for (char& c : u) c = static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
        return u;
    }

    bool valid_src(const std::string& s) {
        static const char* const k[] = {"GL_ONE", "GL_ZERO", "GL_DST_COLOR", "GL_ONE_MINUS_DST_COLOR", "GL_SRC_ALPHA",
                                        "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA", "GL_ONE_MINUS_DST_ALPHA",
                                        "GL_SRC_ALPHA_SATURATE"};
        return std::any_of(std::begin(k), std::end(k), [&](const char* x) { return s == x; });
    }
    bool valid_dst(const std::string& s) {
        static const char* const k[] = {"GL_ONE", "GL_ZERO", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA",
                                        "GL_ONE_MINUS_DST_ALPHA", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR"};
        return std::any_of(std::begin(k), std::end(k), [&](const char* x) { return s == x; });
    }

    void parse_blend(const ComToken& t, const std::vector<std::string>& args, ShaderStage& st, const std::string& sh) {
        if (args.empty()) {
            warn(t, "missing parm for blendFunc in shader '" + sh + "'");
            return;
        }
        if (iequals(args[0], "add")) {
            st.blend_src = "GL_ONE";
            st.blend_dst = "GL_ONE";
        } else if (iequals(args[0], "filter")) {
            st.blend_src = "GL_DST_COLOR";
            st.blend_dst = "GL_ZERO";
        } else if (iequals(args[0], "blend")) {
            st.blend_src = "GL_SRC_ALPHA";
            st.blend_dst = "GL_ONE_MINUS_SRC_ALPHA";
        } else {
            st.blend_src = canon_gl(args[0]);
            if (!valid_src(st.blend_src)) {
                warn(t, "unknown blend mode '" + args[0] + "' in shader '" + sh + "', substituting GL_ONE");
                st.blend_src = "GL_ONE";
            }
            st.blend_dst = args.size() > 1 ? canon_gl(args[1]) : std::string();
            if (!valid_dst(st.blend_dst)) {
                warn(t, "unknown blend mode '" + (args.size() > 1 ? args[1] : std::string()) + "' in shader '" + sh +
                            "', substituting GL_ONE");
                st.blend_dst = "GL_ONE";
            }
        }
        const std::string &s = st.blend_src, &d = st.blend_dst;
        using B = ShaderStage::Blend;
        if (s == "GL_ONE" && d == "GL_ONE") st.blend = B::Add;
        else if (s == "GL_SRC_ALPHA" && d == "GL_ONE_MINUS_SRC_ALPHA") st.blend = B::Blend;
        else if ((s == "GL_DST_COLOR" && d == "GL_ZERO") || (s == "GL_ZERO" && d == "GL_SRC_COLOR")) st.blend = B::Filter;
        else if (s == "GL_DST_COLOR" && d == "GL_SRC_COLOR") st.blend = B::Modulate2x;
        else if (s == "GL_ONE" && d == "GL_ZERO") st.blend = B::None;
        else st.blend = B::Other;
    }

    void parse_stage(const ShaderDef& def, ShaderStage& st) {
        bool depth_explicit = false;
        bool blended = false;
        for (;;) {
            ComToken t = tok_.next(true);
            if (t.end) {
                warn(t, "no matching '}' for a stage in shader '" + def.name + "'");
                break;
            }
            if (t.text == "}") break;
            if (t.text == "{") {
                warn(t, "unexpected '{' inside a stage of shader '" + def.name + "'");
                skip_braced();
                continue;
            }
            std::vector<std::string> a = line_args();
            const std::string& k = t.text;
            if (iequals(k, "map") || iequals(k, "clampMap")) {
                if (a.empty()) warn(t, "missing parameter for '" + k + "' in shader '" + def.name + "'");
                else st.map = a[0];
                st.clamp = iequals(k, "clampMap");
            } else if (iequals(k, "animMap")) {
                if (a.size() < 2) {
                    warn(t, "missing parameters for animMap in shader '" + def.name + "'");
                } else {
                    st.anim_map_fps = static_cast<float>(std::strtod(a[0].c_str(), nullptr));
                    for (size_t i = 1; i < a.size() && st.anim_maps.size() < kMaxImageAnimations; ++i) st.anim_maps.push_back(a[i]);
                    st.map = st.anim_maps.front();
                    st.animated = true;
                }
            } else if (iequals(k, "videoMap")) {
                st.animated = true;
            } else if (iequals(k, "alphaFunc")) {
                using AF = ShaderStage::AlphaFunc;
                if (a.empty()) warn(t, "missing parameter for alphaFunc in shader '" + def.name + "'");
                else if (iequals(a[0], "GT0")) st.alpha_func = AF::GT0;
                else if (iequals(a[0], "LT128")) st.alpha_func = AF::LT128;
                else if (iequals(a[0], "GE128")) st.alpha_func = AF::GE128;
                else warn(t, "invalid alphaFunc name '" + a[0] + "' in shader '" + def.name + "'");
            } else if (iequals(k, "blendFunc")) {
                parse_blend(t, a, st, def.name);
                blended = true;
            } else if (iequals(k, "rgbGen")) {
                using RG = ShaderStage::RgbGen;
                if (a.empty()) warn(t, "missing parameters for rgbGen in shader '" + def.name + "'");
                else if (iequals(a[0], "lightingDiffuse")) st.rgb_gen = RG::LightingDiffuse;
                else if (iequals(a[0], "identity") || iequals(a[0], "identityLighting")) st.rgb_gen = RG::Identity;
                else if (iequals(a[0], "const")) st.rgb_gen = RG::Const;
                else if (iequals(a[0], "wave")) {
                    st.rgb_gen = RG::Wave;
                    st.animated = true;
                } else st.rgb_gen = RG::Other;
            } else if (iequals(k, "alphaGen")) {
                if (!a.empty() && iequals(a[0], "wave")) st.animated = true;
            } else if (iequals(k, "tcGen") || iequals(k, "texgen")) {
                if (!a.empty() && iequals(a[0], "environment")) st.tcgen_environment = true;
            } else if (iequals(k, "tcMod")) {
                std::string joined;
                for (const auto& x : a) joined += (joined.empty() ? "" : " ") + x;
                st.tc_mods.push_back(joined);
                if (!a.empty() && (iequals(a[0], "scroll") || iequals(a[0], "rotate") || iequals(a[0], "stretch") ||
                                   iequals(a[0], "turb") || iequals(a[0], "entityTranslate")))
                    st.animated = true;
            } else if (iequals(k, "depthWrite")) {
                depth_explicit = true;
            } else if (iequals(k, "depthFunc") || iequals(k, "detail")) {
                // no effect on the subset
            } else {
                warn(t, "unknown stage parameter '" + k + "' in shader '" + def.name + "' (the engine fails the shader)");
            }
        }
        // Blended stages do not write depth unless depthWrite is given; GL_ONE GL_ZERO is no blend.
        st.depth_write = !blended || depth_explicit || st.blend == ShaderStage::Blend::None;
        if (st.blend == ShaderStage::Blend::None) {
            st.blend_src.clear();
            st.blend_dst.clear();
        }
    }

    void skip_braced() {
        int depth = 1;
        while (depth > 0) {
            ComToken t = tok_.next(true);
            if (t.end) return;
            if (t.text == "{") ++depth;
            else if (t.text == "}") --depth;
        }
    }

    ComTokenizer tok_;
    std::string file_;
    Diagnostics& diags_;
};

}  // namespace

void ShaderLibrary::add_script(std::string_view text, std::string_view file_name, Diagnostics& diags) {
    const std::string file(file_name);
    ComTokenizer top(text);
    struct Pending {
        std::string name;
        SourceLoc where;
        ComTokenizer body;
    };
    std::vector<Pending> pending;
    // Pass 1: the structural check of ScanAndLoadShaderFiles ("name {" + balanced section).
    for (;;) {
        ComToken name = top.next(true);
        if (name.text.empty()) break;
        ComToken brace = top.next(true);
        if (brace.text != "{") {
            std::string msg = "ignoring shader file: shader \"" + name.text + "\" on line " + std::to_string(name.line) +
                              " missing opening brace";
            if (!brace.text.empty()) msg += " (found \"" + brace.text + "\" on line " + std::to_string(brace.line) + ")";
            diags.warn(SourceLoc::at_line(file, name.line, name.column), msg);
            return;
        }
        ComTokenizer body_start = top;
        int depth = 1;
        while (depth > 0) {
            ComToken t = top.next(true);
            if (t.end) break;
            if (t.text == "{") ++depth;
            else if (t.text == "}") --depth;
        }
        if (depth != 0) {
            diags.warn(SourceLoc::at_line(file, name.line, name.column),
                       "ignoring shader file: shader \"" + name.text + "\" on line " + std::to_string(name.line) +
                           " missing closing brace");
            return;
        }
        pending.push_back({name.text, SourceLoc::at_line(file, name.line, name.column), body_start.limited(top.pos() - 1)});
    }
    // Pass 2: parse each shader body.
    for (size_t i = 0; i < pending.size(); ++i) {
        Pending& p = pending[i];
        if (defs_.size() >= kMaxShaderDefs) {
            diags.warn(p.where, "shader library is full (" + std::to_string(kMaxShaderDefs) + " definitions): '" + p.name +
                                    "' and " + std::to_string(pending.size() - i - 1) + " later definitions ignored");
            break;
        }
        auto def = std::make_unique<ShaderDef>();
        def->name = p.name;
        def->where = p.where;
        BodyParser(p.body, file, diags).parse(*def);
        std::string key = q3text::to_lower(def->name);
        auto it = by_name_.find(key);
        if (it != by_name_.end()) {
            diags.info(def->where, "shader '" + def->name + "' is already defined at " + it->second->where.str() +
                                       "; the first definition wins");
            continue;
        }
        by_name_.emplace(key, def.get());
        defs_.push_back(std::move(def));
    }
}

const ShaderDef* ShaderLibrary::find(std::string_view name_without_ext) const {
    auto it = by_name_.find(q3text::to_lower(name_without_ext));
    return it == by_name_.end() ? nullptr : it->second;
}

ShaderLibrary load_shader_library(const Vfs& vfs, Diagnostics& diags) {
    ShaderLibrary lib;
    std::vector<std::string> files = vfs.list("scripts", ".shader");
    for (auto it = files.rbegin(); it != files.rend(); ++it) {
        std::string path = *it;
        if (path.find('/') == std::string::npos) path = "scripts/" + path;  // list() may return bare names
        auto text = vfs.read_text(path, kMaxShaderScriptFileBytes);
        if (!text) {
            diags.warn(SourceLoc::at_line(path, 0), "cannot read shader script: " + text.error().str());
            continue;
        }
        lib.add_script(*text, path, diags);
    }
    return lib;
}

}  // namespace md3r
