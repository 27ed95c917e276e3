// Alg. 2 lines 2-11: the mass-spring system's equilibrium, as the minimiser of its energy (the forces' potential)
// or, for comparison, by the paper's damped motion integrated implicitly.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include "fold_energy.h"
#include "fold_linear_solver.h"
#include "foldvr/core/fold/mass_spring.h"
#include "foldvr/runtime/errors.h"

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
// The minimiser's shift of the Hessian's diagonal, per unit stiffness (N/m per N/m): the least keeps the matrix
// positive definite where the energy is flat (a free translation once every mass is inside P, where no boundary
// term holds the mesh); a step that does not lower the energy multiplies it by kShiftGrowth, turning the step
// toward a short gradient step (Levenberg-Marquardt), and a full step divides it again. Past kMaxShift the step is
// under 1e-9 of the gradient's: a stall.
constexpr double kMinShift = 1e-6;
constexpr double kMaxShift = 1e9;
constexpr double kShiftGrowth = 16.0;
// Contained steps: the exact Hessian's own shift grows by kShiftGrowth when it is not positive definite and eases by
// this factor after a full step, so that it settles near the least shift that works instead of failing every other
// step (dimensionless).
constexpr double kExactShiftEase = 4.0;
// Metres: a mass this close to a wall of the contained steps' box is on it (their projection puts masses there
// exactly; this covers the round-off of P's local frame on coordinates of tens of metres).
constexpr double kOnWall = 1e-9;
// The pin of a held axis, as a multiple of the matrix's largest diagonal entry: its step is then ~1e-8 of the others',
// and is zeroed after the solve (dimensionless).
constexpr double kPinFactor = 1e8;

double length(glm::dvec2 v) { return std::sqrt(v.x * v.x + v.y * v.y); }
double dot(glm::dvec2 a, glm::dvec2 b) { return a.x * b.x + a.y * b.y; }

// Per spring pair: its weight k 2^(L a) (Eq. 5, L the level of its centre) and the product of its rest lengths.
void pairTerms(const MassSpringSystem& system, double a, double k, std::vector<double>& weight, std::vector<double>& scale2) {
    weight.clear();
    scale2.clear();
    weight.reserve(system.pairs.size());
    scale2.reserve(system.pairs.size());
    for (const auto& p : system.pairs) {
        weight.push_back(k * std::pow(2.0, double(system.levels[size_t(p.centre)]) * a));
        const glm::dvec2 c = system.rest[size_t(p.centre)];
        scale2.push_back(length(system.rest[size_t(p.a)] - c) * length(system.rest[size_t(p.b)] - c));
    }
}

// P's local axes in the top view: unit vectors along its width and its depth.
struct Axes {
    glm::dvec2 x, z;
};
Axes axesOf(const PhysicalSpace& space) {
    return {space.fromLocal({1.0, 0.0}) - space.centre, space.fromLocal({0.0, 1.0}) - space.centre};
}

// Per mass, the walls of `space` it is on and that its force pushes it against (bit 0: P's width axis, bit 1: its
// depth axis): the constraints active in a contained step.
std::vector<unsigned char> heldAxes(const PhysicalSpace& space, const std::vector<glm::dvec2>& x,
                                    const std::vector<glm::dvec2>& forces) {
    const Axes axes = axesOf(space);
    std::vector<unsigned char> held(x.size(), 0);
    for (size_t i = 0; i < x.size(); ++i) {
        const glm::dvec2 l = space.toLocal(x[i]);
        const double fx = dot(forces[i], axes.x), fz = dot(forces[i], axes.z);
        if ((l.x >= space.width / 2 - kOnWall && fx > 0) || (l.x <= -space.width / 2 + kOnWall && fx < 0)) held[i] |= 1;
        if ((l.y >= space.depth / 2 - kOnWall && fz > 0) || (l.y <= -space.depth / 2 + kOnWall && fz < 0)) held[i] |= 2;
    }
    return held;
}

PhysicalSpace grown(PhysicalSpace space, double margin) {
    space.width += 2 * margin;
    space.depth += 2 * margin;
    return space;
}

// v without its components along the held axes.
glm::dvec2 withoutHeld(glm::dvec2 v, unsigned char held, const Axes& axes) {
    if (held & 1) v -= dot(v, axes.x) * axes.x;
    if (held & 2) v -= dot(v, axes.z) * axes.z;
    return v;
}

}  // namespace

