// Alg. 2 run "multiple times, initializing the mass-spring system with different stiffness coefficients": one
// FoldSolver per k, keeping the fitted equilibrium whose spring-pair angles changed the least.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <memory>
#include <sstream>
#include <thread>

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

// Runs the solver for one k to its end; cancellation is polled between steps.
FoldReport runStiffness(const MassSpringSystem& system, const PhysicalSpace& space, const FoldParameters& params,
                        double k, Context& context) {
    FoldSolver solver(system, space, params, k);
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
                       Context& context) {
    FOLDVR_CHECK(!params.stiffnessSet.empty(), "the stiffness set is empty");
    const size_t total = params.stiffnessSet.size();
    context.progress("fold", 0, total);
    // The runs are independent, so they share the cores; each result lands in its own slot and the choice below
    // reads them in the order of the stiffness set, so the outcome does not depend on the thread count.
    std::vector<FoldReport> runs(total);
    std::vector<std::exception_ptr> errors(total);
    std::atomic<size_t> next{0}, done{0};
    const auto work = [&](Context& runContext, bool reportsProgress) {
        for (size_t run; (run = next.fetch_add(1)) < total;) {
            try {
                runs[run] = runStiffness(system, space, params, params.stiffnessSet[run], runContext);
            } catch (...) {
                errors[run] = std::current_exception();
                context.requestCancel();  // the other runs stop early; the error is rethrown below
            }
            const size_t finished = done.fetch_add(1) + 1;
            if (reportsProgress) context.progress("fold", finished, total);
        }
    };
    const size_t threads = std::min<size_t>(total, std::max(1u, std::thread::hardware_concurrency()));
    std::vector<std::thread> helpers;
    std::vector<std::unique_ptr<ChildContext>> children;
    // Every run logs through a child context (serialised); only this thread reports progress.
    for (size_t t = 0; t < threads; ++t) children.push_back(std::make_unique<ChildContext>(context));
    for (size_t t = 1; t < threads; ++t) helpers.emplace_back(work, std::ref(*children[t]), false);
    work(*children[0], true);
    for (std::thread& t : helpers) t.join();
    // The first real error, not the cancellations it caused in the other runs.
    std::exception_ptr first;
    for (const std::exception_ptr& e : errors) {
        if (!e) continue;
        try {
            std::rethrow_exception(e);
        } catch (const Cancelled&) {
            if (!first) first = e;
        } catch (...) {
            std::rethrow_exception(e);
        }
    }
    if (first) std::rethrow_exception(first);

    FoldReport best;
    bool haveBest = false;
    std::string problems;
    for (size_t run = 0; run < total; ++run) {
        FoldReport& r = runs[run];
        if (!r.fitted)
            problems += (problems.empty() ? "k = " : "; k = ") + std::to_string(params.stiffnessSet[run]) + ": " + r.problem;
        // Fitted beats unfitted; among fitted the least total angle change, among unfitted the least outside. Strict
        // comparisons keep the first of equals, so the choice depends only on the order of the stiffness set.
        const bool better = !haveBest || (r.fitted && !best.fitted) ||
                            (r.fitted && best.fitted && r.totalAngleChange < best.totalAngleChange) ||
                            (!r.fitted && !best.fitted && r.maxOutside < best.maxOutside);
        if (better) {
            best = std::move(r);
            haveBest = true;
        }
    }
    if (!best.fitted) best.problem = "no stiffness value fitted M into P: " + problems;
    return best;
}

}  // namespace foldvr
