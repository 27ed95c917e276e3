// The evaluate stage over a project (evaluate_project.h).
#include "foldvr/core/evaluation/evaluate_project.h"

#include <filesystem>
#include <optional>

#include "foldvr/core/evaluation/evaluation_methods.h"
#include "foldvr/core/features/feature_map_io.h"
#include "foldvr/core/fold/fold_stage.h"
#include "foldvr/core/fold/mass_spring.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/atomic_file.h"
#include "foldvr/core/project/baked_map.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/project/project_geometry.h"
#include "foldvr/core/redirection/mesh_search_cache.h"
#include "foldvr/core/redirection/redirection.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

// S_i of the project's inputs, computed by the first fold stage that needs it and reused by the others (it depends on
// the scene, f, M and the sensitivity resolution only, which every folding of one evaluate shares).
using SensitivityCache = std::optional<std::vector<double>>;

// Both runs of the project's own folding method when it is none of the compared ones (docs/formats.md).
constexpr const char* kOwnFoldingsFile = "evaluation_foldings_project.json";

struct Inputs {
    const Project& project;
    const DerivedResults& results;
    const Scene& scene;
    const NavMesh& navmesh;
    const Atlas& atlas;
    const FeatureMap& map;
    const MassSpringSystem& system;
};

FoldStageResult foldStage(const Project& project, const Inputs& in, bool featureGuidance, FoldMethod method,
                          SensitivityCache& sensitivity, const EvaluateHooks& hooks, Context& context) {
    FoldStageResult result = runFoldStage(project, in.scene, in.navmesh, in.atlas, in.map, featureGuidance, context, method,
                                          sensitivity ? &*sensitivity : nullptr);
    if (!sensitivity) sensitivity = result.sensitivity;
    hooks.announce("");
    return result;
}

void requireFitted(const Project& project, const FoldStageResult& fold) {
    if (!fold.chosen().report.fitted)
        throw InputError(project.file, "the navigation mesh does not fit the physical space: " + fold.chosen().report.problem);
}

// Both foldings: the stored ones when the fold is fresh and they were made from the same inputs, otherwise the fold
// stage again (as `foldvr fold`, whose results it also writes).
EvaluationFoldings foldingsFor(const Inputs& in, SensitivityCache& sensitivity, const EvaluateHooks& hooks, Context& context) {
    const Project& project = in.project;
    const DerivedResults& results = in.results;
    const std::string fingerprint = inputFingerprint(project, Stage::Fold);
    const std::string cachePath = results.pathOf("evaluation_foldings.json");
    if (results.status(Stage::Fold) == ResultStatus::Fresh) {
        std::optional<EvaluationFoldings> stored;
        try {
            stored = loadEvaluationFoldings(cachePath, in.navmesh, in.system);
        } catch (const InputError& e) {
            context.warn(std::string(e.what()) + ": folding again");
        }
        if (stored && stored->foldFingerprint == fingerprint) return *stored;
    }
    bool featureGuidance = true;  // keep the project's choice of run when a folding exists
    try {
        featureGuidance = loadFolding(results.folder(), in.navmesh).featureGuidance;
    } catch (const InputError&) {
    }
    hooks.announce("folding with and without feature guidance");
    // The paper's mass-spring, with and without feature guidance: the runs these tables compare.
    const FoldStageResult fold = foldStage(project, in, featureGuidance, FoldMethod::MassSpring, sensitivity, hooks, context);
    requireFitted(project, fold);
    results.ensureFolder();
    // The project's own folding (fold.json) is its method's: these runs when it folds with the mass-spring, else the
    // fold stage of its method when that result is not fresh (a length-keeping project must not be left with a
    // mass-spring folding that export and walk would then play).
    const FoldMethod method = projectFoldMethod(project.fold);
    if (method == FoldMethod::MassSpring) {
        saveFoldResult(results.folder(), in.navmesh, fold);
        results.markFresh(Stage::Fold);
    } else if (results.status(Stage::Fold) != ResultStatus::Fresh) {
        hooks.announce(std::string("folding the project's own way (") + toString(method) + ")");
        const FoldStageResult own = foldStage(project, in, featureGuidance, method, sensitivity, hooks, context);
        requireFitted(project, own);
        saveFoldResult(results.folder(), in.navmesh, own);
        results.markFresh(Stage::Fold);
        saveEvaluationFoldings(results.pathOf(kOwnFoldingsFile), foldingsOf(own, fingerprint));
    }
    EvaluationFoldings foldings = foldingsOf(fold, fingerprint);
    saveEvaluationFoldings(cachePath, foldings);
    return foldings;
}

