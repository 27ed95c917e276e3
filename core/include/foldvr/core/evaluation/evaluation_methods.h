#pragma once
// The method comparison of `foldvr evaluate` (docs/evaluation.md "Comparison of methods"): the paper's
// mass-spring folding with and without feature guidance, the isometric (SAM-style) baseline with and without feature
// weights, and Steer-to-Center, on the same scene and the same walk (the walkthrough's covering path). The rows keep
// the times to compute apart: metrics.json gets the metrics (reproducible), timings.json the seconds.
#include <string>
#include <vector>

#include "foldvr/core/evaluation/evaluation.h"
#include "foldvr/core/evaluation/steer_to_center.h"

namespace foldvr {

class NavMesh;
struct Project;

// Row keys and labels, in report order.
inline constexpr const char* kMethodKeys[] = {"mass_spring_fg", "mass_spring", "isometric", "isometric_fg", "s2c"};
inline constexpr const char* kMethodLabels[] = {"mass-spring with FG", "mass-spring without FG", "isometric (SAM-style)",
                                                "isometric with FG", "S2C"};

// S2C along the evaluation's walk: the covering path of `foldvr walk`, one simulated step per walkthrough frame
// (as `foldvr simulate`), with OpenRDW's defaults. `seconds` receives the simulation's time.
SteerToCenterResult simulateEvaluationWalk(const Project& project, const NavMesh& navmesh, double& seconds);

// A folding's row: its metrics, no resets, its fold solve's time.
MethodRow foldingRow(size_t index, const RunMetrics& metrics, double seconds);
// The S2C row: no M', translation gain 1 (S2C steers with rotation and curvature only), its resets.
MethodRow steerToCenterRow(const SteerToCenterResult& walk, double seconds);
// The row of a project's own folding where it is none of the rows above (the isometric folding with the walking
// term, docs/method.md "Which folding keeps walking length"): its chosen run, labelled by whether that run is guided.
MethodRow projectFoldingRow(const RunMetrics& metrics, double seconds, bool featureGuidance);

// Crumpled spring pairs of a folding's row (the fraction of Table 1's pairs turned past the crumple angle).
size_t crumpledPairs(const RunMetrics& metrics);

// timings.json (docs/formats.md): the seconds of every row, apart from metrics.json because they vary run to run.
std::string methodTimingsJson(const EvaluationResult& result);

}  // namespace foldvr
