// foldvr fold PROJECT: Step 2, the mass-spring folding of the navigation mesh into the physical space.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/progress_bar.h"
#include "foldvr/core/features/feature_map_io.h"
#include "foldvr/core/fold/fold_stage.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/project/room_fit.h"
#include "foldvr/core/scene/gltf_loader.h"
#include "foldvr/core/scene/plan_canvas.h"
#include "foldvr/runtime/errors.h"

namespace foldvr::cli {
namespace {

const char* kHelp =
    "usage: foldvr fold PROJECT [--method mass-spring|isometric] [--no-feature-guidance] [--animate DIR]\n"
    "  States M's area against P's and the gain a shrink into P would give, then folds with --method, by default\n"
    "  the project's (isometric when fold.keep_walking_length is on, as for projects of paths; else mass-spring).\n"
    "  Computes the sensitivity of every mass from the baked feature map, folds the navigation mesh into the\n"
    "  physical space with and without feature guidance, and writes PROJECT.d/folded_navmesh.obj (M' of the\n"
    "  feature-guided run, or of the unguided one with --no-feature-guidance) and PROJECT.d/fold.json.\n"
    "  Prints the path-distortion summary (the paper's Table 1) for both runs.\n"
    "  --method isometric folds with the SAM-style isometric baseline instead of the mass-spring system (a\n"
    "  re-implementation; feature guidance then weights each quad's distortion by its sensitivity level).\n"

    "  --animate DIR writes top-view PNG frames of the chosen run as it folds (masses coloured by level, P drawn;\n"
    "  mass-spring only).\n";

void writeAnimation(const std::string& dir, const FoldStageResult& result, const Project& project) {
    std::filesystem::create_directories(dir);
    const FoldRun& run = result.chosen();
    MassSpringSystem system = result.system;
    if (!result.featureGuidance) std::fill(system.levels.begin(), system.levels.end(), 0);
    FoldSolver solver(system, project.space, project.fold, run.report.stiffness);
    glm::dvec2 lo(INFINITY), hi(-INFINITY);
    for (const glm::dvec2& p : solver.positions()) lo = glm::min(lo, p), hi = glm::max(hi, p);
    for (const glm::dvec2& c : project.space.corners()) lo = glm::min(lo, c), hi = glm::max(hi, c);
    constexpr size_t kMaxFrames = 200;  // enough to watch the folding, few enough to browse
    const size_t every = std::max<size_t>(1, (run.report.iterations + kMaxFrames - 1) / kMaxFrames);
    size_t frame = 0;
    for (size_t step = 0;; ++step) {
        if (step % every == 0 || solver.finished()) {
            PlanCanvas canvas(lo - 0.5, hi + 0.5, 720);
            const auto corners = project.space.corners();
            canvas.polygon({corners.begin(), corners.end()}, {255, 255, 255, 255}, 2);
            for (const auto& s : system.springs) canvas.line(solver.positions()[s[0]], solver.positions()[s[1]], {110, 110, 120, 255});
            for (size_t m = 0; m < system.massCount(); ++m) canvas.disc(solver.positions()[m], 2, levelColour(system.levels[m]));
            char label[128];
            std::snprintf(label, sizeof label, "k %.3g  step %zu  energy %.4g", solver.stiffness(), solver.iterations(), solver.energy());
            canvas.text({12, 24}, label, {230, 230, 230, 255});
            char name[64];
            std::snprintf(name, sizeof name, "/frame_%04zu.png", frame++);
            writePng(dir + name, canvas.image());
        }
        if (solver.finished()) break;
        solver.step();
    }
    std::printf("wrote %zu animation frames to %s/\n", frame, dir.c_str());
}

}  // namespace

int runFold(int argc, char** argv) {
    const std::optional<Arguments> parsed =
        parseSubcommand(argc, argv, "fold", "PROJECT", {{"no-feature-guidance", false}, {"animate", true},
                        {"method", true}, {"verbose", false}}, kHelp);
    if (!parsed) return 0;
    const Arguments& args = *parsed;
    const Project project = loadProject(args.positional()[0]);
    for (const std::string& note : project.migrationNotes) std::fprintf(stderr, "note: %s: %s\n", project.file.c_str(), note.c_str());
    FoldMethod method = projectFoldMethod(project.fold);
    if (auto name = args.value("method")) {
        if (*name != toString(FoldMethod::MassSpring) && *name != toString(FoldMethod::Isometric))
            throw UsageError("--method must be mass-spring or isometric, not '" + *name + "'");
        method = parseFoldMethod(*name);
    }
    if (method != FoldMethod::MassSpring && args.value("animate")) throw UsageError("--animate is for the mass-spring method");
    {
        const NavMesh navmesh = NavMesh::load(project.navmeshPath());
        std::printf("%s\n", describeRoomFit(estimateRoomFit(navmesh, project.space, project.evaluation),
                                            project.evaluation).c_str());
        std::printf("folding with the %s method%s\n", toString(method),
                    args.value("method") ? "" : " (the project's fold.keep_walking_length)");
    }
    StageConsole context;
    InterruptGuard interrupt;
    const FoldStageResult result = foldProject(project, FoldOptions{!args.flag("no-feature-guidance"), method}, context);
    context.done();
    const FoldRun& run = result.chosen();
    std::printf("%zu masses, %zu springs, %zu spring pairs; sensitivity %.2f s; solver %.2f s with FG (k %.3g, %zu iterations), "
                "%.2f s without (k %.3g, %zu iterations)\n",
                result.system.massCount(), result.system.springs.size(), result.system.pairs.size(), result.sensitivitySeconds,
                result.withGuidance.solverSeconds, result.withGuidance.report.stiffness, result.withGuidance.report.iterations,
                result.withoutGuidance.solverSeconds, result.withoutGuidance.report.stiffness, result.withoutGuidance.report.iterations);
    std::printf("%s", formatFoldSummary(result).c_str());
    // Overlaps of M' show only where the scene is drawn mapped into P; the rigid view draws it as it is.
    if (const FoldOverlaps& o = result.chosen().overlaps; o.nearOverlaps > 0 && !project.render.rigidView) {
        std::fflush(stdout);
        char line[256];
        std::snprintf(line, sizeof line,
                      "%zu pairs of quads closer than the draw radius (%.1f m) along M overlap in P (R* = %.2f m): "
                      "the visitor can see another part of the scene through the one they are in",
                      o.nearOverlaps, project.render.geodesicRadius, o.safeRadius);
        context.warn(line);
    }
    if (!run.report.fitted)
        throw InputError(project.file, "the navigation mesh does not fit the " + std::to_string(project.space.width) + " x " +
                                           std::to_string(project.space.depth) + " m physical space: " + run.report.problem);
    const DerivedResults results(project);
    std::printf("wrote %s and %s\n", results.pathOf("folded_navmesh.obj").c_str(), results.pathOf("fold.json").c_str());
    if (!run.folded.flippedQuads.empty())
        std::printf("warning: %zu quad(s) of M' are flipped (first: face %d)\n", run.folded.flippedQuads.size(), run.folded.flippedQuads[0] + 1);
    if (auto dir = args.value("animate")) writeAnimation(*dir, result, project);
    return 0;
}

}  // namespace foldvr::cli
