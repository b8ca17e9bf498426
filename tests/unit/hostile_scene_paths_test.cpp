// tests/unit/hostile_scene_paths_test.cpp — hostile paths in scene files and output overrides:
// symbolic links out of the scene folder (prop.file, light.map, assets), NUL bytes (TOML "\u0000"),
// overlong paths and components, output patterns that climb out of the scene folder, and the CLI
// --out setter (set_output_path) that may point anywhere.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "loaders/scene/scene_parser.h"
#include "tests/support/test_data.h"

namespace {

using namespace md3r;
namespace fs = std::filesystem;

const std::string kCam = "[camera]\nposition = [0, 1, 3]\nlook_at = [0, 1, 0]\n";  // lines 1-3
const std::string kLeaves =
    " (relative paths must stay inside it; type an absolute path for files elsewhere)";

std::string first_error(const std::string& text, const fs::path& dir = "/scenes/shot") {
    std::vector<Error> all;
    auto r = parse_scene(text, "shot.toml", dir, &all);
    if (r.ok()) return "OK";
    EXPECT_FALSE(all.empty());
    return r.error().str();
}

// <scratch>/scene (the scene folder) and <scratch>/outside (not in it), with canonical names.
struct Tree {
    fs::path root, scene, outside;
    explicit Tree(const std::string& name) {
        root = fs::canonical(md3r::test::scratch_dir(name));
        scene = root / "scene";
        outside = root / "outside";
        fs::create_directories(scene / "props");
        fs::create_directories(outside);
        std::ofstream(outside / "crate.glb") << "glTF";
        std::ofstream(outside / "sky.hdr") << "#?RADIANCE";
        std::ofstream(scene / "props" / "inside.glb") << "glTF";
    }
};

std::string prop(const std::string& file) { return kCam + "[[prop]]\nfile = \"" + file + "\"\n"; }

TEST(HostileScenePaths, PropFileThroughASymlinkOutOfTheSceneFolderIsRefused) {
    Tree t("hostile_scene_prop_link");
    fs::create_symlink("../../outside/crate.glb", t.scene / "props" / "link.glb");
    EXPECT_EQ(first_error(prop("props/link.glb"), t.scene),
              "shot.toml:5:8: prop.file 'props/link.glb' resolves to " + (t.outside / "crate.glb").string() +
                  ", outside the scene folder " + t.scene.string() + " (a symbolic link leaves it)");
    // An absolute symlink target is caught the same way.
    fs::create_symlink(t.outside / "crate.glb", t.scene / "props" / "abs.glb");
    EXPECT_EQ(first_error(prop("props/abs.glb"), t.scene),
              "shot.toml:5:8: prop.file 'props/abs.glb' resolves to " + (t.outside / "crate.glb").string() +
                  ", outside the scene folder " + t.scene.string() + " (a symbolic link leaves it)");
    // A symlink that stays inside the folder, and a plain file, are fine.
    fs::create_symlink("inside.glb", t.scene / "props" / "alias.glb");
    EXPECT_EQ(first_error(prop("props/alias.glb"), t.scene), "OK");
    EXPECT_EQ(first_error(prop("props/inside.glb"), t.scene), "OK");
}

TEST(HostileScenePaths, FolderSymlinkOutOfTheSceneFolderIsRefusedEvenForMissingFiles) {
    Tree t("hostile_scene_dir_link");
    fs::create_directory_symlink(t.outside, t.scene / "shared");
    // The file does not exist: the existing prefix (the linked folder) already leaves the tree.
    EXPECT_EQ(first_error(prop("shared/new/crate.glb"), t.scene),
              "shot.toml:5:8: prop.file 'shared/new/crate.glb' resolves to " +
                  (t.outside / "new" / "crate.glb").string() + ", outside the scene folder " + t.scene.string() +
                  " (a symbolic link leaves it)");
    EXPECT_EQ(first_error(kCam + "[assets]\ndirs = [\"shared\"]\n", t.scene),
              "shot.toml:5:9: assets.dirs 'shared' resolves to " + t.outside.string() + ", outside the scene folder " +
                  t.scene.string() + " (a symbolic link leaves it)");
}

TEST(HostileScenePaths, LightMapThroughASymlinkOutOfTheSceneFolderIsRefused) {
    Tree t("hostile_scene_light_link");
    fs::create_symlink(t.outside / "sky.hdr", t.scene / "sky.hdr");
    EXPECT_EQ(first_error(kCam + "[[light]]\ntype = \"environment\"\nmap = \"sky.hdr\"\n", t.scene),
              "shot.toml:6:7: light.map 'sky.hdr' resolves to " + (t.outside / "sky.hdr").string() +
                  ", outside the scene folder " + t.scene.string() + " (a symbolic link leaves it)");
}

TEST(HostileScenePaths, SymlinkLoopIsRefusedWithTheSystemReason) {
    Tree t("hostile_scene_loop");
    fs::create_symlink("loop.glb", t.scene / "props" / "loop.glb");
    EXPECT_EQ(first_error(prop("props/loop.glb"), t.scene),
              "shot.toml:5:8: prop.file 'props/loop.glb' cannot be resolved (Too many levels of symbolic links)");
}

TEST(HostileScenePaths, SceneFolderReachedThroughASymlinkStillAcceptsItsOwnFiles) {
    Tree t("hostile_scene_linked_root");
    fs::create_directory_symlink(t.scene, t.root / "alias");
    EXPECT_EQ(first_error(prop("props/inside.glb"), t.root / "alias"), "OK");
    fs::create_symlink("../../outside/crate.glb", t.scene / "props" / "link.glb");
    EXPECT_EQ(first_error(prop("props/link.glb"), t.root / "alias"),
              "shot.toml:5:8: prop.file 'props/link.glb' resolves to " + (t.outside / "crate.glb").string() +
                  ", outside the scene folder " + t.scene.string() + " (a symbolic link leaves it)");
}

TEST(HostileScenePaths, NulByteInPropFileAndOutputPathIsRefusedAndShownEscaped) {
    EXPECT_EQ(first_error(prop("props/a\\u0000.glb")), "shot.toml:5:8: prop.file 'props/a\\x00.glb' contains a NUL byte");
    EXPECT_EQ(first_error(kCam + "[output]\npath = \"out/a\\u0000/f.exr\"\n"),
              "shot.toml:5:8: output.path 'out/a\\x00/f.exr' contains a NUL byte");
    EXPECT_EQ(first_error(kCam + "[output]\npreview_path = \"p\\u0000.png\"\n"),
              "shot.toml:5:16: output.preview_path 'p\\x00.png' contains a NUL byte");
}

TEST(HostileScenePaths, OverlongComponentAndOverlongPathAreRefusedAtTheLimits) {
    const std::string c255(251, 'a'), c256(252, 'a');  // + ".glb" = 255 / 256 characters
    EXPECT_EQ(first_error(prop("props/" + c255 + ".glb")), "OK");
    EXPECT_EQ(first_error(prop("props/" + c256 + ".glb")),
              "shot.toml:5:8: prop.file has a component of 256 characters (limit 255)");
    EXPECT_EQ(first_error(prop("props/" + std::string(296, 'b') + ".glb")),
              "shot.toml:5:8: prop.file has a component of 300 characters (limit 255)");
    // Components of 200 characters joined by '/', the last one filled up to `total` and ending in ".glb".
    auto path_of = [](size_t total) {
        std::string s;
        while (total - s.size() > 200) s += std::string(199, 'd') + "/";
        return s + std::string(total - s.size() - 4, 'e') + ".glb";
    };
    ASSERT_EQ(path_of(4097).size(), 4097u);
    // At the limit (absolute, so the scene folder does not add to it): accepted.
    EXPECT_EQ(first_error(prop("/" + path_of(4095))), "OK");
    EXPECT_EQ(first_error(prop(path_of(4097))),
              "shot.toml:5:8: prop.file is 4097 characters long, more than the 4096-character limit");
    EXPECT_EQ(first_error(kCam + "[output]\npath = \"/" + std::string(300, 'o') + ".exr\"\n"),
              "shot.toml:5:8: output.path has a component of 304 characters (limit 255)");
    const std::string long_out = path_of(5000).substr(0, 4996) + ".exr";
    EXPECT_EQ(first_error(kCam + "[output]\npath = \"" + long_out + "\"\n"),
              "shot.toml:5:8: output.path is 5000 characters long, more than the 4096-character limit");
}

TEST(HostileScenePaths, RelativeOutputThatClimbsOutIsRefusedAbsoluteIsAllowed) {
    EXPECT_EQ(first_error(kCam + "[output]\npath = \"../../x.####.exr\"\n"),
              "shot.toml:5:8: output.path '../../x.####.exr' leaves the scene folder /scenes/shot" + kLeaves);
    EXPECT_EQ(first_error(kCam + "[output]\npath = \"out/../../x.exr\"\n"),
              "shot.toml:5:8: output.path 'out/../../x.exr' leaves the scene folder /scenes/shot" + kLeaves);
    EXPECT_EQ(first_error(kCam + "[output]\npreview_path = \"../p.png\"\n"),
              "shot.toml:5:16: output.preview_path '../p.png' leaves the scene folder /scenes/shot" + kLeaves);
    EXPECT_EQ(first_error(kCam + "[output]\npath = \"out/../renders/x.exr\"\n"), "OK");

    auto s = parse_scene(kCam + "[output]\npath = \"/tmp/renders/x.####.exr\"\n", "shot.toml", "/scenes/shot");
    ASSERT_TRUE(s.ok()) << s.error().str();
    EXPECT_EQ(s->output.path, fs::path("/tmp/renders/x.####.exr"));
    EXPECT_EQ(s->output.preview_path, fs::path("/tmp/renders/x.####.png"));
}

TEST(HostileScenePaths, SetOverrideOfOutputPathFollowsTheSceneFileRule) {
    auto s = parse_scene(kCam, "shot.toml", "/scenes/shot");
    ASSERT_TRUE(s.ok()) << s.error().str();
    auto r = apply_override(*s, "output.path=\"../x.exr\"");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(), "--set output.path=\"../x.exr\": output.path '../x.exr' leaves the scene folder "
                               "/scenes/shot" + kLeaves);
    r = apply_override(*s, "output.preview_path=\"a\\u0000.png\"");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(),
              "--set output.preview_path=\"a\\u0000.png\": output.preview_path 'a\\x00.png' contains a NUL byte");
}

