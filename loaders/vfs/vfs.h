// loaders/vfs/vfs.h — the virtual file system: folders and .pk3 archives with Quake III lookup rules.
//
// Owns: mounting (folders, .pk3 files read in place with libzip, a Q3 base folder = all its .pk3s in
// the engine's order with the loose files above them), case-insensitive lookup with '\' == '/',
// the texture extension fallback (tga -> jpg -> jpeg -> png), and refusal of absolute paths, ".."
// components, NUL bytes and anything that would escape a mount. Entry sizes are capped.
// Virtual paths look like "models/players/sarge/lower.md3".
//
// Decisions: a leading '/' or '\' is dropped like the engine does, so "/etc/passwd" means the
// virtual path "etc/passwd" inside the mounts (normally "not found"; never the host file), while
// "C:/x" (a drive letter) is refused with an error. Loose folders are indexed case-insensitively
// at mount time; their file symlinks count only when they resolve inside the mounted folder
// (re-checked at read time), folder symlinks are not followed.
// Threading: a Vfs is not synchronised (libzip handles are shared by reads); use it from one
// thread at a time. Loading is single-threaded.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "loaders/base/expected.h"

namespace md3r {

struct VfsLimits {
    uint64_t max_entry_bytes = 256ull << 20;   // largest file (uncompressed) we will read
    uint64_t max_compression_ratio = 1000;     // zip entries: uncompressed / compressed (0 = no check)
    size_t max_path_length = 255;
    size_t max_mount_entries = 1'000'000;     // files + folders indexed per mounted folder or archive
};

// Canonical form of a virtual path: '\' -> '/', leading '/' dropped, "./" segments removed.
// Errors: empty, absolute with drive letter, ".." component, NUL byte, overlong.
Expected<std::string> normalize_vpath(std::string_view path, const VfsLimits& limits = {});

class Vfs {
public:
    Vfs();
    ~Vfs();
    Vfs(Vfs&&) noexcept;
    Vfs& operator=(Vfs&&) noexcept;
    explicit Vfs(VfsLimits limits);
    // A moved-from Vfs may only be destroyed or assigned to.

    // Mount order defines priority: the most recently mounted source wins. Errors name the folder
    // or archive ("evil.pk3: cannot open as a zip archive: Not a zip archive"); a failed mount
    // changes nothing.
    Expected<void> mount_dir(const std::filesystem::path& dir);
    Expected<void> mount_pk3(const std::filesystem::path& file);
    // An archive held in memory (tests, fuzzers); `name` is used in messages.
    Expected<void> mount_pk3_memory(std::vector<std::byte> data, std::string name);
    // A Q3/OpenArena game folder (e.g. .../baseoa): every *.pk3 in it sorted by name (later pak
    // wins), then the folder itself for loose files (wins over all paks). All or nothing.
    Expected<void> mount_base(const std::filesystem::path& dir);

    bool exists(std::string_view vpath) const;
    // Errors: "<path as given>: file not found ...", or located at the archive/real path:
    // "evil.pk3: entry 'models/x.md3': 4294967296 bytes exceeds the 268435456-byte limit".
    // `max_bytes` lowers the size limit for this read (per-kind caps: skins, shader scripts, MD3s),
    // checked from the declared size before anything is allocated, with the same message shape.
    Expected<std::vector<std::byte>> read(std::string_view vpath, uint64_t max_bytes = UINT64_MAX) const;
    Expected<std::string> read_text(std::string_view vpath, uint64_t max_bytes = UINT64_MAX) const;
    // The highest-priority existing file for a texture name: the name as given, then with its
    // extension replaced by tga, jpg, jpeg, png in that order. Returns the matched virtual path
    // with the case as stored in the archive/folder.
    std::optional<std::string> resolve_image(std::string_view vpath) const;
    // Files directly in a virtual folder whose name ends with `ext` (case-insensitive), e.g.
    // list("scripts", ".shader"), de-duplicated, sorted case-insensitively. Union over all mounts;
    // results are full virtual paths ("scripts/player_sergei.shader") with the stored case of the
    // highest-priority source. "" lists the root; an empty ext matches every file.
    std::vector<std::string> list(std::string_view dir, std::string_view ext) const;
    // Sub-folders directly under a virtual folder (e.g. "models/players"), sorted, as full virtual
    // paths ("models/players/sergei"), union over all mounts.
    std::vector<std::string> list_dirs(std::string_view dir) const;
    // "pak2-players.pk3:models/players/sarge/lower.md3" or the real path of a loose file; "" when
    // the file does not exist.
    std::string describe(std::string_view vpath) const;
    size_t mount_count() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace md3r
