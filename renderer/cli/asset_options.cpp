// renderer/cli/asset_options.cpp — mounting the asset search path for CLI commands.
#include "renderer/cli/asset_options.h"

#include <cstdlib>

namespace md3r::cli {

std::string default_base_dir() {
    if (const char* env = std::getenv("MD3R_BASE"); env && *env) return env;
    return "/usr/share/games/openarena/baseoa";
}

void add_asset_options(CLI::App& app, AssetOptions& o) {
    // One value per occurrence (repeat the option for more), so `--pk3 x.pk3 sergei` keeps the
    // positional player instead of reading it as a second archive.
    app.add_option("--base", o.bases, "Q3/OpenArena game folder (all .pk3s + loose files); default " +
                                          default_base_dir() + " (or $MD3R_BASE); repeatable")
        ->allow_extra_args(false);
    app.add_option("--pk3", o.pk3s, "extra .pk3 archive, above the base folders; repeatable")->allow_extra_args(false);
    app.add_option("--dir", o.dirs, "extra loose folder, highest priority; repeatable")->allow_extra_args(false);
}

Expected<Vfs> mount_assets(const AssetOptions& o) {
    Vfs vfs;
    std::vector<std::string> bases = o.bases;
    if (bases.empty()) bases.push_back(default_base_dir());
    for (const auto& b : bases)
        if (auto r = vfs.mount_base(b); !r) return fail(r.error());
    for (const auto& p : o.pk3s)
        if (auto r = vfs.mount_pk3(p); !r) return fail(r.error());
    for (const auto& d : o.dirs)
        if (auto r = vfs.mount_dir(d); !r) return fail(r.error());
    return vfs;
}

void apply_asset_options(const AssetOptions& o, SceneAssets& a) {
    auto absolute = [](const std::string& p) {
        std::error_code ec;
        return std::filesystem::absolute(p, ec);
    };
    if (!o.bases.empty()) {
        a.base.clear();
        for (const auto& b : o.bases) a.base.push_back(absolute(b));
    } else if (!a.base_from_file) {
        a.base = {default_base_dir()};
    }
    for (const auto& p : o.pk3s) a.pk3.push_back(absolute(p));
    for (const auto& d : o.dirs) a.dirs.push_back(absolute(d));
}

}  // namespace md3r::cli
