// renderer/cli/asset_options.cpp — mounting the asset search path for CLI commands.
#include "renderer/cli/asset_options.h"

#include <cstdlib>

namespace md3r::cli {

std::string default_base_dir() {
    if (const char* env = std::getenv("MD3R_BASE"); env && *env) return env;
    return "/usr/share/games/openarena/baseoa";
}

void add_asset_options(CLI::App& app, AssetOptions& o) {
    app.add_option("--base", o.bases, "Q3/OpenArena game folder(s) (all .pk3s + loose files); default " +
                                          default_base_dir() + " (or $MD3R_BASE)");
    app.add_option("--pk3", o.pk3s, "extra .pk3 archive(s), above the base folders");
    app.add_option("--dir", o.dirs, "extra loose folder(s), highest priority");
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

}  // namespace md3r::cli