// Both runs of `project`'s folding with `method` for a comparison row: the ones stored in `cacheFile` when they were
// made from the same inputs, else the fold stage again (fold.json is left as it is). `what` names them in the
// messages.
EvaluationFoldings comparedFoldings(const Inputs& in, const Project& project, FoldMethod method, const char* cacheFile,
                                    const std::string& what, SensitivityCache& sensitivity, const EvaluateHooks& hooks,
                                    Context& context) {
    const std::string fingerprint = inputFingerprint(project, Stage::Fold);
    const std::string cachePath = in.results.pathOf(cacheFile);
    std::optional<EvaluationFoldings> stored;
    try {
        stored = loadEvaluationFoldings(cachePath, in.navmesh, in.system);
    } catch (const InputError& e) {
        context.warn(std::string(e.what()) + ": folding " + what + " again");
    }
    if (stored && stored->foldFingerprint == fingerprint) return *stored;
    hooks.announce(what);
    const FoldStageResult fold = foldStage(project, in, true, method, sensitivity, hooks, context);
    for (const FoldRun* run : {&fold.withGuidance, &fold.withoutGuidance})
        if (!run->report.fitted) context.warn(what + " did not converge: " + run->report.problem);
    in.results.ensureFolder();
    EvaluationFoldings foldings = foldingsOf(fold, fingerprint);
    saveEvaluationFoldings(cachePath, foldings);
    return foldings;
}

// The isometric baseline's two runs (with and without feature weights). The baseline is SAM's energy alone: without
// the walking term and the pair limit that the project's own isometric folding may add.
EvaluationFoldings isometricFoldingsFor(const Inputs& in, SensitivityCache& sensitivity, const EvaluateHooks& hooks,
                                        Context& context) {
    Project project = in.project;
    project.fold.walkingWeight = 0.0;
    project.fold.maxPairAngleChangeDegrees = 0.0;
    project.fold.bendingWeight = 0.0;
    project.fold.creaseWeight = 0.0;
    return comparedFoldings(in, project, FoldMethod::Isometric, "evaluation_foldings_isometric.json",
                            "the isometric (SAM-style) baseline, with and without feature weights", sensitivity, hooks, context);
}

// Whether the project folds as none of the compared rows does (the isometric folding with the walking term or the
// pair limit): then evaluate reports its own folding as rows of their own.
bool hasOwnFoldingRows(const Project& project) {
    return projectFoldMethod(project.fold) != FoldMethod::MassSpring &&
           (project.fold.walkingWeight > 0.0 || project.fold.maxPairAngleChangeDegrees > 0.0 || project.fold.creaseWeight > 0.0);
}

// The project's own folding where it is none of the compared ones (the isometric folding with the walking term and
// the pair limit); nothing when the project folds as one of the rows already does.
std::optional<EvaluationFoldings> ownFoldingsFor(const Inputs& in, SensitivityCache& sensitivity, const EvaluateHooks& hooks,
                                                 Context& context) {
    const Project& project = in.project;
    const FoldMethod method = projectFoldMethod(project.fold);
    if (!hasOwnFoldingRows(project)) return std::nullopt;
    return comparedFoldings(in, project, method, kOwnFoldingsFile,
                            std::string("the project's own folding (") + toString(method) + ", walking term and pair limit)",
                            sensitivity, hooks, context);
}

struct Baselines {
    EvaluationFoldings isometric;
    SteerToCenterResult walk;
};

}  // namespace

void keepFoldRunsForEvaluate(const Project& project, const FoldStageResult& result) {
    const char* file = result.method == FoldMethod::MassSpring ? "evaluation_foldings.json"
                       : hasOwnFoldingRows(project)            ? kOwnFoldingsFile
                                                               : nullptr;
    if (!file || result.method != projectFoldMethod(project.fold)) return;
    const DerivedResults results(project);
    results.ensureFolder();
    saveEvaluationFoldings(results.pathOf(file), foldingsOf(result, inputFingerprint(project, Stage::Fold)));
}

