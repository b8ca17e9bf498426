// renderer/core/tiles.cpp — tile list and FTZ/DAZ scope.
#include "renderer/core/tiles.h"

#include <algorithm>
#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#define MD3R_HAVE_MXCSR 1
#endif

namespace md3r {

std::vector<Tile> make_tiles(int width, int height, int tile_size) {
    if (tile_size < 1) tile_size = 16;
    std::vector<Tile> tiles;
    if (width <= 0 || height <= 0) return tiles;
    for (int y = 0; y < height; y += tile_size)
        for (int x = 0; x < width; x += tile_size)
            tiles.push_back({x, y, std::min(x + tile_size, width), std::min(y + tile_size, height),
                             static_cast<int>(tiles.size())});
    return tiles;
}

ScopedFtzDaz::ScopedFtzDaz() {
#ifdef MD3R_HAVE_MXCSR
    saved_ = _mm_getcsr();
    _mm_setcsr(saved_ | 0x8040u);  // FTZ (bit 15) | DAZ (bit 6)
#endif
}

ScopedFtzDaz::~ScopedFtzDaz() {
#ifdef MD3R_HAVE_MXCSR
    _mm_setcsr(saved_);
#endif
}

}  // namespace md3r
