// renderer/core/tiles.h — image tiling for the TBB tile loop and per-task floating-point mode.
#pragma once

#include <vector>

namespace md3r {

struct Tile {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // half-open pixel rectangle
    int index = 0;                       // position in scan order (fixed merge order)
};

// Row-major tiles of tile_size x tile_size (edge tiles are smaller). tile_size < 1 is treated as 16.
std::vector<Tile> make_tiles(int width, int height, int tile_size);

// Sets flush-to-zero / denormals-are-zero for the current thread and restores the previous mode.
class ScopedFtzDaz {
public:
    ScopedFtzDaz();
    ~ScopedFtzDaz();
    ScopedFtzDaz(const ScopedFtzDaz&) = delete;
    ScopedFtzDaz& operator=(const ScopedFtzDaz&) = delete;

private:
    unsigned saved_ = 0;
};

}  // namespace md3r
