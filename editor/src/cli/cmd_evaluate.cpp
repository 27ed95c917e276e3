// foldvr evaluate PROJECT... --out DIR: the paper's distortion tables with and without feature guidance
// (docs/evaluation.md), running the stale stages first, and a report with figures.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

#include "cli/arguments.h"
#include "cli/cmd_evaluate_figures.h"
#include "cli/commands.h"
#include "cli/progress_bar.h"
#include "cli/stage_runs.h"
#include "foldvr/core/evaluation/evaluate_project.h"
#include "foldvr/core/evaluation/evaluation.h"
#include "foldvr/core/evaluation/evaluation_methods.h"
#include "foldvr/core/evaluation/evaluation_report.h"
#include "foldvr/core/project/atomic_file.h"
#include "foldvr/core/project/context.h"
#include "foldvr/render/gl_context.h"
#include "foldvr/runtime/errors.h"
#include "services/redirection_session.h"

namespace foldvr::cli {
namespace {

const char* kHelp =
    "usage: foldvr evaluate PROJECT... --out DIR [--frames N] [--size WxH] [--no-report] [--no-baselines]\n"
    "  Measures the folding of each project with and without feature guidance: path distortion (Table 1),\n"
    "  delta_g of the scene triangles (Table 2), delta_n of the navigation mesh (Table 4), delta_v along a\n"
    "  walkthrough with and without refinement (Table 5) and the walking distortion. Runs the bake and the fold\n"
    "  first when they are missing or stale. Writes DIR/metrics.json and DIR/report.html (with its PNG figures).\n"
    "  With several projects: DIR/NAME/ per project, and DIR/comparison.md and DIR/comparison.json with one row\n"
    "  per project; a project that fails is reported and left out (exit code 1).\n"
    "  Also compares the methods on the same scene and walk: mass-spring with and without FG, the isometric\n"
    "  (SAM-style) baseline with and without feature weights (kept in PROJECT.d/evaluation_foldings_isometric.json)\n"
    "  and Steer-to-Center (metrics.json \"methods\", report.html; times in DIR/timings.json).\n"
    "  --frames N   walkthrough frames for delta_v (default 16)\n"
    "  --size WxH   the frame size delta_v is measured in (default 320x240)\n"
    "  --no-report  metrics only\n"
    "  --no-baselines  the mass-spring tables only (no isometric folding, no S2C, no timings.json)\n"
    "  Every folding is also scored for what the visitor sees on the delta_v frames (holes, ghosts, cut-off and\n"
    "  SSIM, as foldvr walk does; metrics.json \"visitor\").\n";

struct Settings {
    EvaluateOptions evaluate;  // but the folder and the hooks, set per project
    bool report = true;
};

// The GL-bound pieces of the evaluate stage: the bake as `foldvr bake` runs it, the visitor's frames through a
// redirection session over each folding, the report's figures on a headless context; and the console's lines.
EvaluateHooks consoleHooks(const Settings& settings, StageConsole& console) {
    EvaluateHooks hooks;
    hooks.bakeIfStale = [&console](const Project& project, Context&) { bakeIfStale(project, console); };
    const ViewDistortionOptions view = settings.evaluate.evaluation.view;
    // Every folding's session renders the same conventional and drawn frames: rendered once (RedirectionSession).
    auto shared = std::make_shared<services::RedirectionSession::SharedFrames>();
    // The redirected scenes, kept after the scores for the figures' frames of the same foldings (seconds each).
    auto built = settings.report ? std::make_shared<BuiltRedirectedScenes>() : nullptr;
    hooks.scoreVisitor = [view, shared, built](const Project& project, const Scene& scene, const NavMesh& navmesh, const Folding& run,
                                               RedirectedScene&& redirected, const std::vector<WalkFrame>& frames, VisitorRequest request) {
        const services::SessionSettings sessionSettings{project.file, project.render, project.walk, project.bake.eyeHeight, project.space.corners()};
        auto owned = std::make_unique<services::RedirectionSession>(sessionSettings, scene, navmesh, run.vertices, run.masses,
                                                                    std::move(redirected));
        services::RedirectionSession& session = *owned;
        session.shareFrames(shared);
        VisitorScores scores{services::scoreVisitorWalk(session, frames, view.width, view.height), std::nullopt};
        if (project.render.rigidView) {
            session.setRigidView(false);
            scores.mappedRendering = services::scoreVisitorWalk(session, frames, view.width, view.height);
        }
        if (request.paperRendering &&
            (project.render.rigidView || project.render.occlusionAlongMesh || project.render.shownFacesOnly || project.render.homesPerFrame)) {
            session.setVisibility(false, false, false);
            scores.paperRendering = services::scoreVisitorWalk(session, frames, view.width, view.height);
        }
        if (built && request.inFigures) built->keep(run, services::RedirectionSession::releaseRedirectedScene(std::move(owned)));
        return scores;
    };
    if (settings.report)
        hooks.figures = [built](const EvaluationInputs& inputs, const std::string& folder, Context& context) {
            auto gl = createHeadlessContext();
            return writeEvaluationFigures(inputs, folder, context, *built);
        };
    hooks.announce = [&console](const std::string& line) {
        console.done();
        if (line.empty()) return;
        std::printf("%s\n", line.c_str());
        std::fflush(stdout);
    };
    return hooks;
}

EvaluationResult evaluate(const std::string& projectPath, const std::string& folder, const Settings& settings) {
    StageConsole console;
    EvaluateOptions options = settings.evaluate;
    options.folder = folder;
    options.hooks = consoleHooks(settings, console);
    return evaluateProject(loadProject(projectPath), options, console);
}

void printSummary(const EvaluationResult& r) {
    const RunMetrics &w = r.withGuidance, &o = r.withoutGuidance;
    std::printf("%s                               with FG   without FG   red.\n", r.name.c_str());
    auto line = [](const char* name, double a, double b) { std::printf("  %-36s %9.3f %11.3f %6.1f%%\n", name, a, b, reductionPercent(b, a)); };
    line("angle change avg (deg)", w.path.all.average, o.path.all.average);
    line("high-sensitivity angle change avg", w.path.highSensitivity.average, o.path.highSensitivity.average);
    line("delta_g avg", w.deltaG.all.average, o.deltaG.all.average);
    line("high-detail delta_g avg", w.deltaG.highDetail.average, o.deltaG.highDetail.average);
    line("delta_n avg", w.deltaN.average, o.deltaN.average);
    line("delta_v avg (refinement)", w.deltaV.refinedAverage, o.deltaV.refinedAverage);
    line("delta_v avg (global map only)", w.deltaV.globalAverage, o.deltaV.globalAverage);
    line("delta_v median (refinement)", w.deltaV.refinedMedian, o.deltaV.refinedMedian);
    line("delta_v median (global map only)", w.deltaV.globalMedian, o.deltaV.globalMedian);
    line("stretch_v median (refinement)", w.deltaV.refinedStretchMedian, o.deltaV.refinedStretchMedian);
    line("stretch_v median (global map only)", w.deltaV.globalStretchMedian, o.deltaV.globalStretchMedian);
    line("  inside one region (refinement)", w.deltaV.refinedStretchMedianOneRegion, o.deltaV.refinedStretchMedianOneRegion);
    line("  inside one region (global map only)", w.deltaV.globalStretchMedianOneRegion, o.deltaV.globalStretchMedianOneRegion);
    for (const auto& [label, run] : {std::pair{"with FG", &w}, std::pair{"without FG", &o}})
        if (run->visitor)
            std::printf("  visitor, %-10s holes %5.1f / %5.1f / %5.1f %%, ghosts %5.1f / %5.1f / %5.1f %%, faded %5.1f %%, "
                        "displaced %5.1f / %5.1f %%, SSIM %.3f (head motion %.3f)%s\n",
                        label, 100 * run->visitor->holes.median, 100 * run->visitor->holes.p90, 100 * run->visitor->holes.worst,
                        100 * run->visitor->ghosts.median, 100 * run->visitor->ghosts.p90, 100 * run->visitor->ghosts.worst,
                        100 * run->visitor->faded.median, 100 * run->visitor->displaced.median, 100 * run->visitor->displaced.p90,
                        run->visitor->ssim.median, run->visitor->ssimHeadMotionMedian,
                        visitorGoalMisses(*run->visitor).empty() ? "" : "  (goal missed)");
    // Another rendering's holes, ghosts and SSIM on the same frames, one line per run.
    const auto otherRendering = [](const char* rendering, const char* label, const std::optional<VisitorSummary>& v) {
        if (!v) return;
        std::printf("  %s, %-10s holes %5.1f / %5.1f / %5.1f %%, ghosts %5.1f / %5.1f / %5.1f %%, SSIM %.3f\n", rendering, label,
                    100 * v->holes.median, 100 * v->holes.p90, 100 * v->holes.worst, 100 * v->ghosts.median, 100 * v->ghosts.p90,
                    100 * v->ghosts.worst, v->ssim.median);
    };
    for (const auto& [label, run] : {std::pair{"with FG", &w}, std::pair{"without FG", &o}})
        otherRendering("mapped into P", label, run->visitorMappedRendering);
    for (const auto& [label, run] : {std::pair{"with FG", &w}, std::pair{"without FG", &o}})
        std::printf("  rigid view, %-10s crab %5.1f / %5.1f deg, view turn %5.1f / %5.1f deg/m (%.0f %% within %.1f), middle walk\n", label,
                    run->rigidViewMotion.crabMedian, run->rigidViewMotion.crabP90, run->rigidViewMotion.turnMedian,
                    run->rigidViewMotion.turnP90, 100 * run->rigidViewMotion.turnUndetectedFraction, kUndetectedViewTurnDegreesPerMetre);
    for (const auto& [label, run] : {std::pair{"with FG", &w}, std::pair{"without FG", &o}})
        std::printf("  steered,    %-10s %.1f %% of the room's metres with a gain inside (median %.3f), off the route p90 %.2f m%s, middle walk\n",
                    label, 100 * run->steeredWalk.insideFraction, run->steeredWalk.gainMedian, run->steeredWalk.offRouteP90,
                    run->steeredWalk.reachedEnd ? "" : " (its end not reached)");
    for (const auto& [label, run] : {std::pair{"with FG", &w}, std::pair{"without FG", &o}})
        otherRendering("the paper's rendering", label, run->visitorPaperRendering);
    if (!r.methods.empty())
        std::printf("  %-24s %9s %9s %9s %9s %9s %8s %9s %8s %9s %9s %7s\n", "method", "delta_g", "hd dg", "delta_n", "delta_v", "angle", "gain",
                    "resets", "time s", "holes p90", "ghost max", "R* m");
    for (const MethodRow& row : r.methods) {
        std::printf("  %-24s", row.label.c_str());
        const RunMetrics& m = row.metrics ? *row.metrics : r.withGuidance;  // only read when there is a folding
        for (const double v : {m.deltaG.all.average, m.deltaG.highDetail.average, m.deltaN.average, m.deltaV.refinedAverage, m.path.all.average})
            row.metrics ? std::printf(" %9.3f", v) : std::printf(" %9s", "n/a");
        std::printf(" %8.3f %9.2f", row.translationGainMean, row.resetsPer100m);
        row.seconds >= 0.0 ? std::printf(" %8.2f", row.seconds) : std::printf(" %8s", "n/a");
        if (row.metrics && row.metrics->visitor)
            std::printf(" %8.1f%% %8.1f%%", 100 * row.metrics->visitor->holes.p90, 100 * row.metrics->visitor->ghosts.worst);
        else
            std::printf(" %9s %9s", "n/a", "n/a");
        if (row.metrics && std::isfinite(row.metrics->overlaps.safeRadius)) std::printf(" %7.2f\n", row.metrics->overlaps.safeRadius);
        else std::printf(" %7s\n", row.metrics ? "none" : "n/a");
    }
    std::fflush(stdout);
}

}  // namespace

int runEvaluate(int argc, char** argv) {
    const std::optional<Arguments> parsed = parseSubcommand(argc, argv, "evaluate", "PROJECT",
                                                            {{"out", true}, {"frames", true}, {"size", true}, {"no-report", false}, {"no-baselines", false}},
                                                            kHelp, PositionalCount{1, SIZE_MAX});
    if (!parsed) return 0;
    const Arguments& args = *parsed;
    const std::string out = args.required("out");
    Settings settings;
    settings.report = !args.flag("no-report");
    settings.evaluate.baselines = !args.flag("no-baselines");
    const double frames = args.number("frames").value_or(16);
    if (frames < 1 || frames > 100000 || frames != std::floor(frames)) throw UsageError("--frames must be a whole number from 1 to 100000");
    settings.evaluate.evaluation.viewFrames = size_t(frames);
    const auto [width, height] = args.size("size").value_or(std::make_pair(320, 240));
    settings.evaluate.evaluation.view.width = width;
    settings.evaluate.evaluation.view.height = height;
    InterruptGuard interrupt;
    const auto& projects = args.positional();
    std::vector<EvaluationResult> results;
    std::map<std::string, int> used;  // folder names taken, for projects of the same name
    int failed = 0;
    for (const std::string& path : projects) {
        std::string folder = out;
        if (projects.size() > 1) {
            std::string name = std::filesystem::path(path).stem().string();
            const int seen = used[name]++;
            if (seen) name.append("_").append(std::to_string(seen + 1));
            folder = (std::filesystem::path(out) / name).string();
        }
        if (projects.size() == 1) {
            results.push_back(evaluate(path, folder, settings));
        } else {
            // One failing project (it does not fit P, its files are broken) must not lose the others' rows.
            try {
                results.push_back(evaluate(path, folder, settings));
            } catch (const Cancelled&) {
                throw;
            } catch (const std::exception& e) {
                std::fflush(stdout);
                std::fprintf(stderr, "foldvr: error: %s (left out of the comparison)\n", e.what());
                ++failed;
                continue;
            }
        }
        printSummary(results.back());
    }
    if (projects.size() > 1) {
        writeFileAtomically(out + "/comparison.md", comparisonMarkdown(results));
        writeFileAtomically(out + "/comparison.json", comparisonJson(results));
        std::printf("wrote %s/comparison.md and %s/comparison.json\n", out.c_str(), out.c_str());
    }
    return failed ? 1 : 0;
}

}  // namespace foldvr::cli
