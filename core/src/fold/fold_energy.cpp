// The energy of Alg. 2's forces (mass_spring.h), its gradient and its Hessian on a fixed sparsity pattern.
#include "fold_energy.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

constexpr double kShortSpring = 1e-9;  // metres: a spring this short has no direction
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

namespace fold_detail {

HessianPattern buildHessianPattern(const MassSpringSystem& system) {
    const int n = int(system.massCount());
    std::vector<std::array<int, 2>> blocks;
    for (const auto& s : system.springs) blocks.push_back({s[0], s[1]});
    for (const auto& sp : system.pairs)
        for (int p : {sp.centre, sp.a, sp.b})
            for (int q : {sp.centre, sp.a, sp.b}) blocks.push_back({p, q});
    HessianPattern pattern;
    pattern.matrix = blockPatternMatrix(n, blocks);
    const auto slot = [&](int p, int q) { return blockSlot(pattern.matrix, p, q); };
    pattern.diagonal.reserve(size_t(n));
    for (int i = 0; i < n; ++i) pattern.diagonal.push_back(slot(i, i));
    pattern.springs.reserve(system.springs.size());
    for (const auto& s : system.springs)
        pattern.springs.push_back({slot(s[0], s[0]), slot(s[1], s[1]), slot(s[0], s[1]), slot(s[1], s[0])});
    pattern.pairs.reserve(system.pairs.size());
    for (const auto& sp : system.pairs) {
        const std::array<int, 3> masses{sp.centre, sp.a, sp.b};
        std::array<BlockSlot, 9> slots;
        for (size_t r = 0; r < 3; ++r)
            for (size_t c = 0; c < 3; ++c) slots[3 * r + c] = slot(masses[r], masses[c]);
        pattern.pairs.push_back(slots);
    }
    return pattern;
}

double EnergyModel::evaluate(const std::vector<glm::dvec2>& x, std::vector<glm::dvec2>* forces,
                             HessianPattern* hessian, bool exact) const {
    double e = 0.0;
    if (forces) forces->assign(x.size(), glm::dvec2(0.0));
    double* h = nullptr;
    if (hessian) {
        h = hessian->matrix.valuePtr();
        std::fill(h, h + hessian->matrix.nonZeros(), 0.0);
    }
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
        if (h) {
            // d2E n n^T + (dE / l)(I - n n^T); the transverse term is dropped while negative (compressed), the
            // projection that keeps the matrix positive semi-definite and so Newton steps descending.
            const double tr = exact ? dE / l : std::max(0.0, dE / l);
            const double h00 = d2E * n.x * n.x + tr * (1 - n.x * n.x), h01 = (d2E - tr) * n.x * n.y;
            const double h11 = d2E * n.y * n.y + tr * (1 - n.y * n.y);
            const auto& slots = hessian->springs[s];
            addBlock(h, slots[0], h00, h01, h01, h11);
            addBlock(h, slots[1], h00, h01, h01, h11);
            addBlock(h, slots[2], -h00, -h01, -h01, -h11);
            addBlock(h, slots[3], -h00, -h01, -h01, -h11);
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
        if (!h) continue;
        const AngleGradient g = angleGradient(xa - xc, xb - xc);
        if (!g.valid) continue;
        const double c = pairWeight[i] * pairScale2[i];
        const auto& slots = hessian->pairs[i];
        const std::array<glm::dvec2, 3> gv{-(g.da + g.db), g.da, g.db};  // centre, a, b
        for (size_t r = 0; r < 3; ++r)
            for (size_t col = 0; col < 3; ++col)
                addBlock(h, slots[3 * r + col], c * gv[r].x * gv[col].x, c * gv[r].x * gv[col].y,
                         c * gv[r].y * gv[col].x, c * gv[r].y * gv[col].y);
        if (exact) {
            // c dtheta d2theta: theta = phi(v) - phi(u), u = a - c, v = b - c, phi the polar angle.
            const auto hphi = [](glm::dvec2 w) {
                const double r4 = dot(w, w) * dot(w, w);
                return std::array<double, 3>{2 * w.x * w.y / r4, (w.y * w.y - w.x * w.x) / r4, -2 * w.x * w.y / r4};
            };
            const double cd = c * f.dtheta;
            const auto hu = hphi(xa - xc), hv = hphi(xb - xc);
            const auto add = [&](size_t r, size_t col, const std::array<double, 3>& hw, double sign) {
                const double s = sign * cd;
                addBlock(h, slots[3 * r + col], s * hw[0], s * hw[1], s * hw[1], s * hw[2]);
            };
            constexpr size_t C = 0, A = 1, B = 2;
            add(A, A, hu, -1), add(C, C, hv, 1), add(C, C, hu, -1);
            add(A, C, hu, 1), add(C, A, hu, 1);
            add(B, B, hv, 1), add(B, C, hv, -1), add(C, B, hv, -1);
        }
    }
    // Boundary: g k/2 d^2 outside P. Per violated local axis the Hessian is g k axis axis^T (exact).
    const double gk = gain * k;
    const glm::dvec2 ax = space.fromLocal({1.0, 0.0}) - space.centre, az = space.fromLocal({0.0, 1.0}) - space.centre;
    for (size_t i = 0; i < x.size(); ++i) {
        const glm::dvec2 l = space.toLocal(x[i]);
        const double ex = std::max(0.0, std::abs(l.x) - space.width / 2);
        const double ez = std::max(0.0, std::abs(l.y) - space.depth / 2);
        if (ex == 0.0 && ez == 0.0) continue;
        e += 0.5 * gk * (ex * ex + ez * ez);
        if (forces) (*forces)[i] += gk * (space.closestPoint(x[i]) - x[i]);
        if (h) {
            double h00 = 0, h01 = 0, h11 = 0;
            for (const auto& [active, a] : {std::pair{ex > 0, ax}, std::pair{ez > 0, az}})
                if (active) {
                    h00 += gk * a.x * a.x;
                    h01 += gk * a.x * a.y;
                    h11 += gk * a.y * a.y;
                }
            addBlock(h, hessian->diagonal[i], h00, h01, h01, h11);
        }
    }
    return e;
}

}  // namespace fold_detail
}  // namespace foldvr