EvaluationResult evaluateProject(const Project& project, const EvaluateOptions& settings, Context& context) {
    const std::string& folder = settings.folder;
    const EvaluateHooks& hooks = settings.hooks;
    std::filesystem::create_directories(folder);
    const DerivedResults results(project);
    if (hooks.bakeIfStale) hooks.bakeIfStale(project, context);
    // The figures and the visitor's SSIM compare textured frames.
    const BakedProject loaded = loadBakedProject(project, context, SceneTextures::Load);
    const Scene& scene = loaded.geometry.scene;
    const NavMesh& navmesh = loaded.geometry.navmesh;
    const BakedMap& baked = loaded.baked;
    const MassSpringSystem system = buildMassSpringSystem(navmesh);
    const Inputs in{project, results, scene, navmesh, baked.atlas, baked.file.map, system};
    EvaluationOptions options = settings.evaluation;
    // Every run folds this M: the map's searches beyond it are shared (MeshSearchCache), freed before the figures.
    options.blends = std::make_shared<MeshSearchCache>();
    // The mass-spring's runs (the tables), the isometric baseline's (the methods table and the figures) and the
    // project's own (the methods table) need different renderings scored (VisitorRequest).
    EvaluationOptions baselineOptions = options, ownOptions = options;
    if (hooks.scoreVisitor) {
        const auto scoring = [&](VisitorRequest request) {
            return [&, request](const Folding& run, RedirectedScene&& redirected, const std::vector<WalkFrame>& frames) {
                return hooks.scoreVisitor(project, scene, navmesh, run, std::move(redirected), frames, request);
            };
        };
        options.scoreVisitor = scoring({true, true});
        baselineOptions.scoreVisitor = scoring({false, true});
        ownOptions.scoreVisitor = scoring({false, false});
    }
    SensitivityCache sensitivity;
    const EvaluationFoldings foldings = foldingsFor(in, sensitivity, hooks, context);
    EvaluationResult result = evaluateFoldings(project, scene, navmesh, in.atlas, in.map, foldings, options, context);
    hooks.announce("");
    std::optional<Baselines> baselines;
    if (settings.baselines) {
        baselines = Baselines{isometricFoldingsFor(in, sensitivity, hooks, context), {}};
        const EvaluationFoldings& iso = baselines->isometric;
        // The project's own folding, as export and walk play it (the folding the visitor gets) first, then its other
        // run, so that what feature guidance does to it is measured as for the paper's folding.
        const std::optional<EvaluationFoldings> own = ownFoldingsFor(in, sensitivity, hooks, context);
        bool guided = true;
        if (own) {
            try {
                guided = loadFolding(results.folder(), navmesh).featureGuidance;
            } catch (const InputError&) {
            }
        }
        std::vector<RunRequest> runs = {{&iso.withoutGuidance, &iso.sensitivity, &baselineOptions},
                                        {&iso.withGuidance, &iso.sensitivity, &baselineOptions}};
        if (own)
            for (const bool withGuidance : {guided, !guided})
                runs.push_back({withGuidance ? &own->withGuidance : &own->withoutGuidance, &own->sensitivity, &ownOptions});
        std::vector<RunMetrics> metrics = evaluateRuns(project, scene, navmesh, in.atlas, in.map, system, runs, context);
        hooks.announce("");
        double walkSeconds = 0.0;
        baselines->walk = simulateEvaluationWalk(project, navmesh, walkSeconds);
        result.methods = {foldingRow(0, result.withGuidance, foldings.withGuidance.solverSeconds),
                          foldingRow(1, result.withoutGuidance, foldings.withoutGuidance.solverSeconds),
                          foldingRow(2, metrics[0], iso.withoutGuidance.solverSeconds),
                          foldingRow(3, metrics[1], iso.withGuidance.solverSeconds)};
        for (size_t i = 2; i < runs.size(); ++i)
            result.methods.push_back(projectFoldingRow(metrics[i], runs[i].run->solverSeconds, i == 2 ? guided : !guided));
        result.methods.push_back(steerToCenterRow(baselines->walk, walkSeconds));
        writeFileAtomically(folder + "/timings.json", methodTimingsJson(result));
    } else {
        std::filesystem::remove(folder + "/timings.json");  // not one of an earlier run's
    }
    options.blends.reset(), baselineOptions.blends.reset(), ownOptions.blends.reset();
    writeFileAtomically(folder + "/metrics.json", metricsJson(result));
    hooks.announce("wrote " + folder + "/metrics.json" + (settings.baselines ? " and timings.json" : ""));
    if (hooks.figures) {
        const EvaluationInputs inputs{project, scene, navmesh, in.atlas, in.map, system, foldings, result,
                                      baselines ? &baselines->isometric : nullptr, baselines ? &baselines->walk : nullptr};
        const std::vector<ReportFigure> figures = hooks.figures(inputs, folder, context);
        hooks.announce("");
        writeFileAtomically(folder + "/report.html", evaluationReportHtml(result, figures));
        hooks.announce("wrote " + folder + "/report.html and " + std::to_string(figures.size()) + " figures");
    }
    return result;
}

}  // namespace foldvr