struct FoldSolver::Linear {
    explicit Linear(const MassSpringSystem& system) : hessian(fold_detail::buildHessianPattern(system)) {}
    fold_detail::HessianPattern hessian;
    fold_detail::SteppingLinearSolver solver;

    // (H + (inertia + exactShift for the exact one) I) dx = rhs at x, H exact when `tryExact` and positive definite,
    // else every term projected; `held` pins the step along those axes. Returns whether a positive definite matrix
    // was solved and sets `exactUsed`.
    bool solve(const fold_detail::EnergyModel& model, const std::vector<glm::dvec2>& x, bool tryExact, double inertia,
               double exactShift, const std::vector<unsigned char>* held, const Eigen::VectorXd& rhs,
               Eigen::VectorXd& dx, bool& exactUsed) {
        const Axes axes = axesOf(model.space);
        exactUsed = false;
        for (const bool exact : {true, false}) {
            if (exact && !tryExact) continue;
            model.evaluate(x, nullptr, &hessian, exact);
            double* values = hessian.matrix.valuePtr();
            const double add = inertia + (exact ? exactShift : 0.0);
            double largest = 0.0;
            for (const fold_detail::BlockSlot& d : hessian.diagonal) {
                values[d.column0] += add;
                values[d.column1 + 1] += add;
                largest = std::max({largest, values[d.column0], values[d.column1 + 1]});
            }
            if (held) {
                const double pin = kPinFactor * largest;
                for (size_t i = 0; i < held->size(); ++i)
                    for (const auto& [bit, a] : {std::pair{1, axes.x}, std::pair{2, axes.z}})
                        if ((*held)[i] & bit) {
                            const fold_detail::BlockSlot d = hessian.diagonal[i];
                            values[d.column0] += pin * a.x * a.x;
                            values[d.column0 + 1] += pin * a.x * a.y;
                            values[d.column1] += pin * a.x * a.y;
                            values[d.column1 + 1] += pin * a.y * a.y;
                        }
            }
            if (solver.solve(hessian.matrix, rhs, dx)) {
                exactUsed = exact;
                return true;
            }
        }
        return false;
    }
};

FoldSolver::FoldSolver(const MassSpringSystem& system, const PhysicalSpace& space, const FoldParameters& params,
                       double stiffness, std::optional<FoldDynamics> dynamics, const std::vector<glm::dvec2>& start,
                       double startGain)
    : system_(system), space_(space), box_(grown(space, kInsideMargin)), params_(params), dynamics_(dynamics),
      k_(stiffness), gain_(params.boundaryGain), timeStep_(kInitialTimeStep), shift_(kMinShift * stiffness),
      exactShift_(kMinShift * stiffness) {
    FOLDVR_CHECK(!dynamics || (dynamics->damping >= 0 && std::isfinite(dynamics->damping)), "damping must be non-negative");
    FOLDVR_CHECK(stiffness > 0 && std::isfinite(stiffness), "stiffness must be positive");
    FOLDVR_CHECK(params.boundaryGain > 0, "boundary gain must be positive");
    FOLDVR_CHECK(system.levels.size() == system.rest.size(), "one sensitivity level per mass");
    pairTerms(system, params.sensitivityExponent, k_, pairWeight_, pairScale2_);
    // M as it is, its bounding box centred on P (pre-scaling would give a trivial, fully compressed equilibrium).
    const glm::dvec2 shift = space.centre - system.meshBoundsCentre;
    x_.reserve(system.rest.size());
    for (const glm::dvec2& r : system.rest) x_.push_back(r + shift);
    if (!start.empty()) {
        FOLDVR_CHECK(start.size() == x_.size(), "one start position per mass");
        x_ = start;
        if (startGain > 0.0) gain_ = std::min(startGain, kMaxGainFactor * params.boundaryGain);
        // From an earlier equilibrium (every mass within kInsideMargin of P): contained steps (stepContained).
        contained_ = !dynamics_ && std::all_of(x_.begin(), x_.end(),
                                               [&](glm::dvec2 p) { return space.distanceOutside(p) <= kInsideMargin; });
    }
    v_.assign(x_.size(), glm::dvec2(0.0));
    updateForces();
    checkStop();
    // A warm start may begin at an equilibrium: it ends there as any other, inside P.
    if (!dynamics_ && converged()) {
        equilibrium_ = x_;
        projectIntoSpace();
    }
}

FoldSolver::~FoldSolver() = default;
FoldSolver::FoldSolver(FoldSolver&&) noexcept = default;

