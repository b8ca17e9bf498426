// loaders/q3/shader_script.h — scripts/*.shader: the subset of the Quake III shader language that
// player models use (docs/md3-format.md §shaders), parsed into plain records, and the library that
// finds a shader by name the way R_FindShader does.
//
// Load order: the engine concatenates the script texts in reverse listing order and the first
// definition of a name wins. ShaderLibrary keeps the FIRST definition added, and
// load_shader_library adds the files in reverse Vfs::list("scripts", ".shader") order (the VFS
// lists names sorted case-insensitively; the engine's listing order depends on the pak layout, so
// a name defined in two different files may resolve differently — the player data has no such
// duplicates, and every duplicate is reported as info).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "loaders/base/error.h"

namespace md3r {

class Vfs;

struct ShaderStage {
    std::string map;          // image path as written, "$whiteimage", "$lightmap", or "" (no map)
    bool clamp = false;       // clampMap
    enum class Blend { None, Add, Blend /*src_alpha,1-src_alpha*/, Filter, Modulate2x, Other } blend = Blend::None;
    std::string blend_src, blend_dst;  // canonical GL names ("GL_ONE"); empty when no blendFunc
    enum class AlphaFunc { None, GT0, LT128, GE128 } alpha_func = AlphaFunc::None;
    enum class RgbGen { Default, LightingDiffuse, Identity, Const, Wave, Other } rgb_gen = RgbGen::Default;
    bool tcgen_environment = false;
    bool animated = false;     // time-dependent: tcMod scroll/rotate/stretch/turb, rgbGen/alphaGen wave, animMap
    bool depth_write = true;   // false for blended stages unless depthWrite is given
    std::vector<std::string> tc_mods;  // raw "tcMod" lines ("scale 2 2"), in order
    std::vector<std::string> anim_maps;  // animMap frames (map holds the first)
    float anim_map_fps = 0.0f;
    int line = 0;
};

struct ShaderDef {
    std::string name;  // as written
    enum class Cull { Front /*default: draw front*/, TwoSided, Back } cull = Cull::Front;
    std::vector<ShaderStage> stages;
    SourceLoc where;   // file and line of the name
};

// Most definitions a library keeps (the engine's MAX_SHADERS): later ones are dropped with a warning,
// so a hostile script cannot grow the library without bound.
inline constexpr size_t kMaxShaderDefs = 16384;

class ShaderLibrary {
public:
    // Parse one script. A file whose top-level structure is not "name { balanced }" is ignored as a
    // whole with a warning, like ScanAndLoadShaderFiles. Names already defined keep their first
    // definition (info). Beyond kMaxShaderDefs definitions the rest is dropped (one warning per file).
    void add_script(std::string_view text, std::string_view file_name, Diagnostics& diags);
    // Case-insensitive lookup of a name without image extension ("models/players/sergei/body").
    const ShaderDef* find(std::string_view name_without_ext) const;
    size_t size() const { return defs_.size(); }
    // All definitions in the order they were added.
    const std::vector<std::unique_ptr<ShaderDef>>& all() const { return defs_; }

private:
    std::vector<std::unique_ptr<ShaderDef>> defs_;
    std::unordered_map<std::string, const ShaderDef*> by_name_;  // lowercased name
};

// Every scripts/*.shader in the VFS, added in reverse listing order (see the file comment).
ShaderLibrary load_shader_library(const Vfs& vfs, Diagnostics& diags);

}  // namespace md3r
