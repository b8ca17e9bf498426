// tests/fuzz/fuzz_image.cpp — libFuzzer entry point for decode_image (loaders/image): the first byte
// picks the format (tga/png/jpg), the rest is the file. A decoded image has in-limit dimensions and
// exactly 4 * width * height finite pixels.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include <OpenImageIO/imageio.h>

#include "loaders/image/image_reader.h"
#include "tests/fuzz/fuzz_check.h"

// One decoder thread: OIIO's worker pool otherwise makes each run wait for scheduling on a busy
// machine (about 100 ms of wall time per input for 1 ms of work).
extern "C" int LLVMFuzzerInitialize(int*, char***) {
    OIIO::attribute("threads", 1);
    OIIO::attribute("exr_threads", 1);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace md3r;
    if (size < 1) return 0;
    static const char* const kNames[] = {"fuzz.tga", "fuzz.png", "fuzz.jpg"};
    const char* name = kNames[data[0] % 3];
    ImageLoadOptions opt;
    opt.max_dimension = 2048;
    opt.max_pixels = 1u << 16;  // 256 x 256: every decoder path, without 32 MB of buffers per input
    opt.srgb_to_linear = (data[0] & 0x80) == 0;
    auto r = decode_image(std::span(reinterpret_cast<const std::byte*>(data + 1), size - 1), name, opt);
    if (!r.ok()) {
        FUZZ_CHECK(!r.error().message.empty());
        return 0;
    }
    const ImageRGBA& img = r.value();
    FUZZ_CHECK(img.width > 0 && img.height > 0);
    FUZZ_CHECK(img.width <= opt.max_dimension && img.height <= opt.max_dimension);
    FUZZ_CHECK(static_cast<uint64_t>(img.width) * static_cast<uint64_t>(img.height) <= opt.max_pixels);
    FUZZ_CHECK(img.pixels.size() == 4ull * static_cast<size_t>(img.width) * static_cast<size_t>(img.height));
    for (float v : img.pixels) FUZZ_CHECK(std::isfinite(v));
    return 0;
}
