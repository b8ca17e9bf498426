// loaders/scene/suggest.cpp — edit distance and closest-name suggestions.
#include "loaders/scene/suggest.h"

#include <algorithm>
#include <cctype>

namespace md3r {

size_t edit_distance(std::string_view a, std::string_view b) {
    // Names are short; cap the work anyway so hostile input cannot cost much.
    if (a.size() > 256 || b.size() > 256) return std::max(a.size(), b.size());
    const size_t n = a.size(), m = b.size();
    std::vector<size_t> d((n + 1) * (m + 1));
    auto at = [&](size_t i, size_t j) -> size_t& { return d[i * (m + 1) + j]; };
    auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
    for (size_t i = 0; i <= n; ++i) at(i, 0) = i;
    for (size_t j = 0; j <= m; ++j) at(0, j) = j;
    for (size_t i = 1; i <= n; ++i) {
        for (size_t j = 1; j <= m; ++j) {
            size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
            size_t v = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
            if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
                v = std::min(v, at(i - 2, j - 2) + 1);
            at(i, j) = v;
        }
    }
    return at(n, m);
}

std::optional<std::string> closest_name(std::string_view name, const std::vector<std::string>& candidates) {
    const size_t limit = std::min<size_t>(3, std::max<size_t>(1, name.size() / 3));
    std::optional<std::string> best;
    size_t best_d = limit + 1;
    for (const auto& c : candidates) {
        size_t dist = edit_distance(name, c);
        if (dist < best_d) {
            best_d = dist;
            best = c;
        }
    }
    return best;
}

}  // namespace md3r
