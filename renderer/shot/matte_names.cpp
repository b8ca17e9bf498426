// renderer/shot/matte_names.cpp — mesh names → Cryptomatte ids and manifests.
#include "renderer/shot/matte_names.h"

#include "renderer/core/cryptomatte.h"

namespace md3r {

void MatteNames::assign(TriangleMesh& mesh, const std::string& object, const std::string& material,
                        const std::string& asset) {
    const std::string* names[3] = {&object, &material, &asset};
    for (int l = 0; l < 3; ++l) {
        mesh.crypto[l] = crypto_id(*names[l]);
        names_[l].insert(*names[l]);
    }
}

std::string MatteNames::prop_object(const std::string& stem) {
    std::string name = stem;
    for (int n = 2; !prop_objects_.insert(name).second; ++n) name = stem + "." + std::to_string(n);
    return name;
}

void MatteNames::add_metadata(FrameImage& image, const std::array<std::string, 3>& layers) const {
    for (int l = 0; l < 3; ++l) add_cryptomatte_metadata(image, layers[l], names_[l]);
}

}  // namespace md3r
