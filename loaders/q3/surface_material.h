// loaders/q3/surface_material.h — what a skin value means for rendering: R_FindShader's lookup
// (script shader first, then an image with the extension fallback) reduced to the render classes
// of docs/md3-format.md §shaders.classes. Pure data; the renderer's material module turns it into BSDFs.
#pragma once

#include <string>
#include <string_view>

#include "loaders/base/error.h"
#include "loaders/q3/shader_script.h"

namespace md3r {

class Vfs;

struct SurfaceMaterial {
    enum class Kind {
        Opaque,       // lit (or unlit) textured, no alpha
        Cutout,       // alpha-tested (alpha_func), still writes depth
        Additive,     // emissive glow, no occlusion (first stage blends GL_ONE/GL_SRC_ALPHA onto GL_ONE)
        Translucent,  // alpha-blended base (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
        Hidden,       // the engine draws nothing (image missing, or no usable stage)
        DefaultGrey   // the engine's default shader: empty value, or no skin entry (caller)
    } kind = Kind::DefaultGrey;
    std::string image;        // resolved virtual path of the base texture (case as stored);
                              // "$whiteimage" for an untextured white stage; empty for DefaultGrey/Hidden
    std::string alpha_image;  // texture whose alpha drives the cutout (the alphaFunc stage's map)
    bool two_sided = false;   // cull none/twosided/disable
    bool back_sided = false;  // cull back: only back faces are drawn
    ShaderStage::AlphaFunc alpha_func = ShaderStage::AlphaFunc::None;
    bool additive_alpha = false;  // Additive with blendFunc GL_SRC_ALPHA GL_ONE: alpha scales the glow
    bool unlit = false;       // rgbGen identity/const/wave/other, or no rgbGen (identityLighting)
    bool animated = false;    // some kept stage is time-dependent
    bool environment_overlay = false;  // some kept stage after the base uses tcGen environment
    std::string shader_name;  // the script used, or the stripped skin value for implicit shaders
    const ShaderDef* shader = nullptr;  // the script, when one was used (owned by the library)
    int kept_stages = 0;      // script stages kept (stages from the first missing image on are dropped)
    std::string note;         // why, for `md3render info`
};

// Resolve one skin value. Script shaders (by the name without extension, case-insensitive) win
// over a same-named image; otherwise the image is looked up with Vfs::resolve_image. Missing
// image -> Hidden; empty value -> DefaultGrey. Case mismatches and extension fallbacks are
// reported as info on `where`. A texture name that no VFS can serve (normalize_vpath refuses it:
// ".." components, a drive letter, a NUL byte, longer than 255 characters), as the skin value or as
// a script stage's map, makes the surface DefaultGrey with a warning on `where`:
// "texture path refused (<path>: <reason>): the surface is drawn with the default grey texture".
SurfaceMaterial resolve_surface_material(std::string_view skin_value, const ShaderLibrary& shaders, const Vfs& vfs,
                                         Diagnostics& diags, const SourceLoc& where = {});

std::string_view kind_name(SurfaceMaterial::Kind k);

}  // namespace md3r
