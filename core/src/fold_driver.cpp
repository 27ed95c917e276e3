// Alg. 2 run "multiple times, initializing the mass-spring system with different stiffness coefficients": one
// FoldSolver per k, keeping the fitted equilibrium whose spring-pair angles changed the least.
#include <cmath>
#include <sstream>

#include "foldvr/context.h"
#include "foldvr/errors.h"
#include "foldvr/mass_spring.h"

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
    r.pairAngleChange = pairAngleChanges(system, r.positions);
    for (double d : r.pairAngleChange) r.totalAngleChange += d;
    r.springLengthRatio = springLengthRatios(system, r.positions);
    return r;
}

}  // namespace

FoldReport foldNavMesh(const MassSpringSystem& system, const PhysicalSpace& space, const FoldParameters& params,
                       Context& context) {
    FOLDVR_CHECK(!params.stiffnessSet.empty(), "the stiffness set is empty");
    FoldReport best;
    bool haveBest = false;
    double bestOutside = 0.0;
    std::string problems;
    const size_t total = params.stiffnessSet.size();
    context.progress("fold", 0, total);
    for (size_t run = 0; run < total; ++run) {
        const double k = params.stiffnessSet[run];
        FoldSolver solver(system, space, params, k);
        while (!solver.finished()) {
            context.throwIfCancelled();
            solver.step();
        }
        FoldReport r = reportOf(system, solver);
        std::ostringstream m;
        m << "fold k = " << k << ": " << (r.fitted ? "fitted" : "not fitted") << " after " << r.iterations
          << " iterations, total angle change " << r.totalAngleChange << " deg, boundary gain " << r.boundaryGain
          << " x k";
        context.info(m.str());
        if (!r.fitted) problems += (problems.empty() ? "k = " : "; k = ") + std::to_string(k) + ": " + r.problem;
        const double outside = solver.maxOutside();
        // Fitted beats unfitted; among fitted the least total angle change, among unfitted the least outside. Strict
        // comparisons keep the first of equals, so the choice depends only on the order of the stiffness set.
        const bool better = !haveBest || (r.fitted && !best.fitted) ||
                            (r.fitted && best.fitted && r.totalAngleChange < best.totalAngleChange) ||
                            (!r.fitted && !best.fitted && outside < bestOutside);
        if (better) {
            best = std::move(r);
            bestOutside = outside;
            haveBest = true;
        }
        context.progress("fold", run + 1, total);
    }
    if (!best.fitted) best.problem = "no stiffness value fitted M into P: " + problems;
    return best;
}

}  // namespace foldvr