TEST(HostileScenePaths, CliOutputSetterMayPointAnywhereButNotCarryNulOrOverlongNames) {
    auto s = parse_scene(kCam, "shot.toml", "/scenes/shot");
    ASSERT_TRUE(s.ok()) << s.error().str();
    // Relative patterns stay relative to the scene folder; one that climbs out is pinned absolute.
    ASSERT_TRUE(set_output_path(*s, "renders/a.####.exr").ok());
    EXPECT_EQ(s->output.path, fs::path("renders/a.####.exr"));
    auto r = set_output_path(*s, "../../renders/b.####.exr");
    ASSERT_TRUE(r.ok()) << r.error().str();
    EXPECT_EQ(s->output.path, fs::path("/renders/b.####.exr"));
    EXPECT_EQ(s->output.preview_path, fs::path("/renders/b.####.png"));
    ASSERT_TRUE(set_output_path(*s, "/elsewhere/c.exr").ok());
    EXPECT_EQ(s->output.path, fs::path("/elsewhere/c.exr"));

    r = set_output_path(*s, std::string("out/a\0b.exr", 11));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(), "--set output.path=\"out/a\\u0000b.exr\": output.path 'out/a\\x00b.exr' contains a NUL byte");
    r = set_output_path(*s, std::string(256, 'n') + ".exr");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(), "--set output.path=\"" + std::string(256, 'n') +
                                   ".exr\": output.path has a component of 260 characters (limit 255)");
    EXPECT_EQ(s->output.path, fs::path("/elsewhere/c.exr"));  // unchanged by the failed calls
}

}  // namespace
