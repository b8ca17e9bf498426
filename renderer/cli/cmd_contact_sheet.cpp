// renderer/cli/cmd_contact_sheet.cpp — `md3render contact-sheet 'out/shot.####.exr' [--frames 1-48] --out
// sheet.png`: one PNG grid of the frames' thumbnails (missing frames become red tiles).
#include <iostream>

#include "renderer/cli/command_registry.h"
#include "renderer/farm/farm_paths.h"
#include "renderer/farm/frame_pattern.h"
#include "renderer/farm/frame_range.h"
#include "renderer/output/contact_sheet.h"

namespace md3r::cli {

namespace {

struct SheetArgs {
    std::string pattern, frames, out;
    int thumb_width = 160, columns = 6;
};

int run_contact_sheet(const SheetArgs& a) {
    if (!pattern_has_frame(a.pattern)) {
        std::cerr << "md3render contact-sheet: '" << a.pattern << "' has no frame number (#### or %04d)\n";
        return kExitUsage;
    }
    std::vector<int> frames;
    if (!a.frames.empty()) {
        auto f = parse_frame_spec(a.frames);
        if (!f) { std::cerr << "md3render contact-sheet: " << f.error().str() << "\n"; return kExitUsage; }
        frames = *f;
    } else {
        frames = frames_on_disk(a.pattern);
        if (frames.empty()) { std::cerr << "md3render contact-sheet: no file matches '" << a.pattern << "'\n"; return kExitUsage; }
    }
    std::vector<std::pair<int, std::filesystem::path>> items;
    for (int f : frames) items.emplace_back(f, *expand_frame_pattern(a.pattern, f));
    auto r = write_contact_sheet(items, a.out, a.thumb_width, a.columns);
    if (!r) { std::cerr << "md3render contact-sheet: " << r.error().str() << "\n"; return kExitRenderError; }
    std::cout << "wrote " << a.out << " (" << items.size() << " frames)" << std::endl;
    return kExitOk;
}

}  // namespace

void add_contact_sheet_command(CLI::App& root, std::vector<Command>& out) {
    auto args = std::make_shared<SheetArgs>();
    CLI::App* app = root.add_subcommand("contact-sheet", "PNG grid of frame thumbnails from an output pattern");
    app->add_option("pattern", args->pattern, "Frame pattern, e.g. 'out/shot.####.exr'")->required();
    app->add_option("--frames", args->frames, "Frame spec (default: every matching file on disk)");
    app->add_option("--out", args->out, "Output PNG")->required();
    app->add_option("--thumb-width", args->thumb_width, "Thumbnail width in pixels")->check(CLI::Range(8, 4096));
    app->add_option("--columns", args->columns, "Thumbnails per row")->check(CLI::Range(1, 256));
    out.push_back({app, [args] { return run_contact_sheet(*args); }});
}

}  // namespace md3r::cli
