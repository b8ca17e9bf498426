// renderer/shot/matte_names.h — the Cryptomatte names of a shot's meshes (docs/aovs.md,
// "Cryptomatte"): every mesh gets an object, a material and an asset name, hashed into its
// TriangleMesh::crypto ids, and each layer's set of names becomes its manifest.
//
// Object: the [[character]] name, "ground", or a prop's file stem (the n-th prop of the same stem
// is "<stem>.<n>", n >= 2). Material: a character surface's shader (the script name or the skin's
// image path without extension; "<model>/<surface>" when it has none), "ground", a prop's glTF
// material name ("<stem>/material<i>" when unnamed). Asset: "models/players/<model>" for the body,
// "models/weapons2/<weapon>" for weapon and barrel, "ground", a prop's file name.
#pragma once

#include <array>
#include <set>
#include <string>

#include "renderer/core/frame_image.h"
#include "renderer/core/mesh.h"

namespace md3r {

class MatteNames {
public:
    // Sets mesh.crypto from the three names and adds them to the manifests.
    void assign(TriangleMesh& mesh, const std::string& object, const std::string& material, const std::string& asset);
    // The object name of the next prop with this file stem ("crate", then "crate.2", ...).
    std::string prop_object(const std::string& stem);
    // Adds the cryptomatte/<key>/... header attributes of the three layers.
    void add_metadata(FrameImage& image, const std::array<std::string, 3>& layers) const;
    const std::set<std::string>& names(int layer) const { return names_[layer]; }

private:
    std::array<std::set<std::string>, 3> names_;
    std::set<std::string> prop_objects_;
};

}  // namespace md3r
