// Alg. 2 line 12, M' = Mesh(S), which the paper leaves open: an as-rigid-as-possible fit of all vertices of M to the
// masses (docs/pipeline.md "Step 2", Recovering M'). Unknowns are the vertex positions p and one rotation R_f per
// quad; energy
//   sum_f sum_{edges a->b of f} |(p_b - p_a) - R_f (r_b - r_a)|^2  +  w sum_masses |(p_v0 + p_v1)/2 - m_i|^2,
// minimised by alternating rotations (2D Procrustes per quad) and positions (one sparse factorisation, reused).
// Rotations start from the masses themselves, so a rigid motion of all masses is reproduced from the first solve.
#include <algorithm>
#include <cmath>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "foldvr/core/fold/mass_spring.h"
#include "foldvr/core/project/physical_space.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

// Weight of a midpoint constraint relative to one quad-edge rigidity term (both squared metres): midpoints follow
// their masses to ~1 % of the quad deformation the fold forces on them.
constexpr double kMidpointWeight = 100.0;
constexpr int kMaxArapIterations = 100;      // local/global rounds; each lowers the energy
constexpr double kArapConvergence = 1e-12;   // metres: stop when no vertex moves more than this in a round
// Vertices of M' outside P by more than this (metres) are pulled to P's boundary with this weight: the masses are
// inside P, but a quad at the end of a corridor reaches half a quad beyond its last mass, where the visitor would
// walk out of the room. The residual outside falls as 1/weight; 10^3 times an edge's weight keeps it under the 1 cm
// margin the masses themselves are held to (FoldSolver::kInsideMargin), while much stronger holds crush the
// boundary quads instead of letting their rotation give way (10^4 doubled the mean delta_n of the sample's M').
constexpr double kContainMargin = 0.005;
constexpr double kContainWeight = 1e3;
constexpr double kDegenerateAreaRatio = 0.01;  // a quad keeping under 1 % of its area (either sign) is degenerate

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }
double dot(glm::dvec2 a, glm::dvec2 b) { return a.x * b.x + a.y * b.y; }
glm::dvec2 rotate(glm::dvec2 v, double c, double s) { return {c * v.x - s * v.y, s * v.x + c * v.y}; }

// Signed area with the navigation-mesh convention: positive when counter-clockwise seen from +Y.
double signedArea(const std::array<glm::dvec2, 4>& q) {
    double a = 0.0;
    for (int i = 0; i < 4; ++i) a += q[size_t(i)].y * q[size_t((i + 1) % 4)].x - q[size_t(i)].x * q[size_t((i + 1) % 4)].y;
    return 0.5 * a;
}

}  // namespace

