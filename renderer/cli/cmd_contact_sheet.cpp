// renderer/cli/cmd_contact_sheet.cpp — `md3render contact-sheet 'out/shot.####.exr' [--frames 1-48]
// [--backdrop grey|black|checker|#rrggbb] [--view standard|filmic] --out sheet.png`: one PNG grid of
// the frames' thumbnails, labelled (missing frames become red tiles).
#include <iostream>

#include "loaders/image/image_reader.h"
#include "renderer/cli/command_registry.h"
#include "renderer/farm/farm_paths.h"
#include "renderer/farm/frame_pattern.h"
#include "renderer/farm/frame_range.h"
#include "renderer/output/contact_sheet.h"

namespace md3r::cli {

namespace {

struct SheetArgs {
    std::string pattern, frames, out, backdrop = "grey", view = "standard";
    int thumb_width = 160, columns = 6;
};

// "grey" (the previews' 18 %), "black", "checker" or an sRGB "#rrggbb" → the sheet's backdrop.
bool parse_backdrop(const std::string& s, ContactSheetOptions& o) {
    if (s == "grey" || s == "gray") { o.backdrop = vec3(0.18f); return true; }
    if (s == "black") { o.backdrop = vec3(0.0f); return true; }
    if (s == "checker") { o.checker = true; return true; }
    if (s.size() != 7 || s[0] != '#' || s.find_first_not_of("0123456789abcdefABCDEF", 1) != std::string::npos) return false;
    for (int c = 0; c < 3; ++c) {
        o.backdrop[c] = srgb_to_linear(static_cast<float>(std::stoi(s.substr(1 + 2 * c, 2), nullptr, 16)) / 255.0f);
    }
    return true;
}

int run_contact_sheet(const SheetArgs& a) {
    ContactSheetOptions opt;
    opt.thumb_width = a.thumb_width;
    opt.columns = a.columns;
    if (!parse_backdrop(a.backdrop, opt)) {
        std::cerr << "md3render contact-sheet: --backdrop '" << a.backdrop << "': expected grey, black, checker or #rrggbb\n";
        return kExitUsage;
    }
    opt.view = *parse_view(a.view);  // CLI11 checked the name
    if (!pattern_has_frame(a.pattern)) {
        std::cerr << "md3render contact-sheet: '" << a.pattern << "' has no frame number (#### or %04d)\n";
        return kExitUsage;
    }
    auto requested = requested_frames(a.frames, a.pattern);
    if (!requested) { std::cerr << "md3render contact-sheet: " << requested.error().str() << "\n"; return kExitUsage; }
    const std::vector<int> frames = std::move(*requested);
    std::vector<std::pair<int, std::filesystem::path>> items;
    for (int f : frames) items.emplace_back(f, *expand_frame_pattern(a.pattern, f));
    auto r = write_contact_sheet(items, a.out, opt);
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
    app->add_option("--backdrop", args->backdrop,
                    "What transparent frames (shadow catcher) show over: grey (default), black, checker, #rrggbb");
    app->add_option("--view", args->view, "View transform of EXR frames: standard (default) or filmic")
        ->check(CLI::IsMember({"standard", "filmic"}));
    out.push_back({app, [args] { return run_contact_sheet(*args); }});
}

}  // namespace md3r::cli
