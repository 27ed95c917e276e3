// The isometric baseline (isometric_fold.h): symmetric Dirichlet energy with a wall barrier, projected Newton.
#include "foldvr/core/fold/isometric_fold.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "foldvr/core/fold/mass_spring.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/physical_space.h"
#include "block_pattern.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kArmijo = 1e-4;         // sufficient decrease of the line search (the usual value)
constexpr int kMaxHalvings = 40;
constexpr double kStepFraction = 0.8;    // of the largest step before a triangle flips or a vertex reaches a wall
// Regularisation of the Newton matrix relative to its mean diagonal: the energy is invariant under rigid motions, so
// without the barrier the Hessian has a three-dimensional null space (dimensionless; raised x100 on a failure).
constexpr double kRegularisation = 1e-10;

struct Triangle {
    std::array<int, 3> v;
    Eigen::Matrix2d restInverse;  // inverse of the rest edge matrix [r1 - r0, r2 - r0]
    double weightedArea;          // w_t A_t, m^2
    // f = vec(J) (column-major) = B x_t, x_t = (x0, y0, x1, y1, x2, y2): B[i + 2j][2v + i] = c[v][j].
    std::array<std::array<double, 2>, 3> c;
    glm::dvec2 walking{0.0};  // the unit walking direction d in M, or zero (no walking term)
};

struct Wall {
    glm::dvec2 inward;  // unit normal pointing into P
    double offset;      // distance to the wall = inward . x - offset
};

struct Problem {
    std::vector<Triangle> triangles;
    std::vector<IsometricFoldOptions::AnglePair> pairs;
    double angleLimit = 0.0;    // radians: a pair's angle change stays under it (0: no pair term)
    double angleBand = 0.0;     // the barrier acts within this much of the limit
    double angleWeight = 0.0;
    std::vector<double> bending;  // per pair: w of its bending term w (angle change)^2, or empty
    double creaseAngle = 0.0, creaseWeight = 0.0;  // the crease term: pairs turned beyond creaseAngle (radians)
    std::array<Wall, 4> walls;
    double clearance = 0.0;  // barrier activation distance, metres
    double barrierWeight = 0.0;
    double weightedAreaSum = 0.0;
    double walkingWeight = 0.0;
};

// The walking term of a triangle: with u = J d, s = |u|^2, its value walkingWeight (s + 1/s) and, in f = vec(J),
// u = T f for T = [[d.x, 0, d.y, 0], [0, d.x, 0, d.y]].
Eigen::Matrix<double, 2, 4> walkingRows(glm::dvec2 d) {
    Eigen::Matrix<double, 2, 4> T;
    T << d.x, 0.0, d.y, 0.0, 0.0, d.x, 0.0, d.y;
    return T;
}
double walkingTerm(const Problem& p, const Triangle& t, const Eigen::Vector4d& f) {
    if (t.walking == glm::dvec2(0.0)) return 0.0;
    const double s = (walkingRows(t.walking) * f).squaredNorm();
    return p.walkingWeight * (s + 1.0 / s);
}

// The Newton matrix on its fixed pattern (block_pattern.h), with each term's slots.
struct NewtonMatrix {
    Eigen::SparseMatrix<double> matrix;
    std::vector<fold_detail::BlockSlot> diagonal;                 // (v, v) per vertex
    std::vector<std::array<fold_detail::BlockSlot, 9>> triangles;  // (a, b) over the triangle's corners, row-major
    std::vector<std::array<fold_detail::BlockSlot, 36>> pairs;     // (i, j) over pairVertices(pair), row-major
};

// A pair's angle reads the midpoints of its three edges: six vertices (each midpoint is half of two).
std::array<int, 6> pairVertices(const IsometricFoldOptions::AnglePair& pair) {
    return {pair.centre[0], pair.centre[1], pair.a[0], pair.a[1], pair.b[0], pair.b[1]};
}

