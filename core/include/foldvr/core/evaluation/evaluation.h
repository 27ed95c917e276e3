#pragma once
// The evaluate stage (docs/pipeline.md "Metrics"; docs/evaluation.md): every metric of the paper's Tables 1, 2, 4
// and the delta_v column of Table 5, for the folding with and for the folding without feature guidance, and the
// reduction in percent. The fold stage stores only the chosen run's M'; evaluation needs both, so it keeps both
// runs in "<project>.d/evaluation_foldings.json", tagged with the fold stage's input fingerprint.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "foldvr/core/fold/fold_overlaps.h"
#include "foldvr/core/fold/folding.h"
#include "foldvr/core/metrics/distortion_metrics.h"
#include "foldvr/core/metrics/path_metrics.h"
#include "foldvr/core/metrics/scene_distortion.h"
#include "foldvr/core/metrics/view_distortion.h"
#include "foldvr/core/metrics/view_motion.h"
#include "foldvr/core/metrics/visitor_metrics.h"
#include "foldvr/core/metrics/walking_gain.h"
#include "foldvr/core/redirection/steered_walk.h"
#include "foldvr/core/redirection/walkthrough.h"

namespace foldvr {

class Context;
class NavMesh;
struct Atlas;
struct FeatureMap;
struct FoldStageResult;
struct MassSpringSystem;
struct Project;
struct RedirectedScene;
class MeshSearchCache;
struct Scene;

struct EvaluationFoldings {
    std::string foldFingerprint;     // inputFingerprint(project, Stage::Fold) when they were folded
    std::vector<double> sensitivity; // S_i per mass
    Folding withGuidance, withoutGuidance;
};

EvaluationFoldings foldingsOf(const FoldStageResult& result, const std::string& foldFingerprint);
// Atomic write; docs/formats.md "evaluation_foldings.json".
void saveEvaluationFoldings(const std::string& path, const EvaluationFoldings& foldings);
// Nothing when the file is missing; throws InputError naming the file when it is corrupt or made for another
// navigation mesh (a different number of vertices, masses, springs or pairs).
std::optional<EvaluationFoldings> loadEvaluationFoldings(const std::string& path, const NavMesh& navmesh,
                                                         const MassSpringSystem& system);

// What the visitor sees with the project's rendering, with the paper's (every face within R drawn, depth in P:
// docs/method.md "Which faces a pixel shows") when the project's is another, and with FoldVR's mapped rendering
// (the project's visibility settings without the rigid view) when the project's is the rigid view.
struct VisitorScores {
    VisitorSummary rendering;
    std::optional<VisitorSummary> paperRendering;
    std::optional<VisitorSummary> mappedRendering;
};

struct EvaluationOptions {
    size_t viewFrames = 16;        // walkthrough frames sampled evenly for delta_v [1, 10^5]
    ViewDistortionOptions view;    // reference frame size and visibility resolution
    // What the visitor sees (visitor_metrics.h) on the same frames, at the view size: needs GL, so the caller
    // supplies it (the CLI renders; core has no renderer). Unset: RunMetrics::visitor stays empty.
    std::function<VisitorScores(const Folding& run, RedirectedScene&& redirected, const std::vector<WalkFrame>& frames)> scoreVisitor;
    // The map's searches beyond M, shared by the runs of one M (delta_g and the redirected scene's global step):
    // evaluateFoldings and evaluateProject set one; null, each run searches on its own (the same values).
    std::shared_ptr<MeshSearchCache> blends;
};

struct RunMetrics {
    PathDistortion path;                // Table 1 and the walking distortion
    DistortionStatistics deltaN;        // Table 4
    SceneDistortion deltaG;             // Table 2 (per triangle too)
    ViewDistortionSummary deltaV;       // Table 5: refined and global
    std::vector<WalkFrame> frames;      // the frames delta_v was measured on
    std::optional<VisitorSummary> visitor;  // holes, ghosts, cut-off and SSIM on those frames, when scored
    std::optional<VisitorSummary> visitorPaperRendering;  // the same with the paper's rendering, when it differs
    std::optional<VisitorSummary> visitorMappedRendering; // with the mapped rendering, when the project's is rigid
    ViewMotionSummary rigidViewMotion;  // the rigid view's crab and view turn on the middle walk (view_motion.h)
    FoldOverlaps overlaps;              // of M' in P: R* and the near overlaps at the draw radius
    WalkGain middleWalk, coverWalk;     // gain per walked metre (walking_gain.h)
    SteeredWalkSummary steeredWalk;     // the middle walk steered by a visitor in the loop, rigid view (steered_walk.h)
};

// One row of the method comparison (evaluation_methods.h): a folding method, or Steer-to-Center.
struct MethodRow {
    std::string key;                 // "mass_spring_fg", "mass_spring", "isometric", "isometric_fg", "s2c"
    std::string label;               // "mass-spring with FG", ..., "S2C"
    std::optional<RunMetrics> metrics;  // none for S2C: it has no M' (no delta_g, delta_n, delta_v, angle change)
    double resetsPer100m = 0.0;      // the foldings need no reset
    double translationGainMean = 1.0, translationGainInside = 1.0;  // S2C does not scale translation: 1 and all
    double seconds = -1.0;           // time to compute (fold solve or simulation); -1 unknown; never in metrics.json
};

struct EvaluationResult {
    std::string name;   // the project file's stem
    size_t triangles = 0, quads = 0, masses = 0, springPairs = 0;
    EvaluationOptions options;
    RunMetrics withGuidance, withoutGuidance;
    std::vector<MethodRow> methods;  // the comparison of methods, empty when not run (metrics.json "methods")
};

// The metrics of one folding. Reports progress ("evaluate") through `context`.
RunMetrics evaluateRun(const Project& project, const Scene& scene, const NavMesh& navmesh, const Atlas& atlas,
                       const FeatureMap& featureMap, const MassSpringSystem& system, const std::vector<double>& sensitivity,
                       const Folding& run, const EvaluationOptions& options, Context& context);

// Several runs of one M in order, each with its S_i and options: while one run's visitor scores are drawn (GL, on
// the caller's thread), the next run's other figures and redirected scene are computed on a second thread. The
// same metrics as evaluateRun of each in turn.
struct RunRequest {
    const Folding* run = nullptr;
    const std::vector<double>* sensitivity = nullptr;
    const EvaluationOptions* options = nullptr;
};
std::vector<RunMetrics> evaluateRuns(const Project& project, const Scene& scene, const NavMesh& navmesh, const Atlas& atlas,
                                     const FeatureMap& featureMap, const MassSpringSystem& system, const std::vector<RunRequest>& runs,
                                     Context& context);

EvaluationResult evaluateFoldings(const Project& project, const Scene& scene, const NavMesh& navmesh, const Atlas& atlas,
                                  const FeatureMap& featureMap, const EvaluationFoldings& foldings,
                                  const EvaluationOptions& options, Context& context);

// `count` frames of `frames` evenly spaced from the first to the last (all of them when there are fewer).
std::vector<WalkFrame> sampleFrames(const std::vector<WalkFrame>& frames, size_t count);

// metrics.json (docs/formats.md "metrics.json"): the same result gives the same bytes (no times, no paths).
std::string metricsJson(const EvaluationResult& result);

// One row per project: comparison.md (a markdown table) and comparison.json.
std::string comparisonMarkdown(const std::vector<EvaluationResult>& results);
std::string comparisonJson(const std::vector<EvaluationResult>& results);

}  // namespace foldvr
