// tests/support/zip_builder.h — builds real zip (.pk3) archives in memory with libzip, for tests
// and fuzz seeds. Failures throw std::runtime_error (test code only).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace md3r::test {

// A zip holding `entries` (name, contents) in order; deflated when `compress`, else stored.
// Names ending in '/' become folder entries.
std::vector<std::byte> make_zip(const std::vector<std::pair<std::string, std::string>>& entries,
                                bool compress = true);
// A zip with one deflated entry of `bytes` zero bytes, streamed into libzip (never held in memory):
// a small archive that declares a huge entry, i.e. a zip bomb.
std::vector<std::byte> make_zip_of_zeros(const std::string& name, uint64_t bytes);
// Writes bytes to a file (creating or truncating it).
void write_file(const std::filesystem::path& p, const std::vector<std::byte>& data);

}  // namespace md3r::test
