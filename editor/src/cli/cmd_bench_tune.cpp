// foldvr bench tune PROJECT: the tune loop's times (docs/method.md "Tune and see"): from a TuneSession of the
// project, a change of the weights (to a new f, S_i and folding), of the sensitivity exponent and of the room (to a
// new folding), each recomputed from the current result, and the same edited project folded from M as `foldvr fold`
// does, for the quality the warm start keeps.
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "foldvr/core/authoring/tune_session.h"
#include "foldvr/core/fold/fold_stage.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/project.h"

namespace foldvr::cli {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string recomputed(const TuneSession::Update& u) {
    std::string out;
    for (const auto& [done, name] : {std::pair{u.recombined, "f"}, {u.sensitivity, "S_i"}, {u.guided, "guided run"}, {u.unguided, "unguided run"}})
        if (done) out += (out.empty() ? "" : ", ") + std::string(name);
    return out.empty() ? "figures only" : out;
}

void printRun(const char* label, const FoldRun& run) {
    std::printf("      %-24s %s, %4zu steps, avg angle change %6.3f deg, springs inside the gain thresholds %5.1f %%, "
                "middle walk inside %5.1f %%\n",
                label, run.report.fitted ? "fitted" : "NOT FITTED", run.report.iterations, run.distortion.all.average,
                100.0 * run.distortion.gainInsideThresholds, 100.0 * run.middleWalk.insideFraction);
    if (!run.report.fitted) std::printf("      %-24s %s\n", "", run.report.problem.c_str());
}

}  // namespace

int runBenchTune(const std::string& projectPath) {
    const Project original = loadProject(projectPath);
    RecordingContext context;
    auto start = Clock::now();
    TuneSession session(original, context);
    std::printf("bench tune: %s (%zu masses, %s)\n", original.file.c_str(), session.result().system.massCount(),
                toString(session.result().method));
    std::printf("  session start (scene, mesh, atlas, kept terms, f, S_i, both runs from M): %.2f s\n", secondsSince(start));

    struct Edit {
        const char* name;
        double goalSeconds;
        std::function<void(Project&)> apply;
    };
    const std::vector<Edit> edits = {
        {"weights w1 + 0.2, w4 + 0.1", 3.0, [](Project& p) { p.bake.salienceWeight += 0.2, p.bake.lineWeight += 0.1; }},
        {"weights back", 3.0, [](Project& p) { p.bake.salienceWeight -= 0.2, p.bake.lineWeight -= 0.1; }},
        {"sensitivity exponent a + 0.25", 0.5, [](Project& p) { p.fold.sensitivityExponent += 0.25; }},
        {"room 0.2 m wider", 0.5, [](Project& p) { p.space.width += 0.2; }},
        {"room turned 5 degrees", 0.5, [](Project& p) { p.space.rotationDegrees += 5.0; }},
    };
    for (const Edit& edit : edits) {
        Project edited = session.project();
        edit.apply(edited);
        const TuneSession::Update u = session.retune(edited, context);
        std::printf("  %-30s %6.2f s (goal %.1f s: %s)  recomputed %s: combine %.2f s, S_i %.2f s, fold %.2f s\n", edit.name,
                    u.totalSeconds, edit.goalSeconds, u.totalSeconds <= edit.goalSeconds ? "met" : "MISSED", recomputed(u).c_str(),
                    u.combineSeconds, u.sensitivitySeconds, u.foldSeconds);
        printRun("guided, from the last", session.result().withGuidance);
        if (u.unguided) printRun("unguided, from the last", session.result().withoutGuidance);
        // The same project folded from M, as foldvr fold would (quality of the warm start; not part of the loop).
        start = Clock::now();
        TuneSession cold(edited, context);
        printRun("guided, from M", cold.result().withGuidance);
        std::printf("      (from M: %.2f s for the session, both runs)\n", secondsSince(start));
    }
    return 0;
}

}  // namespace foldvr::cli
