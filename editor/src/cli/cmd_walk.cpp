// foldvr walk PROJECT --out DIR: a walkthrough along M, conventional beside redirected frames, with top views.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/walkthrough_frames.h"
#include "foldvr/runtime/errors.h"
#include "services/redirection_session.h"

namespace foldvr::cli {
namespace {

const char* kHelp =
    "usage: foldvr walk PROJECT --out DIR [--frames N] [--size WxH] [--route cover|middle] [--steer]\n"
    "  Walks a path that visits every quad of the navigation mesh at the project's walking speed and writes N\n"
    "  frames sampled evenly along it (default 8) as DIR/frame_NNNN.png: the conventional frame (virtual camera,\n"
    "  original scene), the redirected frame (physical camera, mapped scene) with refinement and without it, and\n"
    "  the top views of M (virtual position) and P (physical position). Also writes DIR/walk.csv with every\n"
    "  frame's time, virtual and physical pose and quad. --size is per view (default 320x240).\n"
    "  --route middle walks the middle of M instead (its skeleton, depth-first: where visitors keep to).\n"
    "  --steer: the visitor walks the room and steers toward the route by what they see, turning at most 180 deg/s,\n"
    "  tracked back onto M as an engine tracks them, instead of being put on the route (docs/method.md \"The steered walk\").\n";

}  // namespace

int runWalk(int argc, char** argv) {
    const std::optional<Arguments> parsed =
        parseSubcommand(argc, argv, "walk", "PROJECT", {{"out", true}, {"frames", true}, {"size", true},
                        {"route", true}, {"steer", false}}, kHelp);
    if (!parsed) return 0;
    const Arguments& args = *parsed;
    const std::string out = args.required("out");
    const auto [width, height] = args.size("size").value_or(std::make_pair(320, 240));
    const double n = args.number("frames").value_or(8);
    if (n < 1 || n > 100000 || n != std::floor(n)) throw UsageError("--frames must be a whole number from 1 to 100000");

    ConsoleContext context;
    services::RedirectionSession session(args.positional()[0], context);
    writeWalkthrough(session, out, size_t(n), width, height, parseWalkRoute(args.value("route").value_or("cover")),
                     args.flag("steer") ? WalkVisitor::Steered : WalkVisitor::OnRoute);
    return 0;
}

}  // namespace foldvr::cli
