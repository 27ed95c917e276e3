// foldvr evaluate PROJECT... --out DIR: the paper's distortion tables with and without feature guidance
// (docs/evaluation.md), running the stale stages first, and a report with figures.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

#include "cli/arguments.h"
#include "cli/cmd_evaluate_figures.h"
#include "cli/commands.h"
#include "cli/progress_bar.h"
#include "cli/redirection_session.h"
#include "cli/stage_runs.h"
#include "foldvr/atomic_file.h"
#include "foldvr/baked_map.h"
#include "foldvr/context.h"
#include "foldvr/derived_results.h"
#include "foldvr/errors.h"
#include "foldvr/evaluation.h"
#include "foldvr/evaluation_methods.h"
#include "foldvr/evaluation_report.h"
#include "foldvr/feature_map_io.h"
#include "foldvr/fold_stage.h"
#include "foldvr/gltf_loader.h"
#include "foldvr/render/gl_context.h"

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

// The bake through `foldvr bake`'s own code path (same options, same output, same stamp).
// Both foldings: the stored ones when the fold is fresh and they were made from the same inputs, otherwise the fold
// stage again (as `foldvr fold`, whose results it also writes).
// S_i of the project's inputs, computed by the first fold stage that needs it and reused by the others (it depends on
// the scene, f, M and the sensitivity resolution only, which every folding of one evaluate shares).
using SensitivityCache = std::optional<std::vector<double>>;

FoldStageResult foldStage(const Project& project, const Scene& scene, const NavMesh& navmesh, const Atlas& atlas,
                          const FeatureMap& map, bool featureGuidance, StageConsole& context, FoldMethod method,
                          SensitivityCache& sensitivity) {
    FoldStageResult result = runFoldStage(project, scene, navmesh, atlas, map, featureGuidance, context, method,
                                          sensitivity ? &*sensitivity : nullptr);
    if (!sensitivity) sensitivity = result.sensitivity;
    return result;
}

EvaluationFoldings foldingsFor(const Project& project, const DerivedResults& results, const Scene& scene, const NavMesh& navmesh,
                               const Atlas& atlas, const FeatureMap& map, const MassSpringSystem& system, StageConsole& context,
                               SensitivityCache& sensitivity) {
    const std::string fingerprint = inputFingerprint(project, Stage::Fold);
    const std::string cachePath = results.pathOf("evaluation_foldings.json");
    if (results.status(Stage::Fold) == ResultStatus::Fresh) {
        std::optional<EvaluationFoldings> stored;
        try {
            stored = loadEvaluationFoldings(cachePath, navmesh, system);
        } catch (const InputError& e) {
            context.warn(std::string(e.what()) + ": folding again");
        }
        if (stored && stored->foldFingerprint == fingerprint) return *stored;
    }
    bool featureGuidance = true;  // keep the project's choice of run when a folding exists
    try {
        featureGuidance = loadFolding(results.folder(), navmesh).featureGuidance;
    } catch (const InputError&) {
    }
    std::printf("folding with and without feature guidance\n");
    std::fflush(stdout);
    // The paper's mass-spring, with and without feature guidance: the runs these tables compare.
    const FoldStageResult fold = foldStage(project, scene, navmesh, atlas, map, featureGuidance, context, FoldMethod::MassSpring, sensitivity);
    context.done();
    if (!fold.chosen().report.fitted)
        throw InputError(project.file, "the navigation mesh does not fit the physical space: " + fold.chosen().report.problem);
    results.ensureFolder();
    // The project's own folding (fold.json) is its method's: these runs when it folds with the mass-spring, else the
    // fold stage of its method when that result is not fresh (a length-keeping project must not be left with a
    // mass-spring folding that export and walk would then play).
    const FoldMethod method = projectFoldMethod(project.fold);
    if (method == FoldMethod::MassSpring) {
        saveFoldResult(results.folder(), navmesh, fold);
        results.markFresh(Stage::Fold);
    } else if (results.status(Stage::Fold) != ResultStatus::Fresh) {
        std::printf("folding the project's own way (%s)\n", toString(method));
        std::fflush(stdout);
        const FoldStageResult own = foldStage(project, scene, navmesh, atlas, map, featureGuidance, context, method, sensitivity);
        context.done();
        if (!own.chosen().report.fitted)
            throw InputError(project.file, "the navigation mesh does not fit the physical space: " + own.chosen().report.problem);
        saveFoldResult(results.folder(), navmesh, own);
        results.markFresh(Stage::Fold);
    }
    EvaluationFoldings foldings = foldingsOf(fold, fingerprint);
    saveEvaluationFoldings(cachePath, foldings);
    return foldings;
}

