#pragma once
// Step 2 of the method (Alg. 2, docs/pipeline.md "Step 2"): the mass-spring system built from the navigation mesh M,
// the solver that folds it into the physical space P (the energy's minimiser, and the paper's damped dynamics it is
// compared against), the driver, and the recovery of the folded mesh M' from the masses.
//
// Forces and energy. Every force of the paper is written as the negative gradient of one energy, so that the
// solver can take implicit (backward-Euler) steps that converge in tens to hundreds of iterations instead of the
// 10^4 - 3x10^5 explicit steps a damped explicit integration needs:
//   spring (Eq. 3)        E = k/2 (l - l0)^2                       -> tension k (l - l0) along the spring
//                         (plus a barrier that keeps l above 5 % of l0, from 10 % down; see fold_solver.cpp)
//   spring pair (Eq. 4-5) E = k 2^(L a)/2 * lj0 * lk0 * dtheta^2   -> forces perpendicular to the two springs,
//                                                                     F_centre = -(F_j + F_k)
//   boundary              E = g k/2 d^2, d = distance outside P   -> force g k d toward P, only while outside
// The bending length scale lj0 * lk0 (product of the pair's two rest lengths) gives the energy units of k * m^2 and
// keeps the ratio of bending to stretching independent of the mesh's quad size. At rest lengths the force on m_j
// is k 2^(L a) dtheta * lk0 (the paper's Eq. 4 with its implicit 1 m replaced by the other spring's length); unlike
// Eq. 4's equal magnitudes F_j = F_k, the gradient form has zero net torque, so it cannot spin the mesh.
#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/parameters.h"
#include "foldvr/core/project/physical_space.h"

namespace foldvr {

class Context;

// The system of Alg. 2 line 1, built once from M. Rest lengths and angles are the initial layout (undeformed).
struct MassSpringSystem {
    std::vector<glm::dvec2> rest;    // mass i at the midpoint of interior edge i (NavMesh::interiorEdges order)
    std::vector<InteriorEdge> edges; // the interior edge of each mass
    std::vector<std::array<int, 2>> springs;  // every pair of masses of one quad, (lower, higher), ascending
    std::vector<double> restLength;           // metres, per spring
    // A pair of springs (centre, a) and (centre, b) meeting at a mass; restAngle is the signed angle from
    // (a - centre) to (b - centre) at rest, radians in (-pi, pi]. Ordered by centre, then by spring index.
    struct SpringPair {
        int centre = -1, a = -1, b = -1;
        double restAngle = 0.0;
    };
    std::vector<SpringPair> pairs;
    std::vector<int> levels;          // sensitivity level L_i in {0..3} per mass; all 0 (no feature guidance) until set
    glm::dvec2 meshBoundsCentre{0.0}; // centre of M's bounding box; the solver puts it on P's centre

