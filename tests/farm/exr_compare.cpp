// tests/farm/exr_compare.cpp — the farm tests' frame comparison: `exr_compare REF TEST [REF TEST ...]`
// exits 0 when every TEST EXR has the same size, the same channels and bit-identical values in
// every channel as its REF (metadata such as the render time is ignored), 1 otherwise with a line
// naming the first difference, 2 on usage errors. A fast stand-in for `idiff -fail 0` (which takes
// most of a second per call to start), so the soak and race tests can check every frame they see.
#include <cstdio>
#include <cstring>
#include <string>

#include "renderer/output/exr_writer.h"

namespace {

// Empty when a and b hold the same pixels, else what differs.
std::string difference(const md3r::FrameImage& a, const md3r::FrameImage& b) {
    if (a.width != b.width || a.height != b.height)
        return "size " + std::to_string(b.width) + "x" + std::to_string(b.height) + " vs " + std::to_string(a.width) +
               "x" + std::to_string(a.height);
    if (a.channels.size() != b.channels.size()) return "channel count differs";
    for (const auto& ca : a.channels) {
        const md3r::OutputChannel* cb = b.find(ca.name);
        if (!cb) return "channel " + ca.name + " missing";
        if (cb->data.size() != ca.data.size()) return "channel " + ca.name + " size differs";
        for (size_t i = 0; i < ca.data.size(); ++i)
            if (std::memcmp(&ca.data[i], &cb->data[i], sizeof(float)) != 0)
                return "channel " + ca.name + " pixel " + std::to_string(i) + ": " + std::to_string(cb->data[i]) +
                       " vs " + std::to_string(ca.data[i]);
    }
    return {};
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3 || argc % 2 != 1) {
        std::fprintf(stderr, "usage: exr_compare REF TEST [REF TEST ...]\n");
        return 2;
    }
    for (int i = 1; i + 1 < argc; i += 2) {
        auto ref = md3r::read_exr(argv[i]);
        auto test = md3r::read_exr(argv[i + 1]);
        if (!ref) {
            std::fprintf(stderr, "exr_compare: %s\n", ref.error().str().c_str());
            return 2;
        }
        if (!test) {
            std::printf("%s: unreadable: %s\n", argv[i + 1], test.error().str().c_str());
            return 1;
        }
        if (std::string d = difference(*ref, *test); !d.empty()) {
            std::printf("%s differs from %s: %s\n", argv[i + 1], argv[i], d.c_str());
            return 1;
        }
    }
    return 0;
}
