#pragma once
// The isometric baseline: a re-implementation in the spirit of Smooth Assembled Mappings (Dong et al.
// 2017), not the authors' code. M's quads, split along their 0-2 diagonal, are mapped into P by minimising the
// symmetric Dirichlet energy of every triangle's Jacobian J (SAM's low isometric distortion energy):
//   E_t = w_t A_t (sigma_1^2 + sigma_1^-2 + sigma_2^2 + sigma_2^-2) = w_t A_t (|J|_F^2 + |J^-1|_F^2),
// 4 w_t A_t at an isometry and infinite for a degenerate triangle, plus a barrier that keeps every vertex inside P,
// and optionally FoldVR's walking term (IsometricFoldOptions::walkingWeight, docs/method.md "Which folding keeps
// walking length"), which SAM does not have.
// A projected Newton method (per-triangle Hessians made positive semi-definite, Eigen's sparse LDLT) with a line
// search that never lets a triangle flip or a vertex cross a wall, from M scaled uniformly into P (injective), so
// the result is locally injective. SAM's patch decomposition and assembly is not implemented: the shared
// navigation meshes have under 4,000 triangles, which one global Newton solve handles in seconds.
#include <array>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

namespace foldvr {

class Context;
class NavMesh;
struct MassSpringSystem;
struct PhysicalSpace;

struct IsometricFoldOptions {
    // Stop when the decrease the next Newton step predicts (half the Newton decrement) falls below this fraction of
    // the energy. The projected Hessian converges only linearly where the energy is not convex (walls, buckling),
    // so a tighter value costs many steps for little: on the shared meshes 1e-6 stops within 0.5 % of the energy
    // that 1e-9 reaches after up to three times as many steps.
    double tolerance = 1e-6;
    int maxIterations = 1000;
    // The wall barrier acts within this fraction of P's shorter side from a wall (2 %: 8 cm in a 4 m room), so a
    // mesh that fits with that clearance is not touched by it.
    double wallClearanceRatio = 0.02;
    // Walking length: per triangle (as triangleWeight), the unit direction in M a visitor walks there (zero: none),
    // and the weight of keeping lengths along it, w_t A_t walkingWeight (s + 1/s) with s = |J d|^2 (the symmetric
    // Dirichlet of J restricted to d: 2 at an isometry). 0 turns it off.
    std::vector<glm::dvec2> walkingDirection;
    double walkingWeight = 0.0;
    // No crumpled spring pair: the spring pairs of the mass-spring system (masses at the midpoints of M's interior
    // edges), each as the vertex pairs of its centre's, a's and b's edge, with the signed rest angle from (a - centre)
    // to (b - centre); and the largest change of that angle allowed (radians, 0: no limit). A barrier over the last
    // third below the limit keeps every pair's change under it (docs/method.md "Which folding keeps walking length").
    struct AnglePair {
        std::array<int, 2> centre, a, b;
        double restAngle = 0.0;
    };
    std::vector<AnglePair> anglePairs;
    double maxAngleChange = 0.0;
    // Bending resistance on the same pairs, the paper's Eq. 5 in this folding: per pair the factor 2^(a L) of its
    // centre's level (empty: none), and the weight: a pair turned by 45 degrees with factor 1 costs bendingWeight
    // times a mean triangle's w A (0: no bending term).
    std::vector<double> pairBendingFactor;
    double bendingWeight = 0.0;
    // Creases on the same pairs: a pair whose change exceeds creaseAngle (radians) costs creaseWeight times a mean
    // triangle's w A per (excess / creaseAngle)^2 (0: no crease term; docs/method.md "Creases").
    double creaseAngle = 0.0;
    double creaseWeight = 0.0;
    // Where to start (M' of an earlier solve, indexed like M's vertices), instead of M shrunk into P: the tune loop
    // starts from its current result (docs/method.md "Tune and see"). Used when it is feasible (every triangle
    // unflipped and clear of the walls); otherwise the usual start.
    std::vector<glm::dvec2> start;
    // Radians: the usual start turns M by this about its bounding box's centre before shrinking it into P (M that
    // fits P as it is starts as it is). Different turns reach different local minima (docs/method.md "Several
    // starts").
    double startTurn = 0.0;
};

struct IsometricFoldResult {
    std::vector<glm::dvec2> vertices;  // M' top view, indexed like M's vertices
    bool converged = false;            // the decrement fell under the tolerance
    size_t iterations = 0;
    std::vector<double> energyHistory; // total energy at the start and after every step (never increasing)
    double predictedDecrease = 0.0;    // of the last Newton step computed (under tolerance x energy when converged)
    double distortionPerArea = 0.0;    // symmetric Dirichlet energy / sum of w_t A_t: 4 for an isometry
    std::string problem;               // why it stopped early, or empty
};

// `triangleWeight`: w_t per triangle (two per quad, quad f giving triangles 2f and 2f + 1), empty for all 1.
// Polls context for cancellation between steps and reports progress "isometric".
IsometricFoldResult foldIsometric(const NavMesh& mesh, const PhysicalSpace& space,
                                  const std::vector<double>& triangleWeight, const IsometricFoldOptions& options,
                                  Context& context);

// Whether the usual start is M itself (it keeps the barrier's clearance from every wall), so that
// IsometricFoldOptions::startTurn changes nothing.
bool startsAsItIs(const NavMesh& mesh, const PhysicalSpace& space, const IsometricFoldOptions& options);

// The feature-guided weights: every triangle of quad f gets 2^(a L_f), L_f the highest sensitivity level of the
// masses on f's edges (Eq. 5's factor), so the quads a visitor looks at resist distortion as the mass-spring's
// bending does. `massLevels` in NavMesh::interiorEdges order.
std::vector<double> featureTriangleWeights(const NavMesh& mesh, const std::vector<int>& massLevels, double a);

// The spring pairs of M's mass-spring system (system.pairs order) as IsometricFoldOptions::anglePairs take them.
std::vector<IsometricFoldOptions::AnglePair> anglePairsOf(const MassSpringSystem& system);

}  // namespace foldvr