NewtonMatrix buildNewtonMatrix(const Problem& p, size_t vertexCount) {
    std::vector<std::array<int, 2>> blocks;
    for (const Triangle& t : p.triangles)
        for (int a : t.v)
            for (int b : t.v) blocks.push_back({a, b});
    for (const auto& pair : p.pairs)
        for (int a : pairVertices(pair))
            for (int b : pairVertices(pair)) blocks.push_back({a, b});
    NewtonMatrix m;
    m.matrix = fold_detail::blockPatternMatrix(int(vertexCount), blocks);
    const auto slot = [&](int a, int b) { return fold_detail::blockSlot(m.matrix, a, b); };
    for (size_t v = 0; v < vertexCount; ++v) m.diagonal.push_back(slot(int(v), int(v)));
    for (const Triangle& t : p.triangles) {
        std::array<fold_detail::BlockSlot, 9> slots;
        for (size_t a = 0; a < 3; ++a)
            for (size_t b = 0; b < 3; ++b) slots[3 * a + b] = slot(t.v[a], t.v[b]);
        m.triangles.push_back(slots);
    }
    for (const auto& pair : p.pairs) {
        const std::array<int, 6> v = pairVertices(pair);
        std::array<fold_detail::BlockSlot, 36> slots;
        for (size_t i = 0; i < 6; ++i)
            for (size_t j = 0; j < 6; ++j) slots[6 * i + j] = slot(v[i], v[j]);
        m.pairs.push_back(slots);
    }
    return m;
}

Problem buildProblem(const NavMesh& mesh, const PhysicalSpace& space, const std::vector<double>& weight,
                     double clearance, const IsometricFoldOptions& options) {
    Problem p;
    for (size_t f = 0; f < mesh.faceCount(); ++f) {
        const auto q = mesh.faceVertices(int(f));
        for (int half = 0; half < 2; ++half) {
            Triangle t;
            t.v = half == 0 ? std::array<int, 3>{q[0], q[1], q[2]} : std::array<int, 3>{q[0], q[2], q[3]};
            const glm::dvec2 r0 = mesh.vertex(t.v[0]), e1 = mesh.vertex(t.v[1]) - r0, e2 = mesh.vertex(t.v[2]) - r0;
            Eigen::Matrix2d rest;
            rest << e1.x, e2.x, e1.y, e2.y;
            t.restInverse = rest.inverse();
            const double w = weight.empty() ? 1.0 : weight[2 * f + size_t(half)];
            t.weightedArea = w * 0.5 * std::abs(rest.determinant());
            for (int j = 0; j < 2; ++j) {
                t.c[1][size_t(j)] = t.restInverse(0, j);
                t.c[2][size_t(j)] = t.restInverse(1, j);
                t.c[0][size_t(j)] = -(t.restInverse(0, j) + t.restInverse(1, j));
            }
            if (!options.walkingDirection.empty() && options.walkingWeight > 0.0)
                t.walking = options.walkingDirection[2 * f + size_t(half)];
            p.weightedAreaSum += t.weightedArea;
            p.triangles.push_back(t);
        }
    }
    const glm::dvec2 ax = space.fromLocal({1.0, 0.0}) - space.centre, az = space.fromLocal({0.0, 1.0}) - space.centre;
    const auto wall = [&](glm::dvec2 inward, double half) {
        return Wall{inward, inward.x * space.centre.x + inward.y * space.centre.y - half};
    };
    p.walls = {wall(-ax, space.width / 2), wall(ax, space.width / 2), wall(-az, space.depth / 2), wall(az, space.depth / 2)};
    p.clearance = clearance;
    p.walkingWeight = options.walkingWeight;
    const double meanWeightedArea = p.weightedAreaSum / double(p.triangles.size());
    const bool bending = options.bendingWeight > 0.0 && !options.pairBendingFactor.empty();
    const bool creases = options.creaseWeight > 0.0 && options.creaseAngle > 0.0;
    if (bending || creases || options.maxAngleChange > 0.0) p.pairs = options.anglePairs;
    if (bending) {
        FOLDVR_CHECK(options.pairBendingFactor.size() == options.anglePairs.size(), "one bending factor per pair");
        const double quarterTurn = M_PI / 4.0;
        for (const double factor : options.pairBendingFactor)
            p.bending.push_back(options.bendingWeight * meanWeightedArea * factor / (quarterTurn * quarterTurn));
    }
    if (creases) {
        p.creaseAngle = options.creaseAngle;
        p.creaseWeight = options.creaseWeight * meanWeightedArea / (options.creaseAngle * options.creaseAngle);
    }
    if (options.maxAngleChange > 0.0) {
        p.angleLimit = options.maxAngleChange;
        p.angleBand = options.maxAngleChange / 3.0;
        // Scaled as the walls' barrier: a pair halfway into the band costs 0.17 of a mean triangle's w A (a triangle
        // costs 4 w A at rest), whatever the mesh's size.
        p.angleWeight = meanWeightedArea / (p.angleBand * p.angleBand);
    }
    // A vertex at half the clearance then costs 0.17 of a mean triangle's w A (a triangle costs 4 w A at rest): the
    // barrier matters only at the walls, whatever the mesh's size.
    p.barrierWeight = meanWeightedArea / (clearance * clearance);
    return p;
}

