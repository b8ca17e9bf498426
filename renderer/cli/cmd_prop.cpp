// renderer/cli/cmd_prop.cpp — `md3render make-prop crate OUT.glb [--size S]`: writes one of the
// built-in glTF props (used by the example scenes) so scenes need no committed binary assets.
#include <iostream>

#include "loaders/gltf/builtin_props.h"
#include "loaders/gltf/gltf_writer.h"
#include "renderer/cli/command_registry.h"

namespace md3r::cli {

namespace {
struct PropArgs {
    std::string kind;
    std::string out;
    float size = 1.0f;
};
}  // namespace

void add_prop_command(CLI::App& root, std::vector<Command>& out) {
    auto args = std::make_shared<PropArgs>();
    CLI::App* sub = root.add_subcommand("make-prop", "write a built-in glTF prop (crate) for scenes");
    sub->add_option("kind", args->kind, "prop kind: crate")->required()->check(CLI::IsMember({"crate"}));
    sub->add_option("out", args->out, "output .glb")->required();
    sub->add_option("--size", args->size, "edge length in metres (default 1)")->check(CLI::PositiveNumber);
    out.push_back({sub, [args] {
                       auto r = write_glb(make_crate_prop(args->size), args->out);
                       if (!r) {
                           std::cerr << "md3render make-prop: " << r.error().str() << "\n";
                           return kExitRenderError;
                       }
                       std::cout << "wrote " << args->out << "\n";
                       return kExitOk;
                   }});
}

}  // namespace md3r::cli
