// tests/support/zip_builder.cpp — in-memory zip archives built with libzip (see zip_builder.h).
#include "tests/support/zip_builder.h"

#include <zip.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace md3r::test {

namespace {

[[noreturn]] void die(const std::string& what, zip_error_t* ze) {
    std::string msg = what + ": " + (ze ? zip_error_strerror(ze) : "libzip error");
    throw std::runtime_error(msg);
}

// Opens a writable archive over an empty, kept buffer source.
zip_t* open_buffer_archive(zip_source_t** out_src) {
    zip_error_t ze;
    zip_error_init(&ze);
    zip_source_t* src = zip_source_buffer_create(nullptr, 0, 0, &ze);
    if (!src) die("zip_source_buffer_create", &ze);
    zip_source_keep(src);  // keep it alive after zip_close so the bytes can be read back
    zip_t* za = zip_open_from_source(src, ZIP_TRUNCATE, &ze);
    if (!za) {
        zip_source_free(src);
        die("zip_open_from_source", &ze);
    }
    *out_src = src;
    return za;
}

std::vector<std::byte> close_and_collect(zip_t* za, zip_source_t* src) {
    if (zip_close(za) != 0) {
        std::string msg = zip_strerror(za);
        zip_discard(za);
        zip_source_free(src);
        throw std::runtime_error("zip_close: " + msg);
    }
    std::vector<std::byte> out;
    if (zip_source_open(src) != 0) die("zip_source_open", zip_source_error(src));
    zip_source_seek(src, 0, SEEK_END);
    zip_int64_t size = zip_source_tell(src);
    zip_source_seek(src, 0, SEEK_SET);
    out.resize(static_cast<size_t>(std::max<zip_int64_t>(size, 0)));
    zip_int64_t got = out.empty() ? 0 : zip_source_read(src, out.data(), out.size());
    zip_source_close(src);
    zip_source_free(src);
    if (got != size) throw std::runtime_error("zip_source_read: short read");
    return out;
}

struct ZeroStream {
    uint64_t total = 0;
    uint64_t pos = 0;
    zip_error_t error;
};

zip_int64_t zero_callback(void* user, void* data, zip_uint64_t len, zip_source_cmd_t cmd) {
    auto* z = static_cast<ZeroStream*>(user);
    switch (cmd) {
        case ZIP_SOURCE_OPEN: z->pos = 0; return 0;
        case ZIP_SOURCE_READ: {
            uint64_t n = std::min<uint64_t>(len, z->total - z->pos);
            std::memset(data, 0, static_cast<size_t>(n));
            z->pos += n;
            return static_cast<zip_int64_t>(n);
        }
        case ZIP_SOURCE_CLOSE: return 0;
        case ZIP_SOURCE_STAT: {
            auto* st = static_cast<zip_stat_t*>(data);
            zip_stat_init(st);
            st->size = z->total;
            st->valid |= ZIP_STAT_SIZE;
            return sizeof(zip_stat_t);
        }
        case ZIP_SOURCE_ERROR: return zip_error_to_data(&z->error, data, len);
        case ZIP_SOURCE_FREE: zip_error_fini(&z->error); delete z; return 0;
        case ZIP_SOURCE_SUPPORTS:
            return zip_source_make_command_bitmap(ZIP_SOURCE_OPEN, ZIP_SOURCE_READ, ZIP_SOURCE_CLOSE,
                                                  ZIP_SOURCE_STAT, ZIP_SOURCE_ERROR, ZIP_SOURCE_FREE, -1);
        default: zip_error_set(&z->error, ZIP_ER_OPNOTSUPP, 0); return -1;
    }
}

}  // namespace

std::vector<std::byte> make_zip(const std::vector<std::pair<std::string, std::string>>& entries, bool compress) {
    zip_source_t* src = nullptr;
    zip_t* za = open_buffer_archive(&src);
    for (const auto& [name, contents] : entries) {
        zip_int64_t idx;
        if (!name.empty() && name.back() == '/') {
            idx = zip_dir_add(za, name.c_str(), ZIP_FL_ENC_RAW);
        } else {
            zip_source_t* s = zip_source_buffer(za, contents.data(), contents.size(), 0);
            if (!s) die("zip_source_buffer", zip_get_error(za));
            idx = zip_file_add(za, name.c_str(), s, ZIP_FL_OVERWRITE | ZIP_FL_ENC_RAW);
            if (idx < 0) {
                zip_source_free(s);
                die("zip_file_add " + name, zip_get_error(za));
            }
            zip_set_file_compression(za, static_cast<zip_uint64_t>(idx), compress ? ZIP_CM_DEFLATE : ZIP_CM_STORE, 0);
        }
        if (idx < 0) die("adding " + name, zip_get_error(za));
    }
    return close_and_collect(za, src);
}

std::vector<std::byte> make_zip_of_zeros(const std::string& name, uint64_t bytes) {
    zip_source_t* src = nullptr;
    zip_t* za = open_buffer_archive(&src);
    auto* z = new ZeroStream{bytes, 0, {}};
    zip_error_init(&z->error);
    zip_error_t ze;
    zip_error_init(&ze);
    zip_source_t* s = zip_source_function_create(zero_callback, z, &ze);
    if (!s) {
        delete z;
        die("zip_source_function_create", &ze);
    }
    zip_int64_t idx = zip_file_add(za, name.c_str(), s, ZIP_FL_ENC_RAW);
    if (idx < 0) {
        zip_source_free(s);
        die("zip_file_add " + name, zip_get_error(za));
    }
    zip_set_file_compression(za, static_cast<zip_uint64_t>(idx), ZIP_CM_DEFLATE, 1);
    return close_and_collect(za, src);
}

void write_file(const std::filesystem::path& p, const std::vector<std::byte>& data) {
    std::ofstream f(p, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));
    if (!f) throw std::runtime_error("cannot write " + p.string());
}

}  // namespace md3r::test
