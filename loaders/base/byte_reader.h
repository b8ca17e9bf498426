// loaders/base/byte_reader.h — bounds-checked little-endian reads from an in-memory buffer.
// Every read takes an absolute 64-bit offset and fails (std::nullopt) instead of reading past the end.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <span>
#include <string>

namespace md3r {

class ByteReader {
public:
    explicit ByteReader(std::span<const std::byte> data) : data_(data) {}

    uint64_t size() const { return data_.size(); }
    // True when [offset, offset + length) lies inside the buffer (no overflow for any inputs).
    bool contains(uint64_t offset, uint64_t length) const {
        return offset <= data_.size() && length <= data_.size() - offset;
    }

    std::optional<int32_t> i32(uint64_t off) const { return read<int32_t>(off); }
    std::optional<uint32_t> u32(uint64_t off) const { return read<uint32_t>(off); }
    std::optional<int16_t> i16(uint64_t off) const { return read<int16_t>(off); }
    std::optional<uint16_t> u16(uint64_t off) const { return read<uint16_t>(off); }
    std::optional<float> f32(uint64_t off) const { return read<float>(off); }

    // A fixed-size char field read up to its first NUL (bytes after the NUL are ignored).
    std::optional<std::string> fixed_string(uint64_t off, size_t field_size) const {
        if (!contains(off, field_size)) return std::nullopt;
        const char* p = reinterpret_cast<const char*>(data_.data() + off);
        size_t n = 0;
        while (n < field_size && p[n] != '\0') ++n;
        return std::string(p, n);
    }

    std::span<const std::byte> bytes(uint64_t off, uint64_t len) const {
        if (!contains(off, len)) return {};
        return data_.subspan(off, len);
    }

private:
    template <class T>
    std::optional<T> read(uint64_t off) const {
        if (!contains(off, sizeof(T))) return std::nullopt;
        T v;
        std::memcpy(&v, data_.data() + off, sizeof(T));  // host is little-endian (x86-64/aarch64)
        return v;
    }
    std::span<const std::byte> data_;
};

// Unchecked little-endian reads for hot loops after the caller validated the extent.
template <class T>
inline T load_le(const std::byte* p) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    return v;
}

inline std::span<const std::byte> as_bytes(const std::string& s) {
    return {reinterpret_cast<const std::byte*>(s.data()), s.size()};
}

}  // namespace md3r
