#pragma once
// The evaluate stage over a project (docs/evaluation.md), as `foldvr evaluate` runs it: the bake when it is missing
// or stale, both foldings (stored ones made from the same inputs, or the fold stage again, whose result it also
// saves as `foldvr fold` does), every figure of metrics.json, the baselines, and the report. What needs GL (the
// bake's views, the visitor's frames, the report's figures) comes from the caller through EvaluateHooks: core has no
// renderer.
#include <functional>
#include <string>
#include <vector>

#include "foldvr/core/evaluation/evaluation.h"
#include "foldvr/core/evaluation/evaluation_report.h"
#include "foldvr/core/evaluation/steer_to_center.h"

namespace foldvr {

class Context;
class NavMesh;
struct Atlas;
struct FeatureMap;
struct FoldStageResult;
struct MassSpringSystem;
struct Project;
struct Scene;

// What the report's figures are drawn from.
struct EvaluationInputs {
    const Project& project;
    const Scene& scene;
    const NavMesh& navmesh;
    const Atlas& atlas;
    const FeatureMap& featureMap;
    const MassSpringSystem& system;
    const EvaluationFoldings& foldings;
    const EvaluationResult& result;
    const EvaluationFoldings* isometric = nullptr;  // the isometric baseline's runs, when compared (Fig. 9)
    const SteerToCenterResult* walk = nullptr;      // the S2C walk, when compared (its trajectory)
};

// What evaluate reads of one folding's visitor scores beyond its own rendering's: the paper's rendering is reported
// for the mass-spring's two runs only (metrics.json's tables), and the report draws frames of the mass-spring's and
// the isometric baseline's runs (so their redirected scenes may be kept for it).
struct VisitorRequest {
    bool paperRendering = true;
    bool inFigures = true;
};

struct EvaluateHooks {
    // Bakes the project when its bake is missing or stale (as `foldvr bake`).
    std::function<void(const Project& project, Context& context)> bakeIfStale;
    // What the visitor sees on `frames` for one folding (EvaluationOptions::scoreVisitor, with the project's inputs),
    // in the renderings `request` asks for.
    std::function<VisitorScores(const Project& project, const Scene& scene, const NavMesh& navmesh, const Folding& run,
                                RedirectedScene&& redirected, const std::vector<WalkFrame>& frames, VisitorRequest request)>
        scoreVisitor;
    // Writes the report's figures into the output folder and returns them in report order; unset: no report.
    std::function<std::vector<ReportFigure>(const EvaluationInputs& inputs, const std::string& folder, Context& context)> figures;
    // A line for the user between stages ("folding with and without feature guidance", "wrote ..."); an empty line
    // only marks the end of a stage (a console closes its progress bar).
    std::function<void(const std::string& line)> announce = [](const std::string&) {};
};

struct EvaluateOptions {
    std::string folder;           // metrics.json, timings.json, report.html and its figures go here
    EvaluationOptions evaluation; // scoreVisitor is set from the hooks
    bool baselines = true;        // the isometric baseline and Steer-to-Center (metrics.json "methods", timings.json)
    EvaluateHooks hooks;
};

// Both runs of a fold stage of `project`, kept where evaluate looks for the rows of the project's own folding method
// (the mass-spring's, or the folding that keeps walking length), so that evaluate after `foldvr fold` compares them
// without folding again. Nothing when `result` was folded with another method than the project's.
void keepFoldRunsForEvaluate(const Project& project, const FoldStageResult& result);

// Evaluates `project` into options.folder (metrics.json, timings.json with the baselines, report.html and its
// figures with hooks.figures). Throws InputError for broken inputs or a mesh that does not fit P.
EvaluationResult evaluateProject(const Project& project, const EvaluateOptions& options, Context& context);

}  // namespace foldvr