FoldedMesh recoverFoldedMesh(const NavMesh& mesh, const MassSpringSystem& system,
                             const std::vector<glm::dvec2>& massPositions, const PhysicalSpace* containIn) {
    FOLDVR_CHECK(massPositions.size() == system.rest.size(), "one position per mass");
    FOLDVR_CHECK(system.edges.size() == system.rest.size(), "the system does not belong to a navigation mesh");
    const size_t V = mesh.vertexCount(), F = mesh.faceCount();
    std::vector<glm::dvec2> rest(V);
    for (size_t v = 0; v < V; ++v) rest[v] = mesh.vertex(int(v));
    std::vector<std::array<int, 4>> faces(F);
    for (size_t f = 0; f < F; ++f) faces[f] = mesh.faceVertices(int(f));

    // The mean displacement of the masses: where vertices no quad or mass constrains go (unused OBJ vertices),
    // and the whole answer when M has no interior edge.
    glm::dvec2 shift(0.0);
    for (size_t i = 0; i < system.rest.size(); ++i) shift += massPositions[i] - system.rest[i];
    if (!system.rest.empty()) shift /= double(system.rest.size());

    // Initial rotations: Procrustes of each quad's masses about their centroid; quads with under two masses take
    // the rotation of their first (lowest-index) neighbour that has one.
    std::vector<std::vector<int>> faceMasses(F);
    for (size_t i = 0; i < system.edges.size(); ++i) {
        faceMasses[size_t(system.edges[i].face0)].push_back(int(i));
        faceMasses[size_t(system.edges[i].face1)].push_back(int(i));
    }
    std::vector<double> angle(F, 0.0);
    std::vector<bool> known(F, false);
    for (size_t f = 0; f < F; ++f) {
        if (faceMasses[f].size() < 2) continue;
        glm::dvec2 rc(0.0), mc(0.0);
        for (int i : faceMasses[f]) rc += system.rest[size_t(i)], mc += massPositions[size_t(i)];
        rc /= double(faceMasses[f].size());
        mc /= double(faceMasses[f].size());
        double sc = 0.0, ss = 0.0;
        for (int i : faceMasses[f]) {
            const glm::dvec2 r = system.rest[size_t(i)] - rc, m = massPositions[size_t(i)] - mc;
            sc += dot(r, m);
            ss += cross(r, m);
        }
        angle[f] = std::atan2(ss, sc);
        known[f] = true;
    }
    for (bool changed = true; changed;) {
        changed = false;
        for (size_t f = 0; f < F; ++f) {
            if (known[f]) continue;
            for (int g : mesh.faceNeighbours(int(f)))
                if (known[size_t(g)]) {
                    angle[f] = angle[size_t(g)];
                    known[f] = changed = true;
                    break;
                }
        }
    }

    // Normal equations of the position step: the same matrix for x and z, and for every round until a vertex is
    // first held inside P (then its pull toward P joins the diagonal).
    std::vector<Eigen::Triplet<double>> t;
    std::vector<bool> used(V, false);
    for (const auto& q : faces)
        for (int e = 0; e < 4; ++e) {
            const int a = q[size_t(e)], b = q[size_t((e + 1) % 4)];
            used[size_t(a)] = used[size_t(b)] = true;
            t.emplace_back(a, a, 1.0), t.emplace_back(b, b, 1.0), t.emplace_back(a, b, -1.0), t.emplace_back(b, a, -1.0);
        }
    for (const InteriorEdge& e : system.edges) {
        const double w = kMidpointWeight * 0.25;
        t.emplace_back(e.v0, e.v0, w), t.emplace_back(e.v1, e.v1, w), t.emplace_back(e.v0, e.v1, w),
            t.emplace_back(e.v1, e.v0, w);
    }
    const bool anchored = !system.edges.empty();
    for (size_t v = 0; v < V; ++v)
        if (!used[v] || !anchored) t.emplace_back(int(v), int(v), 1.0);  // tie to rest + shift (no other term)
    std::vector<bool> held(V, false);  // vertices pulled into P (sticky, so the set only grows and the fit settles)
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
    const auto factorise = [&] {
        std::vector<Eigen::Triplet<double>> all = t;
        for (size_t v = 0; v < V; ++v)
            if (held[v]) all.emplace_back(int(v), int(v), kContainWeight);
        Eigen::SparseMatrix<double> A(static_cast<Eigen::Index>(V), static_cast<Eigen::Index>(V));
        A.setFromTriplets(all.begin(), all.end());
        solver.compute(A);
        FOLDVR_CHECK(solver.info() == Eigen::Success, "the M' fit is singular");
    };
    factorise();

    FoldedMesh out;
    out.vertices.assign(V, glm::dvec2(0.0));
    for (int round = 0; round < kMaxArapIterations; ++round) {
        Eigen::VectorXd bx = Eigen::VectorXd::Zero(int(V)), bz = Eigen::VectorXd::Zero(int(V));
        for (size_t f = 0; f < F; ++f) {
            const double c = std::cos(angle[f]), s = std::sin(angle[f]);
            for (int e = 0; e < 4; ++e) {
                const int a = faces[f][size_t(e)], b = faces[f][size_t((e + 1) % 4)];
                const glm::dvec2 d = rotate(rest[size_t(b)] - rest[size_t(a)], c, s);
                bx[b] += d.x, bz[b] += d.y, bx[a] -= d.x, bz[a] -= d.y;
            }
        }
        for (size_t i = 0; i < system.edges.size(); ++i) {
            const glm::dvec2 m = 0.5 * kMidpointWeight * massPositions[i];
            bx[system.edges[i].v0] += m.x, bz[system.edges[i].v0] += m.y;
            bx[system.edges[i].v1] += m.x, bz[system.edges[i].v1] += m.y;
        }
        for (size_t v = 0; v < V; ++v)
            if (!used[v] || !anchored) bx[int(v)] += rest[v].x + shift.x, bz[int(v)] += rest[v].y + shift.y;
        for (size_t v = 0; v < V; ++v)
            if (held[v]) {
                const glm::dvec2 target = kContainWeight * containIn->closestPoint(out.vertices[v]);
                bx[int(v)] += target.x, bz[int(v)] += target.y;
            }
        const Eigen::VectorXd px = solver.solve(bx), pz = solver.solve(bz);
        double moved = 0.0;
        for (size_t v = 0; v < V; ++v) {
            const glm::dvec2 p(px[int(v)], pz[int(v)]);
            moved = std::max(moved, std::abs(p.x - out.vertices[v].x) + std::abs(p.y - out.vertices[v].y));
            out.vertices[v] = p;
        }
        bool newlyHeld = false;
        if (containIn)
            for (size_t v = 0; v < V; ++v)
                if (!held[v] && containIn->distanceOutside(out.vertices[v]) > kContainMargin) held[v] = newlyHeld = true;
        if (newlyHeld) factorise();
        else if (round > 0 && moved < kArapConvergence) break;
        // Rotation step: 2D Procrustes of each quad's rest edges onto its current edges.
        for (size_t f = 0; f < F; ++f) {
            double sc = 0.0, ss = 0.0;
            for (int e = 0; e < 4; ++e) {
                const int a = faces[f][size_t(e)], b = faces[f][size_t((e + 1) % 4)];
                const glm::dvec2 r = rest[size_t(b)] - rest[size_t(a)], p = out.vertices[size_t(b)] - out.vertices[size_t(a)];
                sc += dot(r, p);
                ss += cross(r, p);
            }
            angle[f] = std::atan2(ss, sc);
        }
    }

    classifyFoldedQuads(mesh, out);
    return out;
}

void classifyFoldedQuads(const NavMesh& mesh, FoldedMesh& folded) {
    FOLDVR_CHECK(folded.vertices.size() == mesh.vertexCount(), "one folded position per vertex");
    folded.flippedQuads.clear();
    folded.degenerateQuads.clear();
    for (size_t f = 0; f < mesh.faceCount(); ++f) {
        const auto corners = mesh.faceVertices(int(f));
        std::array<glm::dvec2, 4> q;
        for (int c = 0; c < 4; ++c) q[size_t(c)] = folded.vertices[size_t(corners[size_t(c)])];
        const double area = signedArea(q), restArea = mesh.faceArea(int(f));
        if (std::abs(area) < kDegenerateAreaRatio * restArea) folded.degenerateQuads.push_back(int(f));
        else if (area < 0) folded.flippedQuads.push_back(int(f));
    }
}

}  // namespace foldvr
