// foldvr export PROJECT --out PKG [--update]: the project's redirection package for the runtime library.
#include <cstdio>
#include <string>
#include <vector>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/progress_bar.h"
#include "cli/stage_runs.h"
#include "cli/walkthrough_frames.h"
#include "foldvr/core/evaluation/evaluation.h"
#include "foldvr/core/metrics/walking_gain.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/redirection/package_export.h"
#include "foldvr/core/redirection/steered_walk.h"
#include "foldvr/core/redirection/walkthrough.h"
#include "services/redirection_session.h"

namespace foldvr::cli {
namespace {

const char* kHelp =
    "usage: foldvr export PROJECT --out PKG [--update] [--no-check]\n"
    "  Writes the redirection package PKG (docs/formats.md \"Package\"): the manifest, M and M', the feature buffer,\n"
    "  the baked atlas layer f and the scene's atlas coordinates and home quads, for the runtime library and\n"
    "  `foldvr play`. Refuses a project whose bake or folding is missing or stale, unless --update, which runs\n"
    "  `foldvr bake` and `foldvr fold` first where needed. PKG is written atomically.\n"
    "  Then plays 12 frames of its covering walk from the package and prints what the visitor sees (holes, ghosts,\n"
    "  SSIM; docs/method.md), and walks a visitor who steers along the middle walk through the package's tracker,\n"
    "  printing the share of the metres walked in the room with a gain inside 0.86-1.26 (docs/method.md \"The\n"
    "  steered walk\"); it warns when either goal is missed; --no-check skips both.\n";

// Runs another subcommand in this process, as `foldvr NAME PROJECT` would.
// Frames of the covering walk the export check scores: a dozen poses spread over the walk, a few seconds.
constexpr size_t kCheckFrames = 12;
// Of the metres a steering visitor walks in the room, the share that should have a gain inside the thresholds.
constexpr double kWalkingGoalFraction = 0.9;

}  // namespace

int runExport(int argc, char** argv) {
    const std::optional<Arguments> parsed =
        parseSubcommand(argc, argv, "export", "PROJECT", {{"out", true}, {"update", false}, {"no-check", false}},
                        kHelp);
    if (!parsed) return 0;
    const Arguments& args = *parsed;
    const std::string out = args.required("out");
    const std::string projectPath = args.positional()[0];
    const Project project = loadProject(projectPath);
    StageConsole context;
    if (args.flag("update")) {
        InterruptGuard interrupt;  // Ctrl-C stops the bake or fold between steps, leaving the previous results
        bakeIfStale(project, context);
        foldIfStale(project, context);
    }
    const size_t bytes = exportPackage(project, ExportOptions{out}, context);
    context.done();
    std::printf("exported %s (%.1f MB)\n", out.c_str(), double(bytes) / 1e6);
    std::fflush(stdout);
    if (args.flag("no-check")) return 0;
    // What a visitor of this package sees, from the package itself, on frames of its covering walk: a warning
    // (not a failure) when the goal is missed, so the designer knows before handing it over.
    const services::RedirectionSession session(out, project.scenePath(), context);
    const std::vector<WalkFrame> frames =
        sampleFrames(walkPath(session.navmesh(), session.map(), coveringPath(session.navmesh()), session.settings().walk.speed,
                              session.settings().walk.frameRate),
                     kCheckFrames);
    const VisitorSummary visitor = services::scoreVisitorWalk(session, frames, 320, 240);
    std::printf("the package's walk, %zu frames at draw radius %.1f m: holes %.1f / %.1f / %.1f %%, ghosts %.1f / %.1f / %.1f %% "
                "(median / p90 / worst), SSIM median %.3f\n",
                visitor.frames, session.settings().render.geodesicRadius, 100 * visitor.holes.median, 100 * visitor.holes.p90,
                100 * visitor.holes.worst, 100 * visitor.ghosts.median, 100 * visitor.ghosts.p90, 100 * visitor.ghosts.worst,
                visitor.ssim.median);
    std::fflush(stdout);  // before the warnings on stderr
    for (const std::string& miss : visitorGoalMisses(visitor)) context.warn("the visitor's view misses the goal: " + miss);
    // And the walk a visitor steers along the middle of M, tracked by the package's tracker: how much of what they
    // walk in the room has a translation gain inside the thresholds (the goal: 90 % of it).
    const std::vector<glm::dvec2> middle = middleWalk(session.navmesh());
    const EvaluationParameters thresholds;  // Steinicke et al. 2010's
    const SteeredWalkSummary steered =
        summariseSteeredWalk(steerAlong(session.navmesh(), session.map(), middle, session.settings().walk.speed,
                                        session.settings().walk.frameRate, seenViewYaw(session)),
                             middle, thresholds);
    std::printf("a visitor steering along the middle walk: %.1f m in the scene for %.1f m in the room, %.1f %% of the room's metres "
                "with a gain in [%.2f, %.2f] (median %.2f)\n",
                steered.virtualLength, steered.physicalLength, 100 * steered.insideFraction, thresholds.gainLow, thresholds.gainHigh,
                steered.gainMedian);
    std::fflush(stdout);
    if (steered.insideFraction < kWalkingGoalFraction) {
        char miss[200];
        std::snprintf(miss, sizeof miss, "%.1f %% of the room's metres with a gain inside the thresholds (goal: %.0f %%)",
                      100 * steered.insideFraction, 100 * kWalkingGoalFraction);
        context.warn(std::string("the visitor's walk misses the goal: ") + miss +
                     "; `foldvr info` says whether M is paths or a floor that can only shrink");
    }
    return 0;
}

}  // namespace foldvr::cli
