// Alg. 2 lines 2-11: forces of the mass-spring system (as gradients of one energy) and its implicit integration.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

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
constexpr double kShortSpring = 1e-9;     // metres: a spring this short has no direction
// Springs are Hookean down to 10 % of their rest length; below, a barrier (IPC's -(d - D)^2 ln(d / D), C2 at 10 %)
// stops them at 5 %. A spring of zero length has no direction, so the angles at its ends, and the bending forces
// (~1/length), would be undefined; without the barrier the warehouse fold stalls on such springs. Fractions of
// the rest length.
constexpr double kBarrierStartRatio = 0.10;
constexpr double kMinSpringRatio = 0.05;

double length(glm::dvec2 v) { return std::sqrt(v.x * v.x + v.y * v.y); }
double dot(glm::dvec2 a, glm::dvec2 b) { return a.x * b.x + a.y * b.y; }

double wrapAngle(double a) {
    while (a > M_PI) a -= 2 * M_PI;
    while (a <= -M_PI) a += 2 * M_PI;
    return a;
}

// d(theta)/d(a), d(theta)/d(b) for theta = angle(b - c) - angle(a - c); d/dc = -(both).
struct AngleGradient {
    glm::dvec2 da{0.0}, db{0.0};
    bool valid = false;
};
AngleGradient angleGradient(glm::dvec2 u, glm::dvec2 v) {
    AngleGradient g;
    const double uu = dot(u, u), vv = dot(v, v);
    if (uu < kShortSpring * kShortSpring || vv < kShortSpring * kShortSpring) return g;
    g.da = glm::dvec2(u.y, -u.x) / uu;
    g.db = glm::dvec2(-v.y, v.x) / vv;
    g.valid = true;
    return g;
}

using Triplets = std::vector<Eigen::Triplet<double>>;
}  // namespace

// The factorisation kept between steps (its symbolic analysis is reused).
struct FoldSolver::LdltSolver : Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> {
    Triplets triplets;  // the Hessian's entries, kept to reuse their memory
};

namespace {

// Adds the 2x2 block `h` between masses p and q (and its transpose when p != q) to the Hessian triplets.
void addBlock(Triplets& t, int p, int q, double h00, double h01, double h10, double h11) {
    t.emplace_back(2 * p, 2 * q, h00);
    t.emplace_back(2 * p, 2 * q + 1, h01);
    t.emplace_back(2 * p + 1, 2 * q, h10);
    t.emplace_back(2 * p + 1, 2 * q + 1, h11);
}


// The energy of the system at given positions, with forces (-gradient) and a positive semi-definite Hessian.
struct EnergyModel {
    const MassSpringSystem& system;
    const PhysicalSpace& space;
    double k, gain;
    const std::vector<double>& pairWeight;
    const std::vector<double>& pairScale2;

