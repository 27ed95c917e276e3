// Quadratic Bezier patches of the quads (docs/pipeline.md "Step 3"): control nets, evaluation, derivatives and the
// inverse of the bilinear map of M.
#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/mat2x2.hpp>
#include <glm/matrix.hpp>

#include "foldvr/runtime/bezier_map.h"

namespace foldvr::bezier {
namespace {

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

// Quadratic Bernstein polynomials and their derivatives.
std::array<double, 3> bernstein(double u) { return {(1 - u) * (1 - u), 2 * u * (1 - u), u * u}; }
std::array<double, 3> bernsteinDerivative(double u) { return {-2 * (1 - u), 2 - 4 * u, 2 * u}; }

glm::dmat2 bilinearDerivatives(const std::array<glm::dvec2, 4>& q, glm::dvec2 st) {
    const glm::dvec2 ds = (1 - st.y) * (q[1] - q[0]) + st.y * (q[2] - q[3]);
    const glm::dvec2 dt = (1 - st.x) * (q[3] - q[0]) + st.x * (q[2] - q[1]);
    return glm::dmat2(ds, dt);
}

// How far (s, t) lies outside the unit square (0 inside): picks the right root of the inverse.
double outside(glm::dvec2 st) {
    return std::max({0.0, -st.x, st.x - 1, -st.y, st.y - 1});
}

}  // namespace

BezierNet foldedNet(const std::array<glm::dvec2, 4>& c, const std::array<glm::dvec2, 4>& m) {
    BezierNet net;
    net.p[0] = c[0];
    net.p[2] = c[1];
    net.p[8] = c[2];
    net.p[6] = c[3];
    net.p[1] = m[0];  // edge 0-1: t = 0
    net.p[5] = m[1];  // edge 1-2: s = 1
    net.p[7] = m[2];  // edge 2-3: t = 1
    net.p[3] = m[3];  // edge 3-0: s = 0
    // Coons centre: ruled-in-s centre (m3 + m1)/2 plus ruled-in-t centre (m0 + m2)/2 minus the bilinear centre
    // (sum of corners)/4. It is linear in the net, so affine images commute with it; with averaged midpoints it is
    // the average of the corners, i.e. the degree-elevated bilinear map.
    net.p[4] = (m[0] + m[1] + m[2] + m[3]) * 0.5 - (c[0] + c[1] + c[2] + c[3]) * 0.25;
    return net;
}

BezierNet bilinearNet(const std::array<glm::dvec2, 4>& c) {
    // Degree elevation of a linear function a(1-u) + b u gives the quadratic net a, (a+b)/2, b; the tensor product
    // gives averaged edge midpoints and the average of the corners at the centre: the patch IS the bilinear map.
    return foldedNet(c, {(c[0] + c[1]) * 0.5, (c[1] + c[2]) * 0.5, (c[2] + c[3]) * 0.5, (c[3] + c[0]) * 0.5});
}

glm::dvec2 evaluate(const BezierNet& net, glm::dvec2 st) {
    const auto bs = bernstein(st.x), bt = bernstein(st.y);
    glm::dvec2 sum(0.0);
    for (int j = 0; j < 3; ++j) {
        const glm::dvec2 row = bs[0] * net.p[size_t(3 * j)] + bs[1] * net.p[size_t(3 * j + 1)] + bs[2] * net.p[size_t(3 * j + 2)];
        sum += bt[size_t(j)] * row;
    }
    return sum;
}

glm::dmat2 derivatives(const BezierNet& net, glm::dvec2 st) {
    const auto bs = bernstein(st.x), bt = bernstein(st.y);
    const auto ds = bernsteinDerivative(st.x), dt = bernsteinDerivative(st.y);
    glm::dvec2 dS(0.0), dT(0.0);
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
            const glm::dvec2 p = net.p[size_t(i + 3 * j)];
            dS += ds[size_t(i)] * bt[size_t(j)] * p;
            dT += bs[size_t(i)] * dt[size_t(j)] * p;
        }
    return glm::dmat2(dS, dT);
}

glm::dvec2 bilinear(const std::array<glm::dvec2, 4>& q, glm::dvec2 st) {
    const double s = st.x, t = st.y;
    return (1 - s) * (1 - t) * q[0] + s * (1 - t) * q[1] + s * t * q[2] + (1 - s) * t * q[3];
}

glm::dvec2 invertBilinear(const std::array<glm::dvec2, 4>& q, glm::dvec2 p) {
    // p - q0 = s e + t f + s t g. Crossing h - t f = s (e + t g) with (e + t g) leaves a quadratic in t:
    // k2 t^2 + k1 t + k0 = 0 (k2 = 0 for parallelograms and for trapezoids with parallel t = const sides).
    const glm::dvec2 e = q[1] - q[0], f = q[3] - q[0], g = q[0] - q[1] + q[2] - q[3], h = p - q[0];
    const double k2 = cross(g, f), k1 = cross(e, f) + cross(h, g), k0 = cross(h, e);
    const auto sFor = [&](double t) {
        // Least squares on h - t f = s (e + t g): well defined while e + t g != 0, i.e. for non-degenerate quads.
        const glm::dvec2 d = e + t * g;
        return glm::dot(h - t * f, d) / glm::dot(d, d);
    };
    glm::dvec2 best(std::numeric_limits<double>::quiet_NaN());
    const auto consider = [&](double t) {
        if (!std::isfinite(t)) return;
        const glm::dvec2 st(sFor(t), t);
        if (!std::isfinite(st.x)) return;
        if (!std::isfinite(best.x) || outside(st) < outside(best)) best = st;
    };
    // Numerically stable roots (no cancellation in -k1 +- sqrt(D)); a rounding-negative discriminant (p on an edge
    // of a near-parallelogram) is taken as zero.
    const double disc = std::max(0.0, k1 * k1 - 4 * k2 * k0);
    const double root = -0.5 * (k1 + std::copysign(std::sqrt(disc), k1));
    if (root != 0.0) {
        consider(k0 / root);  // the root that survives k2 -> 0
        consider(root / k2);  // infinite (skipped) when k2 = 0
    } else {
        consider(0.0);  // k1 = k0 = 0: p on the t = 0 side's line
    }
    if (!std::isfinite(best.x)) best = glm::dvec2(0.5);
    // Newton polish: the closed form loses digits when k2 is tiny but not zero; two steps restore full precision.
    for (int iteration = 0; iteration < 2; ++iteration) {
        const glm::dmat2 jac = bilinearDerivatives(q, best);
        const double det = glm::determinant(jac);
        if (!(std::abs(det) > 0.0)) break;
        best -= glm::inverse(jac) * (bilinear(q, best) - p);
    }
    return best;
}

}  // namespace foldvr::bezier