void FoldSolver::updateForces() {
    const fold_detail::EnergyModel model{system_, space_, k_, gain_, pairWeight_, pairScale2_};
    energy_ = model.evaluate(x_, &forces_, nullptr);
    maxForce_ = 0.0;
    if (contained_) {
        // The walls' reaction balances what pushes a mass against them: only the rest has to vanish.
        const Axes axes = axesOf(space_);
        const std::vector<unsigned char> held = heldAxes(box_, x_, forces_);
        for (size_t i = 0; i < x_.size(); ++i)
            maxForce_ = std::max(maxForce_, length(withoutHeld(forces_[i], held[i], axes)));
        return;
    }
    for (const glm::dvec2& f : forces_) maxForce_ = std::max(maxForce_, length(f));
}

// The minimiser's tolerance is per unit stiffness, so that every k stops at the same point (its steps do not depend
// on k: forces and Hessian both scale with it); the dynamics keep the paper's absolute one.
double FoldSolver::forceTolerance() const { return dynamics_ ? params_.tolerance : params_.tolerance * k_; }

bool FoldSolver::equilibrium() const { return maxForce_ < forceTolerance() && maxSpeed_ < params_.tolerance; }

bool FoldSolver::converged() const { return equilibrium() && massesOutside() == 0; }

double FoldSolver::maxOutside() const {
    double worst = 0.0;
    for (const glm::dvec2& p : x_) worst = std::max(worst, space_.distanceOutside(p));
    return worst;
}

size_t FoldSolver::massesOutside() const {
    size_t n = 0;
    // Contained steps hold the masses within the margin along each of P's axes (box_), on its corners too.
    for (const glm::dvec2& p : x_)
        n += (contained_ ? box_.distanceOutside(p) > kOnWall : space_.distanceOutside(p) > kInsideMargin) ? 1 : 0;
    return n;
}

void FoldSolver::step() {
    if (finished()) return;
    if (contained_) stepContained();
    else stepPenalty();
    maxSpeed_ = 0.0;
    for (const glm::dvec2& v : v_) maxSpeed_ = std::max(maxSpeed_, length(v));
    updateForces();
    checkStop();
    if (!dynamics_ && converged()) {
        equilibrium_ = x_;
        projectIntoSpace();
    }
}

// A warm start's step: projected Newton (Bertsekas 1982) on the same energy, penalty included (so the same minimiser
// as a solve from M), with the masses held inside box_. Masses on a wall of box_ and pushed against it are held
// along its normal; the others take the Newton step, and every mass is put back into box_ along the line search's
// arc, the Armijo test measured on the projected move. The exact Hessian is tried at every step, shifted just
// enough to be positive definite, since a warm start begins near a minimum where it models the energy best; the
// box keeps its full steps from carrying masses far past P's boundary, where the penalty's curvature begins
// (docs/method.md "Warm starts").
void FoldSolver::stepContained() {
    const size_t n = x_.size();
    const fold_detail::EnergyModel model{system_, space_, k_, gain_, pairWeight_, pairScale2_};
    ++iterations_;
    if (!linear_) linear_ = std::make_unique<Linear>(system_);
    const Axes axes = axesOf(space_);
    const std::vector<unsigned char> held = heldAxes(box_, x_, forces_);
    Eigen::VectorXd rhs(int(2 * n));
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec2 f = withoutHeld(forces_[i], held[i], axes);
        rhs[int(2 * i)] = f.x;
        rhs[int(2 * i + 1)] = f.y;
    }
    std::vector<glm::dvec2> y(n);
    for (;;) {
        Eigen::VectorXd dx;
        bool exactUsed = false;
        const bool solved = linear_->solve(model, x_, true, shift_, exactShift_, &held, rhs, dx, exactUsed);
        if (!exactUsed) exactShift_ = std::min(kMaxShift * k_, exactShift_ * kShiftGrowth);
        exactWorked_ = exactUsed;
        bool accepted = false;
        double alpha = 1.0;
        if (solved && rhs.dot(dx) > 0.0) {
            for (int halving = 0; halving <= kMaxHalvings && !accepted; ++halving, alpha *= 0.5) {
                double slope = 0.0;  // the energy's first-order change along the projected move
                for (size_t i = 0; i < n; ++i) {
                    const glm::dvec2 d = withoutHeld({dx[int(2 * i)], dx[int(2 * i + 1)]}, held[i], axes);
                    y[i] = box_.closestPoint(x_[i] + alpha * d);
                    slope -= dot(forces_[i], y[i] - x_[i]);
                }
                accepted = slope < 0.0 && model.evaluate(y, nullptr, nullptr) - energy_ <= kArmijo * slope;
            }
            alpha *= 2.0;  // undo the last halving of the loop
        }
        if (accepted) {
            x_ = y;
            if (alpha == 1.0) {
                shift_ = std::max(kMinShift * k_, shift_ / kShiftGrowth);
                if (exactUsed) exactShift_ = std::max(kMinShift * k_, exactShift_ / kExactShiftEase);
            }
            return;
        }
        if (shift_ >= kMaxShift * k_) {
            problem_ = "stalled after " + std::to_string(iterations_) + " iterations with a residual force of " +
                       std::to_string(maxForce_) + " N (k = " + std::to_string(k_) + ")";
            return;
        }
        shift_ *= kShiftGrowth;
    }
}

