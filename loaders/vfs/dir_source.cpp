// loaders/vfs/dir_source.cpp — folder mounts: a case-insensitive index of the tree built at mount
// time, and reads that never leave the mounted folder.
//
// Rules: only regular files are indexed (FIFOs, sockets and devices are skipped so a read can never
// block); folder symlinks are not descended into; a file symlink is indexed only when its canonical
// target lies inside the canonical mount root, otherwise it is recorded as refused. Every read
// re-checks the canonical path, so a link swapped after mounting is still refused. Names that
// would not survive normalisation unchanged (backslashes, over-long, ...) are skipped. When two
// names differ only in case the bytewise smaller one is kept, so the result does not depend on
// directory iteration order.
#include <fstream>
#include <system_error>

#include "loaders/vfs/source.h"
#include "loaders/vfs/vpath.h"

namespace fs = std::filesystem;

namespace md3r::vfs_detail {

namespace {

class DirSource final : public Source {
public:
    DirSource(fs::path root, std::string name) : Source(std::move(name)), root_(std::move(root)) {}

    Expected<void> build(const VfsLimits& limits) {
        std::error_code ec;
        fs::recursive_directory_iterator it(root_, fs::directory_options::skip_permission_denied, ec), end;
        if (ec) return fail(SourceLoc{name()}, "cannot list folder: " + ec.message());
        for (; it != end; it.increment(ec)) {
            if (ec) return fail(SourceLoc{name()}, "cannot list folder: " + ec.message());
            if (entry_count() >= limits.max_mount_entries)
                return fail(SourceLoc{name()}, "folder has more than " + std::to_string(limits.max_mount_entries) +
                                                   " entries; refusing to index it");
            const fs::directory_entry& de = *it;
            std::string rel = de.path().lexically_relative(root_).generic_string();
            if (rel.find('\\') != std::string::npos) {
                if (de.is_directory(ec)) it.disable_recursion_pending();
                continue;
            }
            auto norm = normalize_vpath(rel, limits);
            if (!norm.ok() || *norm != rel) {
                if (de.is_directory(ec)) it.disable_recursion_pending();
                continue;
            }
            if (de.is_symlink(ec)) {
                it.disable_recursion_pending();
                fs::path target = fs::canonical(de.path(), ec);
                if (ec) continue;  // dangling link
                if (!within(canon_root_, target)) {
                    add_refused(rel, "symlink resolves outside the mounted folder " + canon_root_.string());
                    continue;
                }
                if (fs::is_regular_file(target, ec)) add_checked(rel);
                continue;
            }
            if (de.is_directory(ec)) {
                add_dir(rel);
            } else if (de.is_regular_file(ec)) {
                add_checked(rel);
            }
        }
        return {};
    }

    void set_canon_root(fs::path p) { canon_root_ = std::move(p); }

    Expected<std::vector<std::byte>> read(const Entry& e, const VfsLimits& limits) const override {
        fs::path real = root_ / e.stored;
        const std::string shown = real.string();
        std::error_code ec;
        fs::path canon = fs::weakly_canonical(real, ec);
        if (ec) return fail(SourceLoc{shown}, "cannot resolve path: " + ec.message());
        if (!within(canon_root_, canon))
            return fail(SourceLoc{shown}, "resolves outside the mounted folder " + canon_root_.string());
        if (!fs::is_regular_file(canon, ec)) return fail(SourceLoc{shown}, "not a regular file (any more)");
        uint64_t size = fs::file_size(canon, ec);
        if (ec) return fail(SourceLoc{shown}, "cannot stat: " + ec.message());
        if (size > limits.max_entry_bytes)
            return fail(SourceLoc{shown}, std::to_string(size) + " bytes exceeds the " +
                                              std::to_string(limits.max_entry_bytes) + "-byte limit");
        std::ifstream f(canon, std::ios::binary);
        if (!f) return fail(SourceLoc{shown}, "cannot open for reading");
        std::vector<std::byte> data(static_cast<size_t>(size));
        f.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(size));
        if (static_cast<uint64_t>(f.gcount()) != size)
            return fail(SourceLoc{shown}, "read " + std::to_string(f.gcount()) + " bytes, expected " +
                                              std::to_string(size) + " (file shrank while reading?)");
        if (f.peek() != std::char_traits<char>::eof())
            return fail(SourceLoc{shown}, "file grew while reading");
        return data;
    }

    std::string describe(const Entry& e) const override { return (root_ / e.stored).string(); }

private:
    void add_checked(const std::string& rel) {
        if (const Entry* old = find(lower(rel)); old && old->stored < rel) return;
        add_file(rel, 0);
    }

    fs::path root_;
    fs::path canon_root_;
};

}  // namespace

Expected<std::unique_ptr<Source>> open_dir_source(const fs::path& dir, const VfsLimits& limits) {
    const std::string shown = dir.string();
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return fail(SourceLoc{shown}, "not a folder (or does not exist)");
    fs::path canon = fs::canonical(dir, ec);
    if (ec) return fail(SourceLoc{shown}, "cannot resolve folder: " + ec.message());
    // Index the canonical folder: a mount given through a symlink is the folder it points at.
    auto src = std::make_unique<DirSource>(canon, shown);
    src->set_canon_root(canon);
    if (auto r = src->build(limits); !r.ok()) return fail(std::move(r.error()));
    return std::unique_ptr<Source>(std::move(src));
}

}  // namespace md3r::vfs_detail