double wallDistance(const Wall& w, glm::dvec2 x) { return w.inward.x * x.x + w.inward.y * x.y - w.offset; }

// IPC's barrier -(d - D)^2 ln(d / D) for d < D (C2 at D, infinite at 0): value, first and second derivative.
std::array<double, 3> barrier(double d, double D) {
    if (d >= D) return {0.0, 0.0, 0.0};
    const double u = d - D, ln = std::log(d / D);
    return {-u * u * ln, -2 * u * ln - u * u / d, -2 * ln - 4 * u / d + u * u / (d * d)};
}

glm::dvec2 midpoint(const std::vector<glm::dvec2>& x, const std::array<int, 2>& e) {
    return 0.5 * (x[size_t(e[0])] + x[size_t(e[1])]);
}

// The change of a pair's signed angle from its rest angle, wrapped to (-pi, pi], and its gradient with respect to
// the three midpoints (centre, a, b).
struct AngleChange {
    double change = 0.0;
    glm::dvec2 dCentre{0.0}, dA{0.0}, dB{0.0};
};
AngleChange angleChange(const IsometricFoldOptions::AnglePair& pair, const std::vector<glm::dvec2>& x) {
    const glm::dvec2 c = midpoint(x, pair.centre), u = midpoint(x, pair.a) - c, v = midpoint(x, pair.b) - c;
    AngleChange r;
    // atan2 and the rest angle both lie in [-pi, pi], so one turn wraps their difference: the same value as
    // std::remainder (exact either way), which took a twentieth of the fold's time.
    r.change = std::atan2(u.x * v.y - u.y * v.x, u.x * v.x + u.y * v.y) - pair.restAngle;
    if (r.change > M_PI) r.change -= 2.0 * M_PI;
    else if (r.change < -M_PI) r.change += 2.0 * M_PI;
    // theta = phi(v) - phi(u), d phi(w) / dw = (-w.y, w.x) / |w|^2.
    r.dA = glm::dvec2(u.y, -u.x) / glm::dot(u, u);
    r.dB = glm::dvec2(-v.y, v.x) / glm::dot(v, v);
    r.dCentre = -(r.dA + r.dB);
    return r;
}

// The pair barrier in d = limit - |change|: infinite at the limit, zero beyond the band.
// And the bending and crease terms where there are.
double pairEnergy(const Problem& p, const std::vector<glm::dvec2>& x) {
    double e = 0.0;
    for (size_t i = 0; i < p.pairs.size(); ++i) {
        const double change = angleChange(p.pairs[i], x).change;
        if (!p.bending.empty()) e += p.bending[i] * change * change;
        if (const double excess = std::abs(change) - p.creaseAngle; p.creaseWeight > 0.0 && excess > 0.0)
            e += p.creaseWeight * excess * excess;
        if (p.angleLimit <= 0.0) continue;
        const double d = p.angleLimit - std::abs(change);
        if (!(d > 0.0)) return kInfinity;
        e += p.angleWeight * barrier(d, p.angleBand)[0];
    }
    return e;
}

