#pragma once
// Step 2 as one stage over a project: sensitivity of every mass from the baked feature map (Embree cube maps),
// levels (Eq. 2), the folding with and without feature guidance, M' for both, and the path-distortion summary.
// Used by `foldvr fold` and the editor alike.
#include <optional>
#include <string>
#include <vector>

#include "foldvr/core/features/feature_bake.h"
#include "foldvr/core/fold/fold_overlaps.h"
#include "foldvr/core/fold/folding.h"
#include "foldvr/core/fold/mass_spring.h"
#include "foldvr/core/metrics/distortion_metrics.h"
#include "foldvr/core/metrics/path_metrics.h"
#include "foldvr/core/metrics/view_motion.h"
#include "foldvr/core/metrics/walking_gain.h"
#include "foldvr/core/project/parameters.h"
#include "foldvr/core/project/physical_space.h"
#include "foldvr/core/redirection/steered_walk.h"
#include "foldvr/core/scene/atlas.h"

namespace foldvr {

class Context;
class NavMesh;
struct Project;
struct Scene;

struct FoldRun {
    FoldReport report;
    FoldedMesh folded;
    PathDistortion distortion;
    DistortionStatistics navmeshDistortion;  // delta_n: Sorkine distortion of M -> M' (quads split in two)
    FoldOverlaps overlaps;       // of M' in P, near ones at the project's draw radius (fold_overlaps.h)
    WalkGain middleWalk, coverWalk;  // the gain per walked metre (walking_gain.h)
    ViewMotionSummary rigidView;     // the rigid view's crab and view turn on the middle walk (view_motion.h)
    SteeredWalkSummary steeredWalk;  // the middle walk steered by a visitor in the loop (steered_walk.h)
    double solverSeconds = 0.0;  // the solve, the sensitivity not included (every start's, side by side)
    // The folding that keeps walking length, solved from several starts (docs/method.md "Several starts"): the turn of
    // M its start had (radians), and each start's turn and walking figures in the order tried; empty for one start.
    struct Start {
        double turn = 0.0, middleWalkInside = 0.0, coverWalkInside = 0.0;
        double crabMedianDegrees = 0.0;  // the rigid view's on the middle walk
        double middleWalkCreasesPer100m = 0.0;
    };
    double startTurn = 0.0;
    std::vector<Start> starts;
};

// What both runs of a fold stage walk and fold along, found once from M: the middle walk and the covering walk (the
// walking figures), and the isometric folding's walking directions (empty unless it uses them).
struct WalkRoutes {
    std::vector<glm::dvec2> middle, cover, walkingDirection;
};

struct FoldStageResult {
    MassSpringSystem system;          // levels as used by the feature-guided run
    std::vector<double> sensitivity;  // S_i per mass
    FoldRun withGuidance, withoutGuidance;
    bool featureGuidance = true;      // which run is the project's folding
    FoldMethod method = FoldMethod::MassSpring;
    double sensitivitySeconds = 0.0;
    WalkRoutes routes;
    PhysicalSpace space;              // the room it was folded into
    double measuredRadius = 0.0;      // the draw radius and the thresholds its figures were measured with
    EvaluationParameters measuredEvaluation;
    const FoldRun& chosen() const { return featureGuidance ? withGuidance : withoutGuidance; }
};

// Where S_i is measured from: each mass's rest position at the project's eye height above M's floor.
std::vector<glm::dvec3> sensitivityEyes(const MassSpringSystem& system, const NavMesh& navmesh, const Project& project);

// `featureMap` and `atlas` are the project's bake (loaded and checked by the caller). Progress and cancellation go
// through `context` ("sensitivity", then "fold" or "isometric"). With FoldMethod::Isometric the masses of the
// result are the midpoints of M''s interior edges (so the Bezier map and the path metrics apply unchanged), and
// "with feature guidance" weights each quad's triangles by its sensitivity level (featureTriangleWeights).
// `knownSensitivity`: S_i of these inputs computed already (another run of the stage on the same scene, map and M:
// `evaluate` folds them up to three ways), used instead of casting the cube maps again.
FoldStageResult runFoldStage(const Project& project, const Scene& scene, const NavMesh& navmesh, const Atlas& atlas,
                             const FeatureMap& featureMap, bool featureGuidance, Context& context,
                             FoldMethod method = FoldMethod::MassSpring, const std::vector<double>* knownSensitivity = nullptr);

// The stage again after an edit, from `earlier` (a result of the same mesh and method): the tune loop (docs/method.md
// "Tune and see"). `sensitivity` is the new S_i (the earlier one when f did not change); the levels follow from it.
// The runs `guided` / `unguided` are solved again, each starting from its earlier positions moved into
// project.space (moveIntoRoom); the others keep their M' and are only measured again (their figures read S_i).
FoldStageResult refoldStage(const Project& project, const NavMesh& navmesh, const FoldStageResult& earlier,
                            std::vector<double> sensitivity, bool guided, bool unguided, Context& context);
// A point of room `from` at the same place relative to room `to` (scaled with the room's sides, which keeps a
// folding inside and its triangles' orientation).
glm::dvec2 moveIntoRoom(glm::dvec2 p, const PhysicalSpace& from, const PhysicalSpace& to);

// The whole of `foldvr fold` for a project (the subcommand and the editor's fold job): checks that the bake is
// fresh (InputError naming feature_map.bin otherwise), loads the scene's geometry, the navigation mesh as saved, the
// atlas and the feature map, runs the stage and, when the chosen run fitted, saves its results into the project's
// derived folder and marks the fold fresh. When it did not fit nothing is written: the caller reports
// chosen().report.problem.
struct FoldOptions {
    bool featureGuidance = true;       // which run is the project's folding (both are always solved)
    std::optional<FoldMethod> method;  // the project's (projectFoldMethod) unless set
};
FoldStageResult foldProject(const Project& project, const FoldOptions& options, Context& context);

// Writes `folded_navmesh.obj` (M' of the chosen run at the floor height, faces as in M) and `fold.json` (masses with
// rest and folded positions, S_i and level; springs with length ratios; spring pairs with angle changes; flipped and
// degenerate quads; the summary of both runs) into `folder`, atomically. docs/formats.md describes both.
void saveFoldResult(const std::string& folder, const NavMesh& navmesh, const FoldStageResult& result);

// The run `guided` of the stage (with feature guidance or without) as the Folding later stages read.
Folding foldingOf(const FoldStageResult& result, bool guided);

// The Table 1 summary as text lines (with / without feature guidance, reduction).
std::string formatFoldSummary(const FoldStageResult& result);

}  // namespace foldvr
