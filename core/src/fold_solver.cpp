// Alg. 2 lines 2-11: forces of the mass-spring system (as gradients of one energy) and its implicit integration.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include "fold_energy.h"
#include "fold_linear_solver.h"
#include "foldvr/errors.h"
#include "foldvr/mass_spring.h"

namespace foldvr {
namespace {

constexpr double kUnitMass = 1.0;  // kg; the paper gives all masses the same value, only k/m matters
// Seconds. The first step follows the dynamics: a 1 kg mass on the stiffest default spring (4 N/m) oscillates with a
// period of ~3 s, so 0.1 s resolves it; k thereby shapes the early path and so which local equilibrium is reached.
constexpr double kInitialTimeStep = 0.1;
constexpr double kTimeStepGrowth = 2.0;   // per full (unshortened) step: pseudo-transient continuation
constexpr double kMaxTimeStep = 1e6;      // seconds; inertia then ~1e-12 N/m, the step is a Newton step
constexpr double kMinTimeStep = 1e-8;     // seconds; below this a step that cannot lower the energy means a stall
constexpr double kArmijo = 1e-4;          // sufficient decrease of the line search (dimensionless, the usual value)
constexpr int kMaxHalvings = 30;          // line search halvings (step scaled down to ~1e-9)
// The boundary gain may grow to 1024x FoldParameters::boundaryGain (2^10): at equilibrium a mass stays outside by
// (outward force) / (g k), so this is what brings ~0.5 m of penalty overshoot (a 25 m room into 4 m) under 1 cm.
constexpr double kMaxGainFactor = 1024.0;
// The gain is raised at an intermediate equilibrium, forces under this multiple of the tolerance: enough to see that
// masses stay outside, without converging each intermediate gain fully (dimensionless).
constexpr double kIntermediateTolerance = 100.0;
constexpr size_t kExactRetry = 8;         // steps between tries of the exact Hessian while it is indefinite

double length(glm::dvec2 v) { return std::sqrt(v.x * v.x + v.y * v.y); }
double dot(glm::dvec2 a, glm::dvec2 b) { return a.x * b.x + a.y * b.y; }

}  // namespace

struct FoldSolver::Linear {
    explicit Linear(const MassSpringSystem& system) : hessian(fold_detail::buildHessianPattern(system)) {}
    fold_detail::HessianPattern hessian;
    fold_detail::SteppingLinearSolver solver;
};

FoldSolver::FoldSolver(const MassSpringSystem& system, const PhysicalSpace& space, const FoldParameters& params,
                       double stiffness)
    : system_(system), space_(space), params_(params), k_(stiffness), gain_(params.boundaryGain),
      timeStep_(kInitialTimeStep) {
    FOLDVR_CHECK(stiffness > 0 && std::isfinite(stiffness), "stiffness must be positive");
    FOLDVR_CHECK(params.boundaryGain > 0, "boundary gain must be positive");
    FOLDVR_CHECK(system.levels.size() == system.rest.size(), "one sensitivity level per mass");
    pairWeight_.reserve(system.pairs.size());
    pairScale2_.reserve(system.pairs.size());
    for (const auto& p : system.pairs) {
        pairWeight_.push_back(k_ * std::pow(2.0, double(system.levels[size_t(p.centre)]) * params.a));
        const glm::dvec2 c = system.rest[size_t(p.centre)];
        pairScale2_.push_back(length(system.rest[size_t(p.a)] - c) * length(system.rest[size_t(p.b)] - c));
    }
    // M as it is, its bounding box centred on P (pre-scaling would give a trivial, fully compressed equilibrium).
    const glm::dvec2 shift = space.centre - system.meshBoundsCentre;
    x_.reserve(system.rest.size());
    for (const glm::dvec2& r : system.rest) x_.push_back(r + shift);
    v_.assign(x_.size(), glm::dvec2(0.0));
    updateForces();
    checkStop();
}

FoldSolver::~FoldSolver() = default;
FoldSolver::FoldSolver(FoldSolver&&) noexcept = default;

void FoldSolver::updateForces() {
    const fold_detail::EnergyModel model{system_, space_, k_, gain_, pairWeight_, pairScale2_};
    energy_ = model.evaluate(x_, &forces_, nullptr);
    maxForce_ = 0.0;
    for (const glm::dvec2& f : forces_) maxForce_ = std::max(maxForce_, length(f));
}

bool FoldSolver::equilibrium() const { return maxForce_ < params_.tolerance && maxSpeed_ < params_.tolerance; }

bool FoldSolver::converged() const { return equilibrium() && massesOutside() == 0; }

double FoldSolver::maxOutside() const {
    double worst = 0.0;
    for (const glm::dvec2& p : x_) worst = std::max(worst, space_.distanceOutside(p));
    return worst;
}

size_t FoldSolver::massesOutside() const {
    size_t n = 0;
    for (const glm::dvec2& p : x_) n += space_.distanceOutside(p) > kInsideMargin ? 1 : 0;
    return n;
}

// Backward Euler for m dv/dt = F(x) - c m v, linearised at x: (m (1/h^2 + c/h) I + H) dx = F + (m/h) v. The
// line search minimises the step's incremental potential G(y) = m (1/h^2 + c/h)/2 |y - x|^2 - (m/h) v.(y - x) +
// E(y), whose minimiser is the exact backward-Euler step, so every accepted step lowers G (unconditionally stable).
void FoldSolver::step() {
    if (finished()) return;
    const size_t n = x_.size();
    const fold_detail::EnergyModel model{system_, space_, k_, gain_, pairWeight_, pairScale2_};
    ++iterations_;
    for (;;) {
        const double h = timeStep_, inertia = kUnitMass * (1.0 / (h * h) + params_.damping / h);
        Eigen::VectorXd rhs(int(2 * n));
        for (size_t i = 0; i < n; ++i) {
            const glm::dvec2 r = forces_[i] + (kUnitMass / h) * v_[i];
            rhs[int(2 * i)] = r.x;
            rhs[int(2 * i + 1)] = r.y;
        }
        // The exact Hessian when it is positive definite (quadratic convergence), else the projected one.
        if (!linear_) linear_ = std::make_unique<Linear>(system_);
        fold_detail::HessianPattern& hessian = linear_->hessian;
        // Trying the exact one may cost a factorisation, so it is tried after it last worked, or every kExactRetry
        // steps.
        const bool tryExact = exactWorked_ || iterations_ % kExactRetry == 0;
        Eigen::VectorXd dx;
        bool solved = false;
        for (const bool exact : {true, false}) {
            if (exact && !tryExact) continue;
            model.evaluate(x_, nullptr, &hessian, exact);
            double* values = hessian.matrix.valuePtr();
            for (const fold_detail::BlockSlot& d : hessian.diagonal) {
                values[d.column0] += inertia;
                values[d.column1 + 1] += inertia;
            }
            solved = linear_->solver.solve(hessian.matrix, rhs, dx);
            exactWorked_ = exact && solved;
            if (solved) break;
        }
        const double slope = solved ? -rhs.dot(dx) : 0.0;
        bool accepted = false;
        double alpha = 1.0;
        std::vector<glm::dvec2> y(n);
        if (slope < 0.0) {
            for (int halving = 0; halving <= kMaxHalvings && !accepted; ++halving, alpha *= 0.5) {
                double move = 0.0;  // inertia and velocity terms of G(y) - G(x)
                for (size_t i = 0; i < n; ++i) {
                    const glm::dvec2 d(alpha * dx[int(2 * i)], alpha * dx[int(2 * i + 1)]);
                    y[i] = x_[i] + d;
                    move += 0.5 * inertia * dot(d, d) - (kUnitMass / h) * dot(v_[i], d);
                }
                const double g = move + model.evaluate(y, nullptr, nullptr) - energy_;
                accepted = g <= kArmijo * alpha * slope;
            }
            alpha *= 2.0;  // undo the last halving of the loop
        }
        if (accepted) {
            for (size_t i = 0; i < n; ++i) v_[i] = (y[i] - x_[i]) / h;
            x_ = std::move(y);
            if (alpha == 1.0) timeStep_ = std::min(kMaxTimeStep, timeStep_ * kTimeStepGrowth);
            break;
        }
        // No descent at this time step (round-off near a minimum, or a poor linearisation): shorten it, which
        // turns the step toward a small damped gradient step.
        if (timeStep_ <= kMinTimeStep) {
            v_.assign(n, glm::dvec2(0.0));
            maxSpeed_ = 0.0;
            if (!equilibrium()) {
                std::ostringstream m;
                m << "stalled after " << iterations_ << " iterations with a residual force of " << maxForce_
                  << " N (k = " << k_ << ")";
                problem_ = m.str();
            }
            break;
        }
        timeStep_ = std::max(kMinTimeStep, timeStep_ / 4.0);
    }
    maxSpeed_ = 0.0;
    for (const glm::dvec2& v : v_) maxSpeed_ = std::max(maxSpeed_, length(v));
    updateForces();
    checkStop();
}

std::string FoldSolver::outsideText() const {
    std::ostringstream m;
    m << massesOutside() << " of " << x_.size() << " masses outside P (by up to " << maxOutside() << " m)";
    return m.str();
}

void FoldSolver::checkStop() {
    if (!problem_.empty()) {
        problem_ += "; " + outsideText();  // a stall found in step()
        return;
    }
    if (converged()) return;
    const bool nearEquilibrium = maxForce_ < kIntermediateTolerance * params_.tolerance &&
                                 maxSpeed_ < kIntermediateTolerance * params_.tolerance;
    const double maxGain = kMaxGainFactor * params_.boundaryGain;
    if (nearEquilibrium && massesOutside() > 0 && gain_ < maxGain) {
        // Outside distance scales as 1/g: jump straight to the gain that would bring the worst mass to half the
        // margin (at least doubling, at most the cap), rather than re-equilibrating at every doubling.
        const double factor = std::max(2.0, maxOutside() / (0.5 * kInsideMargin));
        gain_ = std::min(maxGain, gain_ * factor);
        updateForces();
        return;
    }
    if (equilibrium() && massesOutside() > 0) {
        std::ostringstream m;
        m << "does not fit: " << outsideText() << " at equilibrium with boundary gain " << gain_ << " x k (k = " << k_
          << ", " << kMaxGainFactor << "x the parameter); enlarge P or coarsen M";
        problem_ = m.str();
        return;
    }
    if (iterations_ >= size_t(std::max(params_.maxIterations, 0))) {
        std::ostringstream m;
        m << "iteration limit " << params_.maxIterations << " reached (k = " << k_ << ", residual force " << maxForce_
          << " N): " << outsideText();
        problem_ = m.str();
    }
}

}  // namespace foldvr
