// loaders/vfs/vpath.h — private helpers for virtual paths: lowercase keys, display names,
// "is this real path inside that root" checks. Used only inside loaders/vfs.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace md3r::vfs_detail {

// ASCII lowercase (Quake III compares names with the C locale tolower).
std::string lower(std::string_view s);
// A path as given by the user, safe to print: NUL and other control bytes become \xNN.
std::string display(std::string_view s);
// True when `p` equals `root` or lies below it (both must already be canonical).
bool within(const std::filesystem::path& root, const std::filesystem::path& p);
// Case-insensitive "ends with".
bool iends_with(std::string_view s, std::string_view suffix);

}  // namespace md3r::vfs_detail
