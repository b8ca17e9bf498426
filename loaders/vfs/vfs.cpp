// loaders/vfs/vfs.cpp — the Vfs facade: mount list in priority order, lookup, listing, describe.
//
// Priority: mounts_ is kept lowest-first; every lookup walks it from the back, so the most
// recently mounted source wins. Threading: reads are not synchronised (libzip handles are shared),
// so a Vfs must be used from one thread at a time; loading is single-threaded by design.
#include "loaders/vfs/vfs.h"

#include <algorithm>
#include <map>
#include <system_error>

#include "loaders/vfs/source.h"
#include "loaders/vfs/vpath.h"

namespace fs = std::filesystem;

namespace md3r {

using vfs_detail::Entry;
using vfs_detail::Source;

struct Vfs::Impl {
    VfsLimits limits;
    std::vector<std::unique_ptr<Source>> mounts;  // lowest priority first

    struct Hit {
        const Source* source = nullptr;
        const Entry* entry = nullptr;
    };
    Hit find_key(const std::string& key) const {
        for (auto it = mounts.rbegin(); it != mounts.rend(); ++it)
            if (const Entry* e = (*it)->find(key)) return {it->get(), e};
        return {};
    }
    Hit find(std::string_view vpath) const {
        auto norm = normalize_vpath(vpath, limits);
        if (!norm.ok()) return {};
        return find_key(vfs_detail::lower(*norm));
    }
    // "" (or only separators) is the root; otherwise the lowercased normalised folder + "/".
    std::optional<std::string> dir_prefix(std::string_view dir) const {
        if (dir.find_first_not_of("/\\") == std::string_view::npos) return std::string{};
        auto norm = normalize_vpath(dir, limits);
        if (!norm.ok()) return std::nullopt;
        return vfs_detail::lower(*norm) + "/";
    }
    Expected<void> add(Expected<std::unique_ptr<Source>> src) {
        if (!src.ok()) return fail(std::move(src.error()));
        mounts.push_back(std::move(src.value()));
        return {};
    }
};

// Range of keys in `m` that start with `prefix` and have no further '/', i.e. direct children.
template <class Map, class Fn>
static void for_children(const Map& m, const std::string& prefix, Fn&& fn) {
    for (auto it = m.lower_bound(prefix); it != m.end(); ++it) {
        const std::string& k = it->first;
        if (k.compare(0, prefix.size(), prefix) != 0) break;
        if (k.size() == prefix.size() || k.find('/', prefix.size()) != std::string::npos) continue;
        fn(k, it->second);
    }
}

Vfs::Vfs() : Vfs(VfsLimits{}) {}
Vfs::Vfs(VfsLimits limits) : impl_(std::make_unique<Impl>()) { impl_->limits = limits; }
Vfs::~Vfs() = default;
Vfs::Vfs(Vfs&&) noexcept = default;
Vfs& Vfs::operator=(Vfs&&) noexcept = default;

Expected<void> Vfs::mount_dir(const fs::path& dir) { return impl_->add(vfs_detail::open_dir_source(dir, impl_->limits)); }

Expected<void> Vfs::mount_pk3(const fs::path& file) {
    return impl_->add(vfs_detail::open_zip_file_source(file, impl_->limits));
}

Expected<void> Vfs::mount_pk3_memory(std::vector<std::byte> data, std::string name) {
    return impl_->add(vfs_detail::open_zip_memory_source(std::move(data), std::move(name), impl_->limits));
}

Expected<void> Vfs::mount_base(const fs::path& dir) {
    const std::string shown = dir.string();
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return fail(SourceLoc{shown}, "not a folder (or does not exist)");
    std::vector<fs::path> paks;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        if (!it->is_regular_file(ec)) continue;
        if (vfs_detail::iends_with(it->path().filename().string(), ".pk3")) paks.push_back(it->path());
    }
    if (ec) return fail(SourceLoc{shown}, "cannot list folder: " + ec.message());
    // The engine (ioq3 paksort/FS_PathCmp) compares pak names with a-z folded to upper case and
    // '\\' and ':' as '/'; later names win. Ties (names equal under that fold) fall back to bytes.
    auto fold = [](const fs::path& p) {
        std::string s = p.filename().string();
        for (char& c : s) {
            if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
            if (c == '\\' || c == ':') c = '/';
        }
        return s;
    };
    std::sort(paks.begin(), paks.end(), [&](const fs::path& a, const fs::path& b) {
        std::string fa = fold(a), fb = fold(b);  // std::string compares bytes as unsigned, like strcmp
        return fa != fb ? fa < fb : a.filename().string() < b.filename().string();
    });
    // All or nothing: a failing pak leaves the mount list as it was.
    std::vector<std::unique_ptr<Source>> staged;
    for (const fs::path& p : paks) {
        auto src = vfs_detail::open_zip_file_source(p, impl_->limits);
        if (!src.ok()) return fail(std::move(src.error()));
        staged.push_back(std::move(src.value()));
    }
    auto loose = vfs_detail::open_dir_source(dir, impl_->limits);
    if (!loose.ok()) return fail(std::move(loose.error()));
    staged.push_back(std::move(loose.value()));
    for (auto& s : staged) impl_->mounts.push_back(std::move(s));
    return {};
}