    // exact = false projects every term's Hessian to positive semi-definite (always a descent direction); exact =
    // true keeps the full Hessian, which converges quadratically near a stable equilibrium but may be indefinite.
    double evaluate(const std::vector<glm::dvec2>& x, std::vector<glm::dvec2>* forces, Triplets* hessian,
                    bool exact = false) const {
        double e = 0.0;
        if (forces) forces->assign(x.size(), glm::dvec2(0.0));
        for (size_t s = 0; s < system.springs.size(); ++s) {
            const int p = system.springs[s][0], q = system.springs[s][1];
            const glm::dvec2 d = x[size_t(q)] - x[size_t(p)];
            const double l = length(d), l0 = system.restLength[s];
            // Tension (Eq. 3) and the barrier below kBarrierStartRatio: energy, dE/dl, d2E/dl2.
            double energy = 0.5 * k * (l - l0) * (l - l0), dE = k * (l - l0), d2E = k;
            const double lMin = kMinSpringRatio * l0, D = (kBarrierStartRatio - kMinSpringRatio) * l0;
            if (l <= lMin) return std::numeric_limits<double>::infinity();  // only reached by trial steps
            if (l < lMin + D) {
                const double t = l - lMin, u = t - D, ln = std::log(t / D), kb = k;  // same stiffness as the spring
                energy -= kb * u * u * ln;
                dE -= kb * (2 * u * ln + u * u / t);
                d2E -= kb * (2 * ln + 4 * u / t - u * u / (t * t));
            }
            e += energy;
            const glm::dvec2 n = d / l;
            if (forces) {
                const glm::dvec2 t = dE * n;  // pulls p toward q when stretched
                (*forces)[size_t(p)] += t;
                (*forces)[size_t(q)] -= t;
            }
            if (hessian) {
                // d2E n n^T + (dE / l)(I - n n^T); the transverse term is dropped while negative (compressed), the
                // projection that keeps the matrix positive semi-definite and so Newton steps descending.
                const double tr = exact ? dE / l : std::max(0.0, dE / l);
                const double h00 = d2E * n.x * n.x + tr * (1 - n.x * n.x), h01 = (d2E - tr) * n.x * n.y;
                const double h11 = d2E * n.y * n.y + tr * (1 - n.y * n.y);
                addBlock(*hessian, p, p, h00, h01, h01, h11);
                addBlock(*hessian, q, q, h00, h01, h01, h11);
                addBlock(*hessian, p, q, -h00, -h01, -h01, -h11);
                addBlock(*hessian, q, p, -h00, -h01, -h01, -h11);
            }
        }
        // Spring pairs (Eq. 4-5). Gauss-Newton Hessian c g g^T (g = d theta / dx): always positive semi-definite.
        for (size_t i = 0; i < system.pairs.size(); ++i) {
            const auto& sp = system.pairs[i];
            const glm::dvec2 xc = x[size_t(sp.centre)], xa = x[size_t(sp.a)], xb = x[size_t(sp.b)];
            const PairForces f = deformationResistance(xc, xa, xb, sp.restAngle, pairWeight[i], pairScale2[i]);
            e += f.energy;
            if (forces) {
                (*forces)[size_t(sp.centre)] += f.onCentre;
                (*forces)[size_t(sp.a)] += f.onA;
                (*forces)[size_t(sp.b)] += f.onB;
            }
            if (hessian) {
                const AngleGradient g = angleGradient(xa - xc, xb - xc);  // zero (same pattern) when invalid
                const double c = pairWeight[i] * pairScale2[i];
                const std::array<int, 3> m{sp.centre, sp.a, sp.b};
                const std::array<glm::dvec2, 3> gv{-(g.da + g.db), g.da, g.db};
                for (int r = 0; r < 3; ++r)
                    for (int col = 0; col < 3; ++col)
                        addBlock(*hessian, m[size_t(r)], m[size_t(col)], c * gv[size_t(r)].x * gv[size_t(col)].x,
                                 c * gv[size_t(r)].x * gv[size_t(col)].y, c * gv[size_t(r)].y * gv[size_t(col)].x,
                                 c * gv[size_t(r)].y * gv[size_t(col)].y);
                if (exact) {
                    // c dtheta d2theta: theta = phi(v) - phi(u), u = a - c, v = b - c, phi the polar angle.
                    const auto hphi = [](glm::dvec2 w) {
                        const double r4 = dot(w, w) * dot(w, w);
                        return std::array<double, 3>{2 * w.x * w.y / r4, (w.y * w.y - w.x * w.x) / r4, -2 * w.x * w.y / r4};
                    };
                    const double cd = c * f.dtheta;
                    const auto hu = hphi(xa - xc), hv = hphi(xb - xc);
                    const auto add = [&](int p, int q, const std::array<double, 3>& h, double sign) {
                        addBlock(*hessian, p, q, sign * cd * h[0], sign * cd * h[1], sign * cd * h[1], sign * cd * h[2]);
                    };
                    add(sp.a, sp.a, hu, -1), add(sp.centre, sp.centre, hv, 1), add(sp.centre, sp.centre, hu, -1);
                    add(sp.a, sp.centre, hu, 1), add(sp.centre, sp.a, hu, 1);
                    add(sp.b, sp.b, hv, 1), add(sp.b, sp.centre, hv, -1), add(sp.centre, sp.b, hv, -1);
                }
            }
        }
        // Boundary: g k/2 d^2 outside P. Per violated local axis the Hessian is g k axis axis^T (exact).
        const double gk = gain * k;
        const glm::dvec2 ax = space.fromLocal({1.0, 0.0}) - space.centre, az = space.fromLocal({0.0, 1.0}) - space.centre;
        for (size_t i = 0; i < x.size(); ++i) {
            const glm::dvec2 l = space.toLocal(x[i]);
            const double ex = std::max(0.0, std::abs(l.x) - space.width / 2);
            const double ez = std::max(0.0, std::abs(l.y) - space.depth / 2);
            if (ex == 0.0 && ez == 0.0) {
                if (hessian) addBlock(*hessian, int(i), int(i), 0, 0, 0, 0);  // keeps the sparsity pattern fixed
                continue;
            }
            e += 0.5 * gk * (ex * ex + ez * ez);
            if (forces) (*forces)[i] += gk * (space.closestPoint(x[i]) - x[i]);
            if (hessian) {
                double h00 = 0, h01 = 0, h11 = 0;
                for (const auto& [active, a] : {std::pair{ex > 0, ax}, std::pair{ez > 0, az}})
                    if (active) {
                        h00 += gk * a.x * a.x;
                        h01 += gk * a.x * a.y;
                        h11 += gk * a.y * a.y;
                    }
                addBlock(*hessian, int(i), int(i), h00, h01, h01, h11);
            }
        }
        return e;
    }
};

}  // namespace

