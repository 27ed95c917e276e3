// foldvr play PKG --scene SCENE --out DIR: the walkthrough of a package, from the package and its scene alone.
#include <cmath>
#include <cstdio>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/walkthrough_frames.h"
#include "foldvr/runtime/errors.h"
#include "services/redirection_session.h"

namespace foldvr::cli {
namespace {

const char* kHelp =
    "usage: foldvr play PKG --scene SCENE --out DIR [--frames N] [--size WxH] [--route cover|middle] [--steer]\n"
    "  Plays the package PKG (from `foldvr export`) on SCENE, the glTF it was baked on (refused when its\n"
    "  fingerprint differs), and writes what `foldvr walk` writes for the project it came from: N frames (default\n"
    "  8) along a path that visits every quad, conventional beside redirected with and without refinement and the\n"
    "  top views, as DIR/frame_NNNN.png, and DIR/walk.csv. --size is per view (default 320x240). --route and --steer as\n"
    "  for foldvr walk.\n";

}  // namespace

int runPlay(int argc, char** argv) {
    const std::optional<Arguments> parsed =
        parseSubcommand(argc, argv, "play", "PKG", {{"scene", true}, {"out", true}, {"frames", true},
                        {"size", true}, {"route", true}, {"steer", false}}, kHelp);
    if (!parsed) return 0;
    const Arguments& args = *parsed;
    const std::string scene = args.required("scene"), out = args.required("out");
    const auto [width, height] = args.size("size").value_or(std::make_pair(320, 240));
    const double n = args.number("frames").value_or(8);
    if (n < 1 || n > 100000 || n != std::floor(n)) throw UsageError("--frames must be a whole number from 1 to 100000");
    ConsoleContext context;
    services::RedirectionSession session(args.positional()[0], scene, context);
    writeWalkthrough(session, out, size_t(n), width, height, parseWalkRoute(args.value("route").value_or("cover")),
                     args.flag("steer") ? WalkVisitor::Steered : WalkVisitor::OnRoute);
    return 0;
}

}  // namespace foldvr::cli
