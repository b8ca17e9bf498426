// loaders/q3/surface_material.cpp — skin value -> render class, following R_FindShader, ParseStage
// (a missing stage image drops that stage and all later ones) and docs/md3-format.md §shaders.classes.
// Texture names the VFS refuses outright (.., drive letters, NUL, overlong) are not "missing": the
// surface gets the default grey texture and a warning naming the path.
#include "loaders/q3/surface_material.h"

#include <optional>

#include "loaders/q3/text_util.h"
#include "loaders/vfs/vfs.h"

namespace md3r {
namespace {

using q3text::iequals;
using Kind = SurfaceMaterial::Kind;

constexpr size_t kMaxQPath = 63;

bool is_special_map(std::string_view m) { return iequals(m, "$whiteimage") || iequals(m, "$lightmap"); }

std::string clean(std::string_view p) {
    std::string s(p);
    for (char& c : s)
        if (c == '\\') c = '/';
    size_t i = s.find_first_not_of('/');
    return i == std::string::npos ? std::string() : s.substr(i);
}

// A texture name the VFS can never serve (".." components, drive letters, NUL bytes, overlong):
// the error naming it, or nullopt for a well-formed name. A leading '/' is fine (the engine drops it,
// so "/etc/passwd" is the virtual path "etc/passwd" inside the mounts).
std::optional<Error> refused_texture_path(std::string_view requested_raw) {
    auto norm = normalize_vpath(requested_raw);
    if (norm.ok()) return std::nullopt;
    return norm.error();
}

std::string default_grey_warning(const Error& refused) {
    return "texture path refused (" + refused.str() + "): the surface is drawn with the default grey texture";
}

std::optional<std::string> resolve_checked(std::string_view requested_raw, const Vfs& vfs, Diagnostics& diags,
                                           const SourceLoc& where) {
    std::string requested = clean(requested_raw);
    auto r = vfs.resolve_image(requested);
    if (!r) return std::nullopt;
    if (*r != requested) {
        std::string_view rs = q3text::strip_extension(*r), qs = q3text::strip_extension(requested);
        if (iequals(*r, requested)) {
            diags.info(where, "case mismatch: '" + requested + "' is stored as '" + *r +
                                  "' (would fail on a case-sensitive file system)");
        } else {
            diags.info(where, "'" + requested + "' not present, using '" + *r + "' instead");
            if (rs != qs && iequals(rs, qs))
                diags.info(where, "case mismatch: '" + std::string(qs) + "' is stored as '" + std::string(rs) + "'");
        }
    }
    return r;
}

bool is_additive(const ShaderStage& s) {
    return s.blend == ShaderStage::Blend::Add ||
           (s.blend == ShaderStage::Blend::Other && s.blend_dst == "GL_ONE" &&
            (s.blend_src == "GL_SRC_ALPHA" || s.blend_src == "GL_ONE"));
}

}  // namespace

std::string_view kind_name(Kind k) {
    switch (k) {
        case Kind::Opaque: return "opaque";
        case Kind::Cutout: return "cutout";
        case Kind::Additive: return "additive";
        case Kind::Translucent: return "translucent";
        case Kind::Hidden: return "hidden";
        case Kind::DefaultGrey: return "default-grey";
    }
    return "?";
}

SurfaceMaterial resolve_surface_material(std::string_view skin_value, const ShaderLibrary& shaders, const Vfs& vfs,
                                         Diagnostics& diags, const SourceLoc& where) {
    SurfaceMaterial m;
    if (skin_value.empty()) {
        m.kind = Kind::DefaultGrey;
        m.note = "empty shader name: the engine's default shader (grey)";
        return m;
    }
    std::string stripped(q3text::strip_extension(skin_value));
    if (stripped.size() > kMaxQPath) stripped.resize(kMaxQPath);
    m.shader_name = stripped;
    const ShaderDef* def = shaders.find(stripped);

    if (!def) {
        if (auto refused = refused_texture_path(skin_value)) {
            m.kind = Kind::DefaultGrey;
            m.note = "default grey: " + default_grey_warning(*refused);
            diags.warn(where, default_grey_warning(*refused));
            return m;
        }
        auto img = resolve_checked(skin_value, vfs, diags, where);
        if (!img) {
            m.kind = Kind::Hidden;
            m.note = "hidden: no script '" + stripped + "' and no image '" + std::string(skin_value) + "'";
            diags.info(where, std::string(skin_value) + " hidden (shader '" + stripped + "' not found)");
            return m;
        }
        m.kind = Kind::Opaque;
        m.image = *img;
        m.note = "image without script: opaque, lit, back faces culled, texture alpha ignored";
        return m;
    }

    m.shader = def;
    m.shader_name = def->name;
    m.two_sided = def->cull == ShaderDef::Cull::TwoSided;
    m.back_sided = def->cull == ShaderDef::Cull::Back;

    // Kept stages: a stage without any map is inactive; a stage whose image is missing ends the list.
    std::vector<const ShaderStage*> kept;
    std::vector<std::string> images;
    std::string dropped;
    for (size_t i = 0; i < def->stages.size(); ++i) {
        const ShaderStage& st = def->stages[i];
        if (st.map.empty()) continue;
        std::string img = st.map;
        if (!is_special_map(st.map)) {
            // A hostile name in a script makes the whole surface the visible default, not a silent hole.
            if (auto refused = refused_texture_path(st.map)) {
                SurfaceMaterial grey;
                grey.kind = Kind::DefaultGrey;
                grey.shader_name = def->name;
                const std::string msg = "shader '" + def->name + "' stage " + std::to_string(i + 1) + ": " +
                                        default_grey_warning(*refused);
                grey.note = "default grey: " + msg;
                diags.warn(where, msg);
                return grey;
            }
            auto r = resolve_checked(st.map, vfs, diags, where);
            if (!r) {
                dropped = "stage " + std::to_string(i + 1) + " image '" + st.map + "' missing: it and later stages dropped";
                break;
            }
            img = *r;
        }
        kept.push_back(&st);
        images.push_back(img);
    }
    m.kept_stages = static_cast<int>(kept.size());
    if (kept.empty()) {
        m.kind = Kind::Hidden;
        m.note = "script '" + def->name + "' has no usable stage" + (dropped.empty() ? "" : " (" + dropped + ")");
        diags.info(where, std::string(skin_value) + " hidden (" + m.note + ")");
        return m;
    }

    const ShaderStage& first = *kept.front();
    size_t base = kept.size();
    for (size_t i = 0; i < kept.size(); ++i)
        if (!is_special_map(kept[i]->map)) {
            base = i;
            break;
        }
    m.image = base < kept.size() ? images[base] : images.front();

    const ShaderStage* alpha_stage = nullptr;
    for (size_t i = 0; i < kept.size() && !alpha_stage; ++i)
        if (kept[i]->alpha_func != ShaderStage::AlphaFunc::None) {
            alpha_stage = kept[i];
            m.alpha_image = images[i];
        }
    if (alpha_stage) m.alpha_func = alpha_stage->alpha_func;

    for (size_t i = 0; i < kept.size(); ++i) {
        m.animated = m.animated || kept[i]->animated;
        if (i > 0 && kept[i]->tcgen_environment) m.environment_overlay = true;
    }

    using B = ShaderStage::Blend;
    if (is_additive(first)) {
        m.kind = Kind::Additive;
        m.additive_alpha = first.blend == ShaderStage::Blend::Other && first.blend_src == "GL_SRC_ALPHA";
    }
    else if (first.blend == B::Blend) m.kind = Kind::Translucent;
    else m.kind = alpha_stage ? Kind::Cutout : Kind::Opaque;
    m.unlit = first.rgb_gen != ShaderStage::RgbGen::LightingDiffuse;

    m.note = "script '" + def->name + "' (" + std::to_string(kept.size()) + " of " + std::to_string(def->stages.size()) +
             " stages): " + std::string(kind_name(m.kind));
    if (m.two_sided) m.note += ", two-sided";
    if (m.back_sided) m.note += ", back faces only";
    if (m.unlit) m.note += ", unlit";
    if (first.blend == B::Filter || first.blend == B::Modulate2x || (first.blend == B::Other && !is_additive(first)))
        m.note += ", first stage blends onto the background (" + first.blend_src + " " + first.blend_dst +
                  ") - treated as opaque";
    if (first.tcgen_environment) m.note += ", base uses tcGen environment";
    if (m.environment_overlay) m.note += ", environment overlay";
    if (m.animated) m.note += ", time-animated";
    if (base == kept.size()) m.note += ", untextured (" + first.map + ")";
    if (!dropped.empty()) m.note += "; " + dropped;
    return m;
}

}  // namespace md3r