bool Vfs::exists(std::string_view vpath) const { return impl_->find(vpath).entry != nullptr; }

Expected<std::vector<std::byte>> Vfs::read(std::string_view vpath, uint64_t max_bytes) const {
    MD3R_TRY(std::string norm, normalize_vpath(vpath, impl_->limits));
    const std::string key = vfs_detail::lower(norm);
    Impl::Hit hit = impl_->find_key(key);
    if (!hit.entry) {
        const SourceLoc where{vfs_detail::display(vpath)};
        for (auto it = impl_->mounts.rbegin(); it != impl_->mounts.rend(); ++it) {
            auto r = (*it)->refused().find(key);
            if (r != (*it)->refused().end()) return fail(where, "refused by " + (*it)->name() + ": " + r->second);
        }
        return fail(where, "file not found in " + std::to_string(impl_->mounts.size()) + " mounted source(s)");
    }
    VfsLimits limits = impl_->limits;
    limits.max_entry_bytes = std::min(limits.max_entry_bytes, max_bytes);
    return hit.source->read(*hit.entry, limits);
}

Expected<std::string> Vfs::read_text(std::string_view vpath, uint64_t max_bytes) const {
    MD3R_TRY(std::vector<std::byte> bytes, read(vpath, max_bytes));
    return std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

std::optional<std::string> Vfs::resolve_image(std::string_view vpath) const {
    auto norm = normalize_vpath(vpath, impl_->limits);
    if (!norm.ok()) return std::nullopt;
    const std::string& name = *norm;
    std::vector<std::string> candidates{name};
    size_t slash = name.rfind('/');
    size_t dot = name.rfind('.');
    std::string stem = (dot != std::string::npos && (slash == std::string::npos || dot > slash)) ? name.substr(0, dot)
                                                                                                  : name;
    for (const char* ext : {".tga", ".jpg", ".jpeg", ".png"}) candidates.push_back(stem + ext);
    for (const std::string& c : candidates) {
        if (c.size() > impl_->limits.max_path_length) continue;
        if (Impl::Hit hit = impl_->find_key(vfs_detail::lower(c)); hit.entry) return hit.entry->stored;
    }
    return std::nullopt;
}

std::vector<std::string> Vfs::list(std::string_view dir, std::string_view ext) const {
    auto prefix = impl_->dir_prefix(dir);
    if (!prefix) return {};
    std::map<std::string, std::string> found;  // lowercase key -> stored name of the winning source
    for (auto it = impl_->mounts.rbegin(); it != impl_->mounts.rend(); ++it)
        for_children((*it)->files(), *prefix, [&](const std::string& k, const Entry& e) {
            if (vfs_detail::iends_with(k, ext)) found.emplace(k, e.stored);
        });
    std::vector<std::string> out;
    out.reserve(found.size());
    for (auto& [k, v] : found) out.push_back(v);
    return out;
}

std::vector<std::string> Vfs::list_dirs(std::string_view dir) const {
    auto prefix = impl_->dir_prefix(dir);
    if (!prefix) return {};
    std::map<std::string, std::string> found;
    for (auto it = impl_->mounts.rbegin(); it != impl_->mounts.rend(); ++it)
        for_children((*it)->dirs(), *prefix, [&](const std::string& k, const std::string& stored) {
            found.emplace(k, stored);
        });
    std::vector<std::string> out;
    out.reserve(found.size());
    for (auto& [k, v] : found) out.push_back(v);
    return out;
}

std::string Vfs::describe(std::string_view vpath) const {
    Impl::Hit hit = impl_->find(vpath);
    return hit.entry ? hit.source->describe(*hit.entry) : std::string{};
}

size_t Vfs::mount_count() const { return impl_->mounts.size(); }

}  // namespace md3r