// Symmetric Dirichlet of J (column-major f) and its f-gradient and (projected) f-Hessian: Psi = I2 (1 + 1/I3^2),
// I2 = |f|^2, I3 = det J.
struct TriangleTerms {
    Eigen::Vector4d f;
    double psi = kInfinity;
};

Eigen::Vector4d jacobianOf(const Triangle& t, const std::vector<glm::dvec2>& x) {
    Eigen::Vector4d f = Eigen::Vector4d::Zero();
    for (size_t v = 0; v < 3; ++v)
        for (size_t j = 0; j < 2; ++j) {
            f[int(2 * j)] += t.c[v][j] * x[size_t(t.v[v])].x;
            f[int(2 * j + 1)] += t.c[v][j] * x[size_t(t.v[v])].y;
        }
    return f;
}

// The symmetric Dirichlet part (with the walking term unless `isometryOnly`): infinity once a triangle is
// degenerate or flipped.
double distortionEnergy(const Problem& p, const std::vector<glm::dvec2>& x, bool isometryOnly = false) {
    double e = 0.0;
    for (const Triangle& t : p.triangles) {
        const Eigen::Vector4d f = jacobianOf(t, x);
        const double det = f[0] * f[3] - f[2] * f[1];
        if (!(det > 0.0)) return kInfinity;
        e += t.weightedArea * (f.squaredNorm() * (1.0 + 1.0 / (det * det)) + (isometryOnly ? 0.0 : walkingTerm(p, t, f)));
    }
    return e;
}

// Distortion plus the wall and pair barriers: infinity outside P or past the angle limit.
double energy(const Problem& p, const std::vector<glm::dvec2>& x) {
    double e = distortionEnergy(p, x);
    if (!std::isfinite(e)) return e;
    e += pairEnergy(p, x);
    for (const glm::dvec2& v : x)
        for (const Wall& w : p.walls) {
            const double d = wallDistance(w, v);
            if (!(d > 0.0)) return kInfinity;
            e += p.barrierWeight * barrier(d, p.clearance)[0];
        }
    return e;
}