// The isometric baseline's two runs (with and without feature weights): stored ones made from the same inputs, or
// the fold stage again with FoldMethod::Isometric. The project's own folding (fold.json) is left as it is. The
// baseline is SAM's energy alone: without the walking term that the project's own isometric folding may add.
EvaluationFoldings isometricFoldingsFor(const Project& ownProject, const DerivedResults& results, const Scene& scene,
                                        const NavMesh& navmesh, const Atlas& atlas, const FeatureMap& map,
                                        const MassSpringSystem& system, StageConsole& context, SensitivityCache& sensitivity) {
    Project project = ownProject;
    project.fold.walkingWeight = 0.0;
    const std::string fingerprint = inputFingerprint(project, Stage::Fold);
    const std::string cachePath = results.pathOf("evaluation_foldings_isometric.json");
    std::optional<EvaluationFoldings> stored;
    try {
        stored = loadEvaluationFoldings(cachePath, navmesh, system);
    } catch (const InputError& e) {
        context.warn(std::string(e.what()) + ": folding the isometric baseline again");
    }
    if (stored && stored->foldFingerprint == fingerprint) return *stored;
    std::printf("isometric (SAM-style) baseline: with and without feature weights\n");
    std::fflush(stdout);
    const FoldStageResult fold = foldStage(project, scene, navmesh, atlas, map, true, context, FoldMethod::Isometric, sensitivity);
    context.done();
    for (const FoldRun* run : {&fold.withGuidance, &fold.withoutGuidance})
        if (!run->report.fitted) context.warn("the isometric baseline did not converge: " + run->report.problem);
    results.ensureFolder();
    EvaluationFoldings foldings = foldingsOf(fold, fingerprint);
    saveEvaluationFoldings(cachePath, foldings);
    return foldings;
}

struct Settings {
    EvaluationOptions options;
    bool report = true;
    bool baselines = true;
};

struct Baselines {
    EvaluationFoldings isometric;
    SteerToCenterResult walk;
};

