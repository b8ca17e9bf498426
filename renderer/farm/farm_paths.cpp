// renderer/farm/farm_paths.cpp — scene loading, and the one frame + output resolution of every command.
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

Expected<FarmScene> load_farm_scene(const fs::path& scene_file, const std::vector<std::string>& overrides) {
    std::error_code ec;
    const fs::path abs = fs::absolute(scene_file, ec);
    MD3R_TRY(std::string text, read_scene_file(abs));
    MD3R_TRY(SceneDesc desc, parse_scene(text, scene_file.filename().string(), abs.parent_path()));
    for (const std::string& o : overrides)
        if (auto r = apply_override(desc, o); !r) return fail(r.error());
    return FarmScene{std::move(desc), abs};
}

namespace {

fs::path expand_or_keep(const fs::path& pattern, int frame) {
    auto s = expand_frame_pattern(pattern.string(), frame);
    return s ? fs::path(*s) : pattern;
}

Expected<std::vector<int>> requested_frames(const SceneDesc& scene, const FrameRequest& r, std::vector<int>& dropped) {
    const int lo = scene.frames.start, hi = scene.frames.end;
    const std::string range = std::to_string(lo) + "-" + std::to_string(hi);
    if (!r.spec.empty()) {
        if (r.start || r.end) return fail(SourceLoc{"--frames"}, "give --frames or --frame-start/--frame-end, not both");
        MD3R_TRY(std::vector<int> all, parse_frame_spec(r.spec));
        std::vector<int> in = clamp_frames(all, lo, hi);
        for (int f : all)
            if (f < lo || f > hi) dropped.push_back(f);
        if (in.empty())
            return fail(SourceLoc{"--frames"}, "frames '" + r.spec + "' are all outside the scene range " + range);
        return in;
    }
    if (r.start || r.end) return frames_from_start_end(r.start.value_or(lo), r.end.value_or(hi), r.step, lo, hi);
    std::vector<int> all;
    for (int f = lo; f <= hi; ++f) all.push_back(f);
    return all;
}

bool ends_with_exr(const std::string& s) {
    if (s.size() < 4) return false;
    std::string ext = s.substr(s.size() - 4);
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".exr";
}

}  // namespace

fs::path FramePlan::exr(int frame) const { return expand_or_keep(exr_pattern, frame); }
fs::path FramePlan::preview(int frame) const { return expand_or_keep(preview_pattern, frame); }

Expected<FramePlan> plan_frames(const SceneDesc& scene, const FrameRequest& r) {
    FramePlan plan;
    MD3R_TRY(plan.frames, requested_frames(scene, r, plan.dropped));
    std::error_code ec;
    if (!r.out.empty()) {
        if (!ends_with_exr(r.out)) return fail(SourceLoc{"--out"}, "'" + r.out + "' must end in .exr");
        if (r.out.find('\0') != std::string::npos) return fail(SourceLoc{"--out"}, "the pattern holds a NUL byte");
        plan.exr_pattern = fs::absolute(r.out, ec);
        plan.preview_pattern = fs::path(plan.exr_pattern).replace_extension(".png");
    } else {
        auto in_scene = [&](const fs::path& p) { return p.is_absolute() ? p : scene.scene_dir / p; };
        plan.exr_pattern = in_scene(scene.output.path);
        plan.preview_pattern = in_scene(scene.output.preview_path);
    }
    if (plan.frames.size() > 1 && !pattern_has_frame(plan.exr_pattern.string()))
        return fail(SourceLoc{r.out.empty() ? "output.path" : "--out"},
                    "'" + (r.out.empty() ? scene.output.path.string() : r.out) + "' has no frame number (#### or %04d) but " +
                        std::to_string(plan.frames.size()) + " frames are requested");
    return plan;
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

Expected<std::vector<int>> requested_frames(const std::string& spec, const fs::path& pattern) {
    if (!spec.empty()) return parse_frame_spec(spec);
    std::vector<int> frames = frames_on_disk(pattern);
    if (frames.empty()) return fail(Error("no file matches '" + pattern.string() + "'"));
    return frames;
}

}  // namespace md3r