    size_t massCount() const { return rest.size(); }
};

MassSpringSystem buildMassSpringSystem(const NavMesh& mesh);

// Eq. 2: level 0 below mu - sigma, 1 in [mu - sigma, mu), 2 in [mu, mu + sigma], 3 above mu + sigma, with mu and
// sigma the mean and population standard deviation of S. Values exactly on a threshold go to the level above it
// (mu + sigma itself stays 2, so a symmetric two-valued S gives levels 1 and 2). When every S_i is equal there is
// nothing to guide by and every level is 0 ("without feature guidance"). Throws InternalError for non-finite S.
std::vector<int> sensitivityLevels(const std::vector<double>& S);

// Signed angle from u to v in the top view, radians in (-pi, pi].
double signedAngle(glm::dvec2 u, glm::dvec2 v);

// The deformation-resistance forces of one spring pair (Eq. 4-5) as the negative gradient of the pair energy above,
// with dtheta = angle(a - centre, b - centre) - restAngle wrapped into (-pi, pi]. `weight` is k 2^(L a) and
// `lengthScale2` the product of the two rest lengths (m^2). Forces on a and b are perpendicular to their springs and
// the three sum to zero. A spring shorter than 1e-9 m has no direction: all forces are then zero.
struct PairForces {
    glm::dvec2 onCentre{0.0}, onA{0.0}, onB{0.0};
    double dtheta = 0.0;  // radians
    double energy = 0.0;  // joules (k in N/m)
};
PairForces deformationResistance(glm::dvec2 centre, glm::dvec2 a, glm::dvec2 b, double restAngle, double weight,
                                 double lengthScale2);

// The paper's Alg. 2 as motion: unit masses (1 kg) with this velocity damping, integrated in time. Kept as the row
// the direct minimisation is compared against (`foldvr bench fold`).
struct FoldDynamics {
    double damping = 0.5;  // per second
};

// The steppable solver of Alg. 2 lines 2-11 for one stiffness k (the editor animates it; results are bit-identical
// for equal inputs). By default it minimises the energy directly (docs/method.md "Step 2 solved directly"): each
// step() is a Newton step (exact Hessian where positive definite, else the projected one, shifted by a
// Levenberg-Marquardt term) with a line search on the energy. The energy is k times that of k = 1 and the steps do
// not depend on k, so every k gives the same folding. With `dynamics`, each step is instead one linearised
// backward-Euler step of the damped motion with a line search on its incremental potential, the time step growing
// while full steps succeed (pseudo-transient continuation), so late steps are Newton steps too; k then shapes the
// path through the early motion, and so which equilibrium is reached.
// If an (intermediate) equilibrium leaves masses outside P, the boundary gain grows (to at most 1024x the parameter,
// kMaxGainFactor in fold_solver.cpp) and the solver goes on; the minimiser's final equilibrium, at most 1 cm outside,
// is projected into P. A minimiser started within kInsideMargin of P (a warm start) instead keeps its masses within
// that margin along P's axes by projection, with the exact Hessian at every step (docs/method.md "Warm starts"). It
// stops, not fitted, with problem() saying why and how many masses are outside by how much, when the gain may grow
// no more, when no step lowers the energy any more, or at maxIterations.
class FoldSolver {
public:
    // `start`: the masses' positions to start from (an earlier solve's, in the tune loop: docs/method.md "Tune and
    // see"), with the boundary gain that solve ended with (`startGain`, relative to k; 0: the parameter's), since
    // its masses on P's boundary are held there by that gain; empty: M as it is, centred on P.
    FoldSolver(const MassSpringSystem& system, const PhysicalSpace& space, const FoldParameters& params,
               double stiffness, std::optional<FoldDynamics> dynamics = std::nullopt, const std::vector<glm::dvec2>& start = {},
               double startGain = 0.0);
    ~FoldSolver();
    FoldSolver(FoldSolver&&) noexcept;
    FoldSolver& operator=(FoldSolver&&) = delete;  // holds a reference to its system

    void step();  // one integration step; does nothing once finished()

    const std::vector<glm::dvec2>& positions() const { return x_; }
    // The minimiser's equilibrium before its masses were put inside P exactly (empty before it converged): where a
    // warm start resumes from, since the projection can squeeze a short spring past the barrier's end.
    const std::vector<glm::dvec2>& equilibriumPositions() const { return equilibrium_; }
    double energy() const { return energy_; }  // total energy at positions(), joules
    bool equilibrium() const;  // every force under the tolerance (per unit k for the minimiser), every velocity too
    bool converged() const;  // equilibrium() and every mass inside P (within kInsideMargin)
    bool finished() const { return converged() || !problem_.empty(); }
    const std::string& problem() const { return problem_; }  // why it stopped without converging, or empty
    size_t iterations() const { return iterations_; }
    double maxOutside() const;   // metres the worst mass is outside P (0 when all inside)
    size_t massesOutside() const;  // masses outside P by more than kInsideMargin (contained: along either axis)
    double maxForce() const { return maxForce_; }  // newtons, largest net force on a mass
    double maxSpeed() const { return maxSpeed_; }  // metres per second
    double boundaryGain() const { return gain_; }  // current gain relative to k (after any growth)
    double stiffness() const { return k_; }

    static constexpr double kInsideMargin = 0.01;  // metres: a mass this close outside P counts as inside

private:
    void updateForces();  // forces_, maxForce_, energy_ at x_
    void stepPenalty();    // a Newton (or backward-Euler) step with containment as the boundary penalty
    void stepContained();  // a projected Newton step that keeps every mass inside box_
    void checkStop();
    void projectIntoSpace();
    double forceTolerance() const;
    std::string outsideText() const;  // "N of M masses outside P (by up to D m)"