// Gradient and positive semi-definite Hessian (into the Newton matrix's values) of the whole energy at a feasible x.
void derivatives(const Problem& p, const std::vector<glm::dvec2>& x, Eigen::VectorXd& gradient, NewtonMatrix& hessian) {
    gradient.setZero(int(2 * x.size()));
    double* values = hessian.matrix.valuePtr();
    std::fill(values, values + hessian.matrix.nonZeros(), 0.0);
    Eigen::Matrix4d h3 = Eigen::Matrix4d::Zero();  // d2 I3 / df2
    h3(0, 3) = h3(3, 0) = 1.0;
    h3(1, 2) = h3(2, 1) = -1.0;
    for (size_t ti = 0; ti < p.triangles.size(); ++ti) {
        const Triangle& t = p.triangles[ti];
        const Eigen::Vector4d f = jacobianOf(t, x);
        const double i3 = f[0] * f[3] - f[2] * f[1], i2 = f.squaredNorm();
        const Eigen::Vector4d g(f[3], -f[2], -f[1], f[0]);
        const double inv2 = 1.0 / (i3 * i3), inv3 = inv2 / i3, inv4 = inv2 * inv2;
        const Eigen::Vector4d dPsi = 2.0 * (1.0 + inv2) * f - 2.0 * i2 * inv3 * g;
        Eigen::Vector4d dPsiAll = dPsi;
        Eigen::Matrix4d hPsi = 2.0 * (1.0 + inv2) * Eigen::Matrix4d::Identity() -
                               4.0 * inv3 * (f * g.transpose() + g * f.transpose()) +
                               6.0 * i2 * inv4 * g * g.transpose() - 2.0 * i2 * inv3 * h3;
        if (t.walking != glm::dvec2(0.0)) {
            // walkingWeight (s + 1/s): d/ds = 1 - 1/s^2, d2/ds2 = 2/s^3; ds/df = 2 T^T u.
            const Eigen::Matrix<double, 2, 4> T = walkingRows(t.walking);
            const Eigen::Vector2d u = T * f;
            const double s = u.squaredNorm(), w = p.walkingWeight;
            const Eigen::Vector4d ds = 2.0 * T.transpose() * u;
            dPsiAll += w * (1.0 - 1.0 / (s * s)) * ds;
            hPsi += w * ((1.0 - 1.0 / (s * s)) * 2.0 * T.transpose() * T + (2.0 / (s * s * s)) * ds * ds.transpose());
        }
        // Projected Newton: the triangle's Hessian with its negative eigenvalues clamped to zero.
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(hPsi);
        hPsi = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).asDiagonal() * eig.eigenvectors().transpose();
        Eigen::Matrix<double, 4, 6> B = Eigen::Matrix<double, 4, 6>::Zero();
        for (int v = 0; v < 3; ++v)
            for (int j = 0; j < 2; ++j)
                for (int i = 0; i < 2; ++i) B(i + 2 * j, 2 * v + i) = t.c[size_t(v)][size_t(j)];
        const Eigen::Matrix<double, 6, 1> gx = t.weightedArea * B.transpose() * dPsiAll;
        const Eigen::Matrix<double, 6, 6> hx = t.weightedArea * B.transpose() * hPsi * B;
        for (int a = 0; a < 3; ++a) {
            for (int i = 0; i < 2; ++i) gradient[2 * t.v[size_t(a)] + i] += gx[2 * a + i];
            for (int b = 0; b < 3; ++b)
                fold_detail::addBlock(values, hessian.triangles[ti][size_t(3 * a + b)], hx(2 * a, 2 * b), hx(2 * a, 2 * b + 1),
                                      hx(2 * a + 1, 2 * b), hx(2 * a + 1, 2 * b + 1));
        }
    }
    for (size_t v = 0; v < x.size(); ++v)
        for (const Wall& w : p.walls) {
            const auto b = barrier(wallDistance(w, x[v]), p.clearance);
            if (b[1] == 0.0 && b[2] == 0.0) continue;
            const double g = p.barrierWeight * b[1], h = p.barrierWeight * b[2];  // h >= 0 below the clearance
            const int r = int(2 * v);
            gradient[r] += g * w.inward.x;
            gradient[r + 1] += g * w.inward.y;
            const double xy = h * w.inward.x * w.inward.y;
            fold_detail::addBlock(values, hessian.diagonal[v], h * w.inward.x * w.inward.x, xy, xy, h * w.inward.y * w.inward.y);
        }
    // The pair barrier, Gauss-Newton: b''(d) (grad theta)(grad theta)^T is positive semi-definite (b'' >= 0 in the
    // band); the term with theta's own second derivative is left out, as the projection would drop most of it.
    for (size_t k = 0; k < p.pairs.size(); ++k) {
        const auto& pair = p.pairs[k];
        const AngleChange a = angleChange(pair, x);
        double g = 0.0, h = 0.0;  // d E / d theta and its Gauss-Newton second derivative
        if (p.angleLimit > 0.0) {
            // Outside the band the pair still adds its (zero) entries: the factorisation's pattern is analysed once.
            const auto b = barrier(p.angleLimit - std::abs(a.change), p.angleBand);
            const double sign = a.change >= 0.0 ? 1.0 : -1.0;  // d d / d theta = -sign
            g += -sign * p.angleWeight * b[1];
            h += p.angleWeight * b[2];
        }
        if (!p.bending.empty()) {
            g += 2.0 * p.bending[k] * a.change;
            h += 2.0 * p.bending[k];
        }
        // The crease term: a hinge, quadratic beyond the crease angle, so its second derivative is 2 w there.
        if (const double excess = std::abs(a.change) - p.creaseAngle; p.creaseWeight > 0.0 && excess > 0.0) {
            g += 2.0 * p.creaseWeight * excess * (a.change >= 0.0 ? 1.0 : -1.0);
            h += 2.0 * p.creaseWeight;
        }
        // Each midpoint is half of its edge's two vertices.
        const std::array<int, 6> vertex = pairVertices(pair);
        std::array<glm::dvec2, 6> dTheta{0.5 * a.dCentre, 0.5 * a.dCentre, 0.5 * a.dA, 0.5 * a.dA, 0.5 * a.dB, 0.5 * a.dB};
        for (size_t i = 0; i < 6; ++i) {
            const int r = 2 * vertex[i];
            gradient[r] += g * dTheta[i].x;
            gradient[r + 1] += g * dTheta[i].y;
            for (size_t j = 0; j < 6; ++j)
                fold_detail::addBlock(values, hessian.pairs[k][6 * i + j], h * dTheta[i].x * dTheta[j].x, h * dTheta[i].x * dTheta[j].y,
                                      h * dTheta[i].y * dTheta[j].x, h * dTheta[i].y * dTheta[j].y);
        }
    }
}

