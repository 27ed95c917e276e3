// foldvr walk PROJECT --out DIR: a walkthrough along M, conventional beside redirected frames, with top views.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/progress_bar.h"
#include "cli/redirection_session.h"
#include "foldvr/atomic_file.h"
#include "foldvr/errors.h"
#include "foldvr/walkthrough.h"

namespace foldvr::cli {
namespace {

const char* kHelp =
    "usage: foldvr walk PROJECT --out DIR [--frames N] [--size WxH]\n"
    "  Walks a path that visits every quad of the navigation mesh at the project's walking speed and writes N\n"
    "  frames sampled evenly along it (default 8) as DIR/frame_NNNN.png: the conventional frame (virtual camera,\n"
    "  original scene), the redirected frame (physical camera, mapped scene) with refinement and without it, and\n"
    "  the top views of M (virtual position) and P (physical position). Also writes DIR/walk.csv with every\n"
    "  frame's time, virtual and physical pose and quad. --size is per view (default 320x240).\n";

}  // namespace

int runWalk(int argc, char** argv) {
    Arguments args(argc, argv, 1, {{"help", false}, {"out", true}, {"frames", true}, {"size", true}});
    if (args.flag("help")) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    if (args.positional().size() != 1) throw UsageError("walk needs exactly one PROJECT");
    const std::string out = args.required("out");
    const auto [width, height] = args.size("size").value_or(std::make_pair(320, 240));
    const double n = args.number("frames").value_or(8);
    if (n < 1 || n > 100000 || n != std::floor(n)) throw UsageError("--frames must be a whole number from 1 to 100000");

    ConsoleContext context;
    RedirectionSession session(args.positional()[0], context);
    const auto frames = walkPath(session.navmesh(), session.map(), coveringPath(session.navmesh()), session.project().walk.speed,
                                 session.project().walk.frameRate);
    if (frames.empty()) throw InputError(session.project().file, "the walkthrough path is empty");
    std::filesystem::create_directories(out);
    std::string csv = "frame,time_s,virtual_x,virtual_z,virtual_yaw_deg,physical_x,physical_z,physical_yaw_deg,quad\n";
    for (size_t i = 0; i < frames.size(); ++i) {
        const WalkFrame& f = frames[i];
        char line[256];
        std::snprintf(line, sizeof line, "%zu,%.4f,%.5f,%.5f,%.3f,%.5f,%.5f,%.3f,%d\n", i, f.time, f.virtualPosition.x, f.virtualPosition.y,
                      f.virtualYawDegrees, f.physicalPosition.x, f.physicalPosition.y, f.physicalYawDegrees, f.quad);
        csv += line;
    }
    writeFileAtomically(out + "/walk.csv", csv);
    const size_t count = std::min(frames.size(), size_t(n));
    ProgressBar progress("frames");
    for (size_t k = 0; k < count; ++k) {
        const size_t i = count == 1 ? 0 : k * (frames.size() - 1) / (count - 1);
        const WalkFrame& f = frames[i];
        const RenderedFrame conventional = session.conventional(f.virtualPosition, f.virtualYawDegrees, width, height);
        const RenderedFrame refined = session.redirected(f.physicalPosition, f.physicalYawDegrees, f.quad, f.virtualPosition, true, width, height);
        const RenderedFrame global = session.redirected(f.physicalPosition, f.physicalYawDegrees, f.quad, f.virtualPosition, false, width, height);
        const ImageRGBA8 tops = session.topViews(f.virtualPosition, f.physicalPosition, height);
        char name[64];
        std::snprintf(name, sizeof name, "/frame_%04zu.png", k);
        writePng(out + name, sideBySide({&conventional.colour, &refined.colour, &global.colour, &tops}));
        progress.update(k + 1, count);
    }
    progress.finish();
    std::printf("walked %zu frames (%.1f s, %.1f m); wrote %zu of them and walk.csv to %s/\n", frames.size(), frames.back().time,
                frames.back().time * session.project().walk.speed, count, out.c_str());
    return 0;
}

}  // namespace foldvr::cli