// Minimiser: (H + s I) dx = F, s the Levenberg-Marquardt shift, with a line search on E. Dynamics: backward Euler
// for m dv/dt = F(x) - c m v, linearised at x: (m (1/h^2 + c/h) I + H) dx = F + (m/h) v, the line search on the
// step's incremental potential G(y) = m (1/h^2 + c/h)/2 |y - x|^2 - (m/h) v.(y - x) + E(y), whose minimiser is the
// exact backward-Euler step, so every accepted step lowers G (unconditionally stable). Both are the same code with
// the inertia and momentum terms zero for the minimiser.
void FoldSolver::stepPenalty() {
    const size_t n = x_.size();
    const fold_detail::EnergyModel model{system_, space_, k_, gain_, pairWeight_, pairScale2_};
    ++iterations_;
    for (;;) {
        // Dynamics: the inertia and velocity of a backward-Euler step of length h. Minimiser: no motion, only the
        // shift (a Newton step on E with Levenberg-Marquardt damping).
        const double h = timeStep_;
        const double inertia = dynamics_ ? kUnitMass * (1.0 / (h * h) + dynamics_->damping / h) : shift_;
        const double momentum = dynamics_ ? kUnitMass / h : 0.0;
        Eigen::VectorXd rhs(int(2 * n));
        for (size_t i = 0; i < n; ++i) {
            const glm::dvec2 r = forces_[i] + momentum * v_[i];
            rhs[int(2 * i)] = r.x;
            rhs[int(2 * i + 1)] = r.y;
        }
        // The exact Hessian when it is positive definite (quadratic convergence), else the projected one. Trying the
        // exact one may cost a factorisation, so it is tried after it last worked, or every kExactRetry steps.
        if (!linear_) linear_ = std::make_unique<Linear>(system_);
        const bool tryExact = exactWorked_ || iterations_ % kExactRetry == 0;
        Eigen::VectorXd dx;
        const bool solved = linear_->solve(model, x_, tryExact, inertia, 0.0, nullptr, rhs, dx, exactWorked_);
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
                    move += dynamics_ ? 0.5 * inertia * dot(d, d) - momentum * dot(v_[i], d) : 0.0;
                }
                const double g = move + model.evaluate(y, nullptr, nullptr) - energy_;
                accepted = g <= kArmijo * alpha * slope;
            }
            alpha *= 2.0;  // undo the last halving of the loop
        }
        if (accepted) {
            if (dynamics_)
                for (size_t i = 0; i < n; ++i) v_[i] = (y[i] - x_[i]) / h;
            x_ = std::move(y);
            if (alpha == 1.0) {
                if (dynamics_) timeStep_ = std::min(kMaxTimeStep, timeStep_ * kTimeStepGrowth);
                else shift_ = std::max(kMinShift * k_, shift_ / kShiftGrowth);
            }
            break;
        }
        if (!dynamics_) {  // the minimiser: no descent along this step, so a shorter one closer to the gradient
            if (shift_ < kMaxShift * k_) {
                shift_ *= kShiftGrowth;
                continue;
            }
            problem_ = "stalled after " + std::to_string(iterations_) + " iterations with a residual force of " +
                       std::to_string(maxForce_) + " N (k = " + std::to_string(k_) + ")";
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
}

// The penalty leaves masses at most kInsideMargin outside P at equilibrium; the minimiser's result is put inside
// exactly, so that containment is a hard constraint of the folding (docs/method.md "Step 2 solved directly"). The
// move is under a centimetre, so the reported force and energy are those of the equilibrium just found.
void FoldSolver::projectIntoSpace() {
    for (glm::dvec2& x : x_)
        if (space_.distanceOutside(x) > 0.0) x = space_.closestPoint(x);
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
    const bool nearEquilibrium = maxForce_ < kIntermediateTolerance * forceTolerance() &&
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