// Smallest positive root of a t^2 + b t + c (c > 0), or infinity.
double firstPositiveRoot(double a, double b, double c) {
    if (std::abs(a) < 1e-300) return b < 0 ? -c / b : kInfinity;
    const double disc = b * b - 4 * a * c;
    if (disc < 0) return kInfinity;
    const double s = std::sqrt(disc);
    // Numerically stable pair of roots.
    const double q = -0.5 * (b + (b >= 0 ? s : -s));
    double best = kInfinity;
    for (const double r : {q / a, q != 0.0 ? c / q : kInfinity})
        if (r > 0) best = std::min(best, r);
    return best;
}

// The largest step along dx before a triangle degenerates or a vertex reaches a wall.
double maxFeasibleStep(const Problem& p, const std::vector<glm::dvec2>& x, const Eigen::VectorXd& dx) {
    double step = kInfinity;
    const auto d = [&](int v) { return glm::dvec2(dx[2 * v], dx[2 * v + 1]); };
    for (const Triangle& t : p.triangles) {
        const glm::dvec2 e1 = x[size_t(t.v[1])] - x[size_t(t.v[0])], e2 = x[size_t(t.v[2])] - x[size_t(t.v[0])];
        const glm::dvec2 d1 = d(t.v[1]) - d(t.v[0]), d2 = d(t.v[2]) - d(t.v[0]);
        // det[e1 + s d1, e2 + s d2] has the sign of det J (positive) at s = 0.
        const double c = e1.x * e2.y - e1.y * e2.x;
        const double b = e1.x * d2.y + d1.x * e2.y - e1.y * d2.x - d1.y * e2.x;
        const double a = d1.x * d2.y - d1.y * d2.x;
        const double sign = c > 0 ? 1.0 : -1.0;  // the rest orientation's sign
        step = std::min(step, firstPositiveRoot(sign * a, sign * b, sign * c));
    }
    for (size_t v = 0; v < x.size(); ++v)
        for (const Wall& w : p.walls) {
            const double rate = w.inward.x * dx[int(2 * v)] + w.inward.y * dx[int(2 * v + 1)];
            if (rate < 0) step = std::min(step, -wallDistance(w, x[v]) / rate);
        }
    return step;
}

// Metres from a wall within which the barrier acts (IsometricFoldOptions::wallClearanceRatio).
double wallClearance(const PhysicalSpace& space, const IsometricFoldOptions& options) {
    return options.wallClearanceRatio * std::min(space.width, space.depth);
}