EvaluationResult evaluateProject(const std::string& projectPath, const std::string& out, const Settings& settings) {
    std::filesystem::create_directories(out);
    const Project project = loadProject(projectPath);
    const DerivedResults results(project);
    StageConsole context;
    bakeIfStale(project, context);
    GltfLoadOptions load;
    load.loadImages = true;  // the figures and the visitor's SSIM compare textured frames
    const Scene scene = loadGltf(project.scenePath(), context, load);
    const NavMesh navmesh = NavMesh::load(project.navmeshPath());
    const BakedMap baked = loadBakedMap(project, scene, context);
    const Atlas& atlas = baked.atlas;
    const FeatureMapFile& map = baked.file;
    const MassSpringSystem system = buildMassSpringSystem(navmesh);
    EvaluationOptions options = settings.options;
    // What the visitor sees, per folding on the delta_v frames: a session of its own over that folding.
    const SessionSettings sessionSettings{project.file, project.render, project.walk, project.bake.eyeHeight, project.space.corners()};
    options.scoreVisitor = [&](const FoldRunData& run, RedirectedScene&& redirected, const std::vector<WalkFrame>& frames) {
        RedirectionSession session(sessionSettings, scene, navmesh, run.vertices, run.masses, std::move(redirected));
        VisitorScores scores{scoreVisitorWalk(session, frames, options.view.width, options.view.height), std::nullopt};
        if (project.render.occlusionAlongMesh || project.render.shownFacesOnly) {
            session.setVisibility(false, false);
            scores.paperRendering = scoreVisitorWalk(session, frames, options.view.width, options.view.height);
        }
        return scores;
    };
    SensitivityCache sensitivity;
    const EvaluationFoldings foldings = foldingsFor(project, results, scene, navmesh, atlas, map.map, system, context, sensitivity);
    EvaluationResult result = evaluateFoldings(project, scene, navmesh, atlas, map.map, foldings, options, context);
    context.done();
    std::optional<Baselines> baselines;
    if (settings.baselines) {
        baselines = Baselines{isometricFoldingsFor(project, results, scene, navmesh, atlas, map.map, system, context, sensitivity), {}};
        const EvaluationFoldings& iso = baselines->isometric;
        const RunMetrics plain = evaluateRun(project, scene, navmesh, atlas, map.map, system, iso.sensitivity, iso.withoutGuidance,
                                             options, context);
        const RunMetrics weighted = evaluateRun(project, scene, navmesh, atlas, map.map, system, iso.sensitivity, iso.withGuidance,
                                                options, context);
        context.done();
        double walkSeconds = 0.0;
        baselines->walk = simulateEvaluationWalk(project, navmesh, walkSeconds);
        result.methods = {foldingRow(0, result.withGuidance, foldings.withGuidance.solverSeconds),
                          foldingRow(1, result.withoutGuidance, foldings.withoutGuidance.solverSeconds),
                          foldingRow(2, plain, iso.withoutGuidance.solverSeconds),
                          foldingRow(3, weighted, iso.withGuidance.solverSeconds), steerToCenterRow(baselines->walk, walkSeconds)};
        writeFileAtomically(out + "/timings.json", methodTimingsJson(result));
    } else {
        std::filesystem::remove(out + "/timings.json");  // not one of an earlier run's
    }
    writeFileAtomically(out + "/metrics.json", metricsJson(result));
    std::printf("wrote %s/metrics.json%s\n", out.c_str(), settings.baselines ? " and timings.json" : "");
    std::fflush(stdout);
    if (settings.report) {
        auto gl = createHeadlessContext();
        const EvaluationInputs inputs{project, scene, navmesh, atlas, map.map, system, foldings, result,
                                      baselines ? &baselines->isometric : nullptr, baselines ? &baselines->walk : nullptr};
        const std::vector<ReportFigure> figures = writeEvaluationFigures(inputs, out, context);
        context.done();
        writeFileAtomically(out + "/report.html", evaluationReportHtml(result, figures));
        std::printf("wrote %s/report.html and %zu figures\n", out.c_str(), figures.size());
    }
    return result;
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
            std::printf("  visitor, %-10s holes %5.1f / %5.1f / %5.1f %%, ghosts %5.1f / %5.1f / %5.1f %%, faded %5.1f %%, SSIM %.3f (head motion %.3f)%s\n",
                        label, 100 * run->visitor->holes.median, 100 * run->visitor->holes.p90, 100 * run->visitor->holes.worst,
                        100 * run->visitor->ghosts.median, 100 * run->visitor->ghosts.p90, 100 * run->visitor->ghosts.worst,
                        100 * run->visitor->faded.median,
                        run->visitor->ssim.median, run->visitor->ssimHeadMotionMedian,
                        visitorGoalMisses(*run->visitor).empty() ? "" : "  (goal missed)");
    for (const auto& [label, run] : {std::pair{"with FG", &w}, std::pair{"without FG", &o}})
        if (run->visitorPaperRendering)
            std::printf("  the paper's rendering, %-10s holes %5.1f / %5.1f / %5.1f %%, ghosts %5.1f / %5.1f / %5.1f %%, SSIM %.3f\n", label,
                        100 * run->visitorPaperRendering->holes.median, 100 * run->visitorPaperRendering->holes.p90,
                        100 * run->visitorPaperRendering->holes.worst, 100 * run->visitorPaperRendering->ghosts.median,
                        100 * run->visitorPaperRendering->ghosts.p90, 100 * run->visitorPaperRendering->ghosts.worst,
                        run->visitorPaperRendering->ssim.median);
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
    Arguments args(argc, argv, 1, {{"help", false}, {"out", true}, {"frames", true}, {"size", true}, {"no-report", false}, {"no-baselines", false}});
    if (args.flag("help")) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    if (args.positional().empty()) throw UsageError("evaluate needs at least one PROJECT");
    const std::string out = args.required("out");
    Settings settings;
    settings.report = !args.flag("no-report");
    settings.baselines = !args.flag("no-baselines");
    const double frames = args.number("frames").value_or(16);
    if (frames < 1 || frames > 100000 || frames != std::floor(frames)) throw UsageError("--frames must be a whole number from 1 to 100000");
    settings.options.viewFrames = size_t(frames);
    const auto [width, height] = args.size("size").value_or(std::make_pair(320, 240));
    settings.options.view.width = width;
    settings.options.view.height = height;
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
            results.push_back(evaluateProject(path, folder, settings));
        } else {
            // One failing project (it does not fit P, its files are broken) must not lose the others' rows.
            try {
                results.push_back(evaluateProject(path, folder, settings));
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
