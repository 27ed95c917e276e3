#pragma once
// The PNG figures of report.html (cmd_evaluate_figures.cpp): feature layers on the floor plan, M and M' with the
// angle change per spring (Fig. 6), delta_g heat maps, conventional / with FG / without FG frames at the most and
// least feature-dense places (Fig. 7), refinement on / off (Fig. 8). Needs a current headless GL context.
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
};

// Writes the figures into `dir` and returns them in report order.
std::vector<ReportFigure> writeEvaluationFigures(const EvaluationInputs& in, const std::string& dir, Context& context);

}  // namespace foldvr::cli