bool keepsClearance(const NavMesh& mesh, const PhysicalSpace& space, double clearance) {
    for (size_t v = 0; v < mesh.vertexCount(); ++v)
        if (!space.contains(mesh.vertex(int(v)), clearance)) return false;
    return true;
}

// M itself when it keeps the barrier's clearance from every wall (nothing to do), else M turned by `turn` radians
// about its bounding box's centre, centred on P (in P's frame) and scaled uniformly to fit with twice the
// clearance: injective and inside, a feasible start.
std::vector<glm::dvec2> startingLayout(const NavMesh& mesh, const PhysicalSpace& space, double clearance, double turn) {
    std::vector<glm::dvec2> x(mesh.vertexCount());
    for (size_t v = 0; v < x.size(); ++v) x[v] = mesh.vertex(int(v));
    if (keepsClearance(mesh, space, clearance)) return x;
    if (turn != 0.0) {
        glm::dvec2 lo(kInfinity), hi(-kInfinity);
        for (const glm::dvec2& p : x) lo = glm::min(lo, p), hi = glm::max(hi, p);
        const glm::dvec2 centre = 0.5 * (lo + hi);
        const double c = std::cos(turn), s = std::sin(turn);
        for (glm::dvec2& p : x) {
            const glm::dvec2 d = p - centre;
            p = centre + glm::dvec2(c * d.x - s * d.y, s * d.x + c * d.y);
        }
    }
    glm::dvec2 lo(kInfinity), hi(-kInfinity);
    for (const glm::dvec2& p : x) {
        const glm::dvec2 l = space.toLocal(p);
        lo = glm::min(lo, l);
        hi = glm::max(hi, l);
    }
    const glm::dvec2 centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    const double scale = std::min({1.0, (space.width / 2 - 2 * clearance) / half.x,
                                   (space.depth / 2 - 2 * clearance) / half.y});
    for (glm::dvec2& p : x) p = space.fromLocal(scale * (space.toLocal(p) - centre));
    return x;
}

}  // namespace

bool startsAsItIs(const NavMesh& mesh, const PhysicalSpace& space, const IsometricFoldOptions& options) {
    return keepsClearance(mesh, space, wallClearance(space, options));
}

std::vector<IsometricFoldOptions::AnglePair> anglePairsOf(const MassSpringSystem& system) {
    std::vector<IsometricFoldOptions::AnglePair> pairs;
    pairs.reserve(system.pairs.size());
    const auto edge = [&](int m) { return std::array<int, 2>{system.edges[size_t(m)].v0, system.edges[size_t(m)].v1}; };
    for (const MassSpringSystem::SpringPair& pair : system.pairs)
        pairs.push_back({edge(pair.centre), edge(pair.a), edge(pair.b), pair.restAngle});
    return pairs;
}

std::vector<double> featureTriangleWeights(const NavMesh& mesh, const std::vector<int>& massLevels, double a) {
    const std::vector<InteriorEdge> edges = mesh.interiorEdges();
    FOLDVR_CHECK(massLevels.size() == edges.size(), "one level per mass");
    std::vector<int> quadLevel(mesh.faceCount(), 0);
    for (size_t i = 0; i < edges.size(); ++i)
        for (const int f : {edges[i].face0, edges[i].face1})
            quadLevel[size_t(f)] = std::max(quadLevel[size_t(f)], massLevels[i]);
    std::vector<double> weight;
    weight.reserve(2 * mesh.faceCount());
    for (const int level : quadLevel) weight.insert(weight.end(), 2, std::pow(2.0, double(level) * a));
    return weight;
}

