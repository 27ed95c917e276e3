// Step 2's driver: the minimiser of the mass-spring energy for one stiffness (docs/method.md "Step 2 solved
// directly": every k gives the same one, so the paper's runs over a set of k have nothing left to choose from).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "foldvr/core/fold/mass_spring.h"
#include "foldvr/core/project/context.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {

std::vector<double> pairAngleChanges(const MassSpringSystem& system, const std::vector<glm::dvec2>& positions) {
    FOLDVR_CHECK(positions.size() == system.rest.size(), "one position per mass");
    std::vector<double> change;
    change.reserve(system.pairs.size());
    for (const auto& p : system.pairs) {
        const glm::dvec2 c = positions[size_t(p.centre)];
        double d = signedAngle(positions[size_t(p.a)] - c, positions[size_t(p.b)] - c) - p.restAngle;
        d = std::remainder(d, 2 * M_PI);  // into [-pi, pi]
        change.push_back(std::abs(d) * 180.0 / M_PI);
    }
    return change;
}

std::vector<double> springLengthRatios(const MassSpringSystem& system, const std::vector<glm::dvec2>& positions) {
    FOLDVR_CHECK(positions.size() == system.rest.size(), "one position per mass");
    std::vector<double> ratio;
    ratio.reserve(system.springs.size());
    for (size_t s = 0; s < system.springs.size(); ++s) {
        const glm::dvec2 d = positions[size_t(system.springs[s][1])] - positions[size_t(system.springs[s][0])];
        ratio.push_back(std::sqrt(d.x * d.x + d.y * d.y) / system.restLength[s]);
    }
    return ratio;
}

namespace {

FoldReport reportOf(const MassSpringSystem& system, const FoldSolver& solver) {
    FoldReport r;
    r.fitted = solver.converged();
    r.stiffness = solver.stiffness();
    r.iterations = solver.iterations();
    r.boundaryGain = solver.boundaryGain();
    r.problem = solver.problem();
    r.positions = solver.positions();
    r.equilibriumPositions = solver.equilibriumPositions();
    r.pairAngleChange = pairAngleChanges(system, r.positions);
    for (double d : r.pairAngleChange) r.totalAngleChange += d;
    r.springLengthRatio = springLengthRatios(system, r.positions);
    return r;
}

// Runs the solver for one k to its end; cancellation is polled between steps.
FoldReport runStiffness(const MassSpringSystem& system, const PhysicalSpace& space, const FoldParameters& params,
                        double k, Context& context, const std::vector<glm::dvec2>& start, double startGain) {
    FoldSolver solver(system, space, params, k, std::nullopt, start, startGain);
    while (!solver.finished()) {
        context.throwIfCancelled();
        solver.step();
    }
    FoldReport r = reportOf(system, solver);
    r.maxOutside = solver.maxOutside();
    std::ostringstream m;
    m << "fold k = " << k << ": " << (r.fitted ? "fitted" : "not fitted") << " after " << r.iterations
      << " iterations, total angle change " << r.totalAngleChange << " deg, boundary gain " << r.boundaryGain << " x k";
    context.info(m.str());
    return r;
}

}  // namespace

FoldReport foldNavMesh(const MassSpringSystem& system, const PhysicalSpace& space, const FoldParameters& params,
                       Context& context, const std::vector<glm::dvec2>& start, double startGain) {
    context.progress("fold", 0, 1);
    FoldReport r = runStiffness(system, space, params, kFoldStiffness, context, start, startGain);
    context.progress("fold", 1, 1);
    if (!r.fitted) r.problem = "M does not fit into P: " + r.problem;
    return r;
}

}  // namespace foldvr
