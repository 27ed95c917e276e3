#pragma once
// The PNG figures of report.html (cmd_evaluate_figures.cpp): feature layers on the floor plan, M and M' with the
// angle change per spring (Fig. 6), delta_g heat maps, conventional / with FG / without FG frames at the most and
// least feature-dense places (Fig. 7), refinement on / off (Fig. 8),
// and with the baselines: mass-spring FG / isometric / isometric FG frames at the same places (Fig. 9) and the S2C
// physical trajectory. Needs a current headless GL context.
#include <string>
#include <vector>

#include "foldvr/atlas.h"
#include "foldvr/evaluation.h"
#include "foldvr/evaluation_report.h"
#include "foldvr/feature_bake.h"
#include "foldvr/mass_spring.h"
#include "foldvr/navmesh.h"
#include "foldvr/project.h"
#include "foldvr/scene.h"
#include "foldvr/steer_to_center.h"

namespace foldvr::cli {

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

// Writes the figures into `dir` and returns them in report order.
std::vector<ReportFigure> writeEvaluationFigures(const EvaluationInputs& in, const std::string& dir, Context& context);

}  // namespace foldvr::cli
