// foldvr [PROJECT] / foldvr editor [PROJECT] [--screenshot F.png] [--frames N] [--size WxH]
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "gui/editor_app.h"

namespace foldvr::cli {

int runEditor(int argc, char** argv) {
    static const char* const kHelp =
        "usage: foldvr [editor] [PROJECT] [--size WxH] [--screenshot F.png [--frames N]] [--autosave SECONDS]\n"
        "  Opens the editor window. --screenshot draws N frames (default 3), saves the window and quits;\n"
        "  with --frames 0 it waits for F12 instead (for scripted sessions under Xvfb, e.g. with xdotool).\n"
        "  --autosave: seconds between autosaves of unsaved edits (default 30, at least 0.5).\n"
        "  --frame-stats: print frame times on exit (median, 95th percentile, worst), also for the frames\n"
        "  drawn while a bake or fold ran in the background.\n";
    const std::optional<Arguments> parsed = parseSubcommand(argc, argv, "editor", "PROJECT",
                                                            {{"screenshot", true}, {"frames", true}, {"size", true}, {"autosave", true}, {"frame-stats", false}},
                                                            kHelp, PositionalCount{0, 1});
    if (!parsed) return 0;
    const Arguments& args = *parsed;
    gui::EditorOptions options;
    if (!args.positional().empty()) options.projectPath = args.positional()[0];
    options.screenshotPath = args.value("screenshot").value_or("");
    if (auto n = args.number("frames")) {
        if (*n < 0 || *n > 10000 || *n != std::floor(*n)) throw UsageError("--frames must be a whole number from 0 to 10000");
        options.frames = int(*n);
    }
    if (auto a = args.number("autosave")) {
        if (!(*a >= 0.5 && *a <= 86400)) throw UsageError("--autosave must be from 0.5 to 86400 seconds");
        options.autosaveSeconds = *a;
    }
    options.frameStatistics = args.flag("frame-stats");
    if (auto s = args.size("size")) std::tie(options.width, options.height) = *s;
    return gui::runEditorApp(options);
}

}  // namespace foldvr::cli