    const MassSpringSystem& system_;
    PhysicalSpace space_;
    PhysicalSpace box_;  // P grown by kInsideMargin: what contained steps hold the masses in
    FoldParameters params_;
    std::optional<FoldDynamics> dynamics_;
    double k_;
    double gain_;
    std::vector<glm::dvec2> equilibrium_;
    double timeStep_;  // the dynamics' h
    double shift_;     // the minimiser's Levenberg-Marquardt shift, N/m
    bool exactWorked_ = false;  // the last step's exact Hessian was positive definite
    // Started within kInsideMargin of P (a warm start): the same energy minimised with the masses held in box_ by
    // projection, the exact Hessian tried at every step with its own shift (docs/method.md "Warm starts").
    bool contained_ = false;
    double exactShift_;  // N/m, added to the exact Hessian's diagonal in contained steps
    struct Linear;              // the Hessian's pattern and the linear solver, kept between steps (fold_solver.cpp)
    std::unique_ptr<Linear> linear_;
    std::vector<double> pairWeight_;  // k 2^(L a) per pair
    std::vector<double> pairScale2_;  // product of the pair's rest lengths, m^2
    std::vector<glm::dvec2> x_, v_, forces_;
    double energy_ = 0.0, maxForce_ = 0.0, maxSpeed_ = 0.0;
    size_t iterations_ = 0;
    std::string problem_;
};

// Angle change of every spring pair at the given positions, degrees (absolute value), in system.pairs order.
std::vector<double> pairAngleChanges(const MassSpringSystem& system, const std::vector<glm::dvec2>& positions);
// Current length / rest length of every spring, in system.springs order.
std::vector<double> springLengthRatios(const MassSpringSystem& system, const std::vector<glm::dvec2>& positions);

struct FoldReport {
    bool fitted = false;        // an equilibrium with every mass inside P was found
    double stiffness = 0.0;     // the k of the kept run
    size_t iterations = 0;      // of the kept run
    double totalAngleChange = 0.0;  // degrees, sum over pairs of |dtheta|
    double boundaryGain = 0.0;  // the gain (relative to k) the kept run ended with
    double maxOutside = 0.0;    // metres the worst mass of the kept run is outside P
    std::string problem;        // what did not fit, by how much (empty when fitted)
    std::vector<glm::dvec2> positions;     // masses, physical top-view coordinates
    std::vector<glm::dvec2> equilibriumPositions;  // the same before they were put inside P (FoldSolver's; may be empty)
    std::vector<double> pairAngleChange;   // degrees, per SpringPair
    std::vector<double> springLengthRatio; // per spring
};

// The paper runs Alg. 2 "multiple times, initializing the mass-spring system with different stiffness coefficients"
// and keeps the least total angle change. The energy is k times that of k = 1, so its minimiser is the same for
// every k; the set only ever chose among paths of the damped motion (FoldDynamics). FoldVR folds once, at this k.
// The paper's set stays for the comparison (`foldvr bench fold`).
inline constexpr double kFoldStiffness = 1.0;
inline constexpr std::array<double, 4> kPaperStiffnessSet{0.5, 1.0, 2.0, 4.0};

// Runs the minimiser (FoldSolver without dynamics) at kFoldStiffness to its end. When it does not fit, the result
// says so (fitted = false, problem). Reports progress "fold" and polls cancellation between steps.
FoldReport foldNavMesh(const MassSpringSystem& system, const PhysicalSpace& space, const FoldParameters& params,
                       Context& context, const std::vector<glm::dvec2>& start = {}, double startGain = 0.0);

// M' (docs/pipeline.md "Step 2", Recovering M'): every vertex of M placed so that interior-edge midpoints follow
// their masses and each quad stays as rigid as possible (an as-rigid-as-possible fit: per-quad rotations, sparse
// least squares). A rigid motion of all masses gives the same rigid motion of M up to round-off. Flipped quads have
// reversed orientation; degenerate quads keep under kDegenerateAreaRatio of their area (see fold_recover.cpp).
struct FoldedMesh {
    std::vector<glm::dvec2> vertices;  // top view, indexed like M's vertices
    std::vector<int> flippedQuads, degenerateQuads;  // ascending face indices
};
// With `containIn`, vertices that would end outside P are pulled onto its boundary (a soft constraint of the same
// weight as the midpoints'), so walking to the end of a dead-end quad stays in the room; without it, the plain fit.
FoldedMesh recoverFoldedMesh(const NavMesh& mesh, const MassSpringSystem& system,
                             const std::vector<glm::dvec2>& massPositions, const PhysicalSpace* containIn = nullptr);
// Fills folded.flippedQuads and degenerateQuads from folded.vertices (any folding method's M').
void classifyFoldedQuads(const NavMesh& mesh, FoldedMesh& folded);

}  // namespace foldvr
