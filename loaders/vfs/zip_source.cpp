// loaders/vfs/zip_source.cpp — .pk3 mounts read in place with libzip (from a file or from memory).
//
// The central directory is indexed once at mount time (names normalised, case-insensitive keys;
// entries whose names are refused by normalize_vpath are skipped; when one archive holds two
// names that differ only in case, the later entry wins). At read time every entry is checked
// against VfsLimits before anything is allocated: the declared uncompressed size against
// max_entry_bytes and the compression ratio against max_compression_ratio. At most the declared
// size is allocated, and the number of bytes actually inflated must equal it (libzip's CRC check
// runs when the stream reaches its end).
#include <zip.h>

#include <cstdint>

#include "loaders/vfs/source.h"
#include "loaders/vfs/vpath.h"

namespace fs = std::filesystem;

namespace md3r::vfs_detail {

namespace {

std::string zip_error_text(int code) {
    zip_error_t ze;
    zip_error_init_with_code(&ze, code);
    std::string s = zip_error_strerror(&ze);
    zip_error_fini(&ze);
    return s;
}

class ZipSource final : public Source {
public:
    ZipSource(std::string name, std::vector<std::byte> data) : Source(std::move(name)), data_(std::move(data)) {}
    ~ZipSource() override {
        if (za_) zip_discard(za_);
    }

    Expected<void> open_file(const fs::path& file) {
        std::error_code ec;
        if (fs::file_size(file, ec) == 0 && !ec) return fail(SourceLoc{name()}, "empty file, not a zip archive");
        int code = 0;
        za_ = zip_open(file.c_str(), ZIP_RDONLY, &code);
        if (!za_) return fail(SourceLoc{name()}, "cannot open as a zip archive: " + zip_error_text(code));
        return {};
    }

    Expected<void> open_memory() {
        // libzip treats 0 bytes as an empty archive; a pk3 never is one.
        if (data_.empty()) return fail(SourceLoc{name()}, "empty file, not a zip archive");
        zip_error_t ze;
        zip_error_init(&ze);
        zip_source_t* src = zip_source_buffer_create(data_.data(), data_.size(), 0, &ze);
        if (!src) {
            std::string msg = zip_error_strerror(&ze);
            zip_error_fini(&ze);
            return fail(SourceLoc{name()}, "cannot create a zip source: " + msg);
        }
        za_ = zip_open_from_source(src, ZIP_RDONLY, &ze);
        if (!za_) {
            zip_source_free(src);  // on failure the caller still owns the source
            std::string msg = zip_error_strerror(&ze);
            zip_error_fini(&ze);
            return fail(SourceLoc{name()}, "cannot open as a zip archive: " + msg);
        }
        zip_error_fini(&ze);
        return {};
    }

    Expected<void> build(const VfsLimits& limits) {
        zip_int64_t n = zip_get_num_entries(za_, 0);
        if (n < 0) return fail(SourceLoc{name()}, "cannot read the central directory");
        if (static_cast<uint64_t>(n) > limits.max_mount_entries)
            return fail(SourceLoc{name()}, "archive has " + std::to_string(n) + " entries, more than the " +
                                               std::to_string(limits.max_mount_entries) + "-entry limit");
        for (zip_int64_t i = 0; i < n; ++i) {
            const char* raw = zip_get_name(za_, static_cast<zip_uint64_t>(i), ZIP_FL_ENC_RAW);
            if (!raw) continue;
            std::string_view nm(raw);
            bool is_dir = !nm.empty() && (nm.back() == '/' || nm.back() == '\\');
            auto norm = normalize_vpath(nm, limits);
            if (!norm.ok()) continue;  // "../x", "C:/x", empty, over-long: never reachable
            if (is_dir)
                add_dir(*norm);
            else
                add_file(*norm, static_cast<uint64_t>(i));
        }
        return {};
    }

