// renderer/farm/farm_paths.cpp — scene loading and output-pattern resolution for farm commands.
#include "renderer/farm/farm_paths.h"

#include <fnmatch.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "loaders/scene/scene_parser.h"
#include "renderer/farm/frame_pattern.h"
#include "renderer/farm/frame_range.h"

namespace md3r {

namespace fs = std::filesystem;

Expected<FarmScene> load_farm_scene(const fs::path& scene_file) {
    std::error_code ec;
    const fs::path abs = fs::absolute(scene_file, ec);
    MD3R_TRY(std::string text, read_scene_file(abs));
    MD3R_TRY(SceneDesc desc, parse_scene(text, scene_file.filename().string(), abs.parent_path()));
    return FarmScene{std::move(desc), abs};
}

fs::path resolve_output_pattern(const FarmScene& scene, const std::string& out_override) {
    std::error_code ec;
    if (!out_override.empty()) return fs::absolute(out_override, ec);
    const fs::path p = scene.desc.output.path;
    return p.is_absolute() ? p : scene.path.parent_path() / p;
}

Expected<std::vector<int>> frames_for_scene(const FarmScene& scene, const std::string& spec) {
    const int lo = scene.desc.frames.start, hi = scene.desc.frames.end;
    if (spec.empty()) {
        std::vector<int> all;
        for (int f = lo; f <= hi; ++f) all.push_back(f);
        return all;
    }
    MD3R_TRY(std::vector<int> frames, parse_frame_spec(spec));
    auto in = clamp_frames(frames, lo, hi);
    if (in.empty())
        return fail(SourceLoc{"--frames"}, "frames '" + spec + "' are all outside the scene range " + std::to_string(lo) + "-" +
                                               std::to_string(hi));
    return in;
}

std::vector<int> frames_on_disk(const fs::path& pattern) {
    std::vector<int> out;
    const fs::path dir = pattern.has_parent_path() ? pattern.parent_path() : fs::path(".");
    const std::string name = pattern.filename().string();
    const std::string glob = frame_pattern_glob(name);
    std::error_code ec;
    for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
        const std::string fn = it->path().filename().string();
        if (fnmatch(glob.c_str(), fn.c_str(), FNM_PERIOD) != 0) continue;
        // Take the first integer where the first placeholder starts, and check it expands back.
        const size_t star = glob.find('*');
        if (star == std::string::npos) continue;
        size_t j = star;
        if (j < fn.size() && (fn[j] == '-' || fn[j] == ' ')) ++j;
        while (j < fn.size() && fn[j] == ' ') ++j;
        size_t k = j;
        while (k < fn.size() && std::isdigit(static_cast<unsigned char>(fn[k]))) ++k;
        if (k == j || k - j > 9) continue;
        int f = std::stoi(fn.substr(j, k - j));
        if (fn[star] == '-') f = -f;
        auto back = expand_frame_pattern(name, f);
        if (back && *back == fn && it->is_regular_file(ec)) out.push_back(f);
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace md3r
