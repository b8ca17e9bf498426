// renderer/output/atomic_file.cpp — temp file + fsync + rename + directory fsync (POSIX).
#include "renderer/output/atomic_file.h"

#include <fcntl.h>
#include <fnmatch.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>

namespace md3r {
namespace {

namespace fs = std::filesystem;

mode_t current_umask() {
    // Linux reports the umask in /proc/self/status; reading it there avoids changing process state.
    if (FILE* f = std::fopen("/proc/self/status", "r")) {
        char line[256];
        unsigned mask = 0;
        bool found = false;
        while (std::fgets(line, sizeof line, f))
            if (std::sscanf(line, "Umask: %o", &mask) == 1) {
                found = true;
                break;
            }
        std::fclose(f);
        if (found) return static_cast<mode_t>(mask);
    }
    const mode_t m = ::umask(022);  // fallback: read by setting, restore at once
    ::umask(m);
    return m;
}

// 0 on success, else the errno of open/fsync.
int fsync_path(const fs::path& p, bool directory) {
    const int fd = ::open(p.c_str(), (directory ? O_RDONLY | O_DIRECTORY : O_RDWR) | O_CLOEXEC);
    if (fd < 0) return errno;
    const int err = ::fsync(fd) == 0 || errno == EINVAL ? 0 : errno;  // some filesystems refuse directory fsync
    ::close(fd);
    return err;
}

std::string random_suffix() {
    static thread_local std::mt19937_64 rng{std::random_device{}() ^
                                            (static_cast<uint64_t>(::getpid()) << 32) ^
                                            reinterpret_cast<uintptr_t>(&rng)};
    static const char* digits = "0123456789abcdefghijklmnopqrstuvwxyz";
    std::string s;
    uint64_t v = rng();
    for (int i = 0; i < 8; ++i, v /= 36) s.push_back(digits[v % 36]);
    return s;
}

}  // namespace

bool is_temp_name_for(const std::string& temp, const std::string& final_name) {
    const std::string prefix = "." + final_name + ".tmp.";
    return temp.size() > prefix.size() && temp.compare(0, prefix.size(), prefix) == 0;
}

Expected<void> write_file_atomic(const fs::path& final_path, const TempFileWriter& writer) {
    const SourceLoc loc{final_path.string()};
    if (final_path.filename().empty()) return fail(loc, "output path has no file name");
    const fs::path dir = final_path.has_parent_path() ? final_path.parent_path() : fs::path(".");
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return fail(Error::os(loc, "cannot create directory " + dir.string(), ec.value()));

    const std::string name = final_path.filename().string();
    fs::path tmp;
    // Reserve a unique temp name (O_EXCL), so concurrent writers never share one.
    for (int attempt = 0;; ++attempt) {
        tmp = dir / ("." + name + ".tmp." + std::to_string(::getpid()) + "." + random_suffix());
        const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            ::close(fd);
            break;
        }
        if (errno != EEXIST || attempt > 16)
            return fail(Error::os(loc, "cannot create temporary file " + tmp.string(), errno));
    }
    auto discard = [&](Error e) -> Expected<void> {
        std::error_code ignore;
        fs::remove(tmp, ignore);
        return fail(std::move(e));
    };

    Expected<void> wrote;
    try {
        wrote = writer(tmp);
    } catch (const std::exception& e) {
        return discard(Error(loc, std::string("writer threw: ") + e.what()));
    } catch (...) {
        return discard(Error(loc, "writer threw an unknown exception"));
    }
    if (!wrote) return discard(wrote.error());
    if (!fs::is_regular_file(tmp, ec)) return discard(Error(loc, "writer did not produce " + tmp.string()));

    // Libraries create files with their own modes; the final file gets the umask default.
    if (::chmod(tmp.c_str(), 0666 & ~current_umask()) != 0)
        return discard(Error::os(loc, "cannot set mode of " + tmp.string(), errno));
    if (int err = fsync_path(tmp, false)) return discard(Error::os(loc, "cannot fsync " + tmp.string(), err));
    if (::rename(tmp.c_str(), final_path.c_str()) != 0)
        return discard(Error::os(loc, "cannot rename " + tmp.string() + " into place", errno));
    fsync_path(dir, true);  // durability of the rename; failure here does not undo the write
    return {};
}

size_t clean_stale_temp_files(const fs::path& dir, const std::string& final_name_glob) {
    size_t removed = 0;
    std::error_code ec;
    fs::directory_iterator it(dir, ec), end;
    if (ec) return 0;
    for (; it != end; it.increment(ec)) {
        if (ec) break;
        const std::string fn = it->path().filename().string();
        // Ours look exactly like ".<final>.tmp.<pid>.<8 alnum>".
        const size_t pos = fn.rfind(".tmp.");
        if (fn.size() < 2 || fn[0] != '.' || pos == std::string::npos || pos < 2) continue;
        const std::string final_name = fn.substr(1, pos - 1);
        const std::string tail = fn.substr(pos + 5);
        const size_t dot = tail.find('.');
        if (dot == 0 || dot == std::string::npos || tail.size() - dot - 1 != 8) continue;
        const std::string pid_text = tail.substr(0, dot);
        if (pid_text.size() > 10 || pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
        if (tail.find_first_not_of("0123456789abcdefghijklmnopqrstuvwxyz", dot + 1) != std::string::npos) continue;
        if (::fnmatch(final_name_glob.c_str(), final_name.c_str(), 0) != 0) continue;
        // A temp file of a live process may be a write in flight: leave it alone.
        const long long pid = std::stoll(pid_text);
        if (pid > 0 && pid <= 0x7fffffff && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM)) continue;
        std::error_code rm;
        if (it->is_regular_file(rm) && fs::remove(it->path(), rm)) ++removed;
    }
    return removed;
}

}  // namespace md3r