    Expected<std::vector<std::byte>> read(const Entry& e, const VfsLimits& limits) const override {
        const SourceLoc where{name()};
        const std::string what = "entry '" + e.stored + "': ";
        zip_stat_t st;
        zip_stat_init(&st);
        if (zip_stat_index(za_, e.index, 0, &st) != 0)
            return fail(where, what + "cannot stat: " + zip_strerror(za_));
        if (!(st.valid & ZIP_STAT_SIZE) || !(st.valid & ZIP_STAT_COMP_SIZE))
            return fail(where, what + "archive does not declare the entry's size");
        const uint64_t size = st.size, comp = st.comp_size;
        if (size > limits.max_entry_bytes)
            return fail(where, what + std::to_string(size) + " bytes exceeds the " +
                                   std::to_string(limits.max_entry_bytes) + "-byte limit");
        const bool stored = (st.valid & ZIP_STAT_COMP_METHOD) && st.comp_method == ZIP_CM_STORE;
        if (!stored && size > 0) {
            const uint64_t ratio = limits.max_compression_ratio;
            // ratio 0 disables the ratio check (an entry claiming data from 0 bytes is still refused).
            bool too_high = comp == 0 || (ratio != 0 && comp <= UINT64_MAX / ratio && size > comp * ratio);
            if (too_high)
                return fail(where, what + "compression ratio " + std::to_string(comp ? size / comp : size) +
                                       ":1 (" + std::to_string(size) + " bytes from " + std::to_string(comp) +
                                       ") exceeds the " + std::to_string(ratio) + ":1 limit");
        }
        zip_file_t* zf = zip_fopen_index(za_, e.index, 0);
        if (!zf) return fail(where, what + "cannot open: " + zip_strerror(za_));
        std::vector<std::byte> data(static_cast<size_t>(size));
        uint64_t got = 0;
        while (got < size) {
            zip_int64_t r = zip_fread(zf, data.data() + got, size - got);
            if (r < 0) {
                std::string msg = zip_file_strerror(zf);
                zip_fclose(zf);
                return fail(where, what + "read failed after " + std::to_string(got) + " bytes: " + msg);
            }
            if (r == 0) break;
            got += static_cast<uint64_t>(r);
        }
        if (got != size) {
            zip_fclose(zf);
            return fail(where, what + "read " + std::to_string(got) + " bytes, but " + std::to_string(size) +
                                   " were declared (truncated archive?)");
        }
        // The stream must end exactly here; reading on also makes libzip verify the CRC.
        std::byte extra[1];
        zip_int64_t r = zip_fread(zf, extra, 1);
        if (r != 0) {
            std::string msg = r < 0 ? std::string(zip_file_strerror(zf)) : "more data than the declared size";
            zip_fclose(zf);
            return fail(where, what + "declared " + std::to_string(size) + " bytes: " + msg);
        }
        int cr = zip_fclose(zf);
        if (cr != 0) return fail(where, what + "close failed: " + zip_error_text(cr));
        return data;
    }

    std::string describe(const Entry& e) const override { return name() + ":" + e.stored; }

private:
    std::vector<std::byte> data_;  // backing store of in-memory archives; never resized after open
    zip_t* za_ = nullptr;
};

}  // namespace

Expected<std::unique_ptr<Source>> open_zip_file_source(const fs::path& file, const VfsLimits& limits) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) return fail(SourceLoc{file.string()}, "not a file (or does not exist)");
    auto src = std::make_unique<ZipSource>(file.filename().string(), std::vector<std::byte>{});
    if (auto r = src->open_file(file); !r.ok()) {
        r.error().where.file = file.string();
        return fail(std::move(r.error()));
    }
    if (auto r = src->build(limits); !r.ok()) return fail(std::move(r.error()));
    return std::unique_ptr<Source>(std::move(src));
}

Expected<std::unique_ptr<Source>> open_zip_memory_source(std::vector<std::byte> data, std::string name,
                                                         const VfsLimits& limits) {
    auto src = std::make_unique<ZipSource>(std::move(name), std::move(data));
    if (auto r = src->open_memory(); !r.ok()) return fail(std::move(r.error()));
    if (auto r = src->build(limits); !r.ok()) return fail(std::move(r.error()));
    return std::unique_ptr<Source>(std::move(src));
}

}  // namespace md3r::vfs_detail