IsometricFoldResult foldIsometric(const NavMesh& mesh, const PhysicalSpace& space,
                                  const std::vector<double>& triangleWeight, const IsometricFoldOptions& options,
                                  Context& context) {
    FOLDVR_CHECK(triangleWeight.empty() || triangleWeight.size() == 2 * mesh.faceCount(), "two weights per quad");
    FOLDVR_CHECK(options.wallClearanceRatio > 0 && options.wallClearanceRatio < 0.25, "clearance ratio in (0, 0.25)");
    const double clearance = wallClearance(space, options);
    FOLDVR_CHECK(options.walkingDirection.empty() || options.walkingDirection.size() == 2 * mesh.faceCount(),
                 "two walking directions per quad");
    const Problem problem = buildProblem(mesh, space, triangleWeight, clearance, options);
    IsometricFoldResult result;
    std::vector<glm::dvec2> x = startingLayout(mesh, space, clearance, options.startTurn);
    double e = energy(problem, x);
    FOLDVR_CHECK(std::isfinite(e), "the starting layout is feasible");
    if (options.start.size() == x.size()) {
        const double warm = energy(problem, options.start);
        if (std::isfinite(warm)) x = options.start, e = warm;
    }
    result.energyHistory.push_back(e);
    const int n = int(2 * x.size());
    Eigen::VectorXd gradient;
    NewtonMatrix H = buildNewtonMatrix(problem, x.size());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
    ldlt.analyzePattern(H.matrix);
    std::vector<glm::dvec2> y(x.size());
    while (result.iterations < size_t(std::max(options.maxIterations, 0))) {
        context.throwIfCancelled();
        derivatives(problem, x, gradient, H);
        double* values = H.matrix.valuePtr();
        double meanDiagonal = 0.0;
        for (const fold_detail::BlockSlot& d : H.diagonal) meanDiagonal += values[d.column0] + values[d.column1 + 1];
        meanDiagonal = std::max(meanDiagonal / n, 1e-300);
        Eigen::VectorXd dx;
        double shift = 0.0;  // mean diagonal times mu, added so far
        for (double mu = kRegularisation; mu < 1.0; mu *= 100.0) {
            for (const fold_detail::BlockSlot& d : H.diagonal) {
                values[d.column0] += mu * meanDiagonal - shift;
                values[d.column1 + 1] += mu * meanDiagonal - shift;
            }
            shift = mu * meanDiagonal;
            ldlt.factorize(H.matrix);
            if (ldlt.info() == Eigen::Success && ldlt.vectorD().minCoeff() > 0.0) {
                dx = ldlt.solve(-gradient);
                break;
            }
        }
        if (dx.size() == 0) {
            result.problem = "the Newton matrix could not be factorised";
            break;
        }
        const double decrement = -gradient.dot(dx);  // predicted decrease x 2
        result.predictedDecrease = std::max(0.0, 0.5 * decrement);
        if (!(decrement > 0.0) || 0.5 * decrement < options.tolerance * e) {
            result.converged = true;
            break;
        }
        double alpha = std::min(1.0, kStepFraction * maxFeasibleStep(problem, x, dx));
        bool accepted = false;
        double next = e;
        for (int halving = 0; halving < kMaxHalvings && !accepted; ++halving, alpha *= 0.5) {
            for (size_t v = 0; v < x.size(); ++v) y[v] = x[v] + alpha * glm::dvec2(dx[int(2 * v)], dx[int(2 * v + 1)]);
            next = energy(problem, y);
            accepted = next <= e - kArmijo * alpha * decrement;
        }
        ++result.iterations;
        if (!accepted) {
            // Round-off at the minimum: no step lowers the energy measurably. The decrement says how close it is.
            result.converged = 0.5 * decrement < 1e3 * options.tolerance * e;
            if (!result.converged) result.problem = "the line search found no decrease";
            break;
        }
        std::swap(x, y);
        e = next;
        result.energyHistory.push_back(e);
        context.progress("isometric", result.iterations, 0);
    }
    if (!result.converged && result.problem.empty()) {
        std::ostringstream m;
        m << "iteration limit " << options.maxIterations << " reached";
        result.problem = m.str();
    }
    result.distortionPerArea = distortionEnergy(problem, x, true) / problem.weightedAreaSum;
    result.vertices = std::move(x);
    return result;
}

}  // namespace foldvr
