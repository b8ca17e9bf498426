// loaders/base/image_data.h — a decoded image as plain data, shared by the image loader and the
// renderer's texture module (so neither depends on the other).
#pragma once

#include <string>
#include <vector>

namespace md3r {

// RGBA float pixels, row-major, row 0 = top of the image as normally viewed (t = 0 in MD3 ST).
// Colour is linear (sRGB already decoded for 8-bit images) and alpha is straight (unassociated).
struct ImageRGBA {
    int width = 0;
    int height = 0;
    std::vector<float> pixels;  // 4 * width * height
    std::string name;           // for messages
    size_t nonfinite_values = 0;  // NaN/Inf channel values the decoder replaced (colour by 0, alpha by 1)

    bool empty() const { return width <= 0 || height <= 0; }
    float* at(int x, int y) { return pixels.data() + 4 * (static_cast<size_t>(y) * width + x); }
    const float* at(int x, int y) const { return pixels.data() + 4 * (static_cast<size_t>(y) * width + x); }
};

}  // namespace md3r