PairForces deformationResistance(glm::dvec2 centre, glm::dvec2 a, glm::dvec2 b, double restAngle, double weight,
                                 double lengthScale2) {
    PairForces f;
    const glm::dvec2 u = a - centre, v = b - centre;
    const AngleGradient g = angleGradient(u, v);
    if (!g.valid) return f;
    f.dtheta = wrapAngle(signedAngle(u, v) - restAngle);
    const double c = weight * lengthScale2;
    f.energy = 0.5 * c * f.dtheta * f.dtheta;
    f.onA = -c * f.dtheta * g.da;
    f.onB = -c * f.dtheta * g.db;
    f.onCentre = -(f.onA + f.onB);
    return f;
}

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
    const EnergyModel model{system_, space_, k_, gain_, pairWeight_, pairScale2_};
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
    const EnergyModel model{system_, space_, k_, gain_, pairWeight_, pairScale2_};
    ++iterations_;
    for (;;) {
        const double h = timeStep_, inertia = kUnitMass * (1.0 / (h * h) + params_.damping / h);
        // The exact Hessian when it is positive definite (quadratic convergence), else the projected one.
        if (!solver_) solver_ = std::make_unique<LdltSolver>();
        LdltSolver& solver = *solver_;
        // Trying the exact one costs a factorisation, so it is tried after it last worked, or every kExactRetry steps.
        const bool tryExact = exactWorked_ || iterations_ % kExactRetry == 0;
        for (const bool exact : {true, false}) {
            if (exact && !tryExact) continue;
            Triplets& triplets = solver_->triplets;  // reused: no 10^6-entry allocation per step
            triplets.clear();
            triplets.reserve(16 * system_.springs.size() + 72 * system_.pairs.size() + 6 * n);
            model.evaluate(x_, nullptr, &triplets, exact);
            for (size_t i = 0; i < 2 * n; ++i) triplets.emplace_back(int(i), int(i), inertia);
            Eigen::SparseMatrix<double> A(int(2 * n), int(2 * n));
            A.setFromTriplets(triplets.begin(), triplets.end());
            // The pattern never changes (every term always adds its blocks), so it is analysed once.
            if (!analysed_) {
                solver_->analyzePattern(A);
                analysed_ = true;
            }
            solver_->factorize(A);
            exactWorked_ = exact && solver.info() == Eigen::Success && solver.vectorD().minCoeff() > 0.0;
            if (exactWorked_) break;
        }
        Eigen::VectorXd rhs(int(2 * n));
        for (size_t i = 0; i < n; ++i) {
            const glm::dvec2 r = forces_[i] + (kUnitMass / h) * v_[i];
            rhs[int(2 * i)] = r.x;
            rhs[int(2 * i + 1)] = r.y;
        }
        Eigen::VectorXd dx;
        if (solver.info() == Eigen::Success) dx = solver.solve(rhs);
        const double slope = solver.info() == Eigen::Success ? -rhs.dot(dx) : 0.0;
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
