#pragma once
// The energy of the mass-spring system (mass_spring.h states each term) with its forces and Hessian, and the
// Hessian's fixed sparsity pattern. Shared by the solver sources; not part of the public API.
#include <array>
#include <vector>

#include <Eigen/SparseCore>
#include <glm/vec2.hpp>

#include "block_pattern.h"
#include "foldvr/core/fold/mass_spring.h"
#include "foldvr/core/project/physical_space.h"

namespace foldvr::fold_detail {

// Every term touches the same blocks at every step, so the pattern is built once and assembly writes straight
// into the value array (block_pattern.h).
struct HessianPattern {
    Eigen::SparseMatrix<double> matrix;              // full symmetric 2n x 2n; values rewritten by every assembly
    std::vector<BlockSlot> diagonal;                 // (i, i) per mass
    std::vector<std::array<BlockSlot, 4>> springs;   // (p, p), (q, q), (p, q), (q, p) per spring
    std::vector<std::array<BlockSlot, 9>> pairs;     // (r, c) for r, c in (centre, a, b), row-major, per pair
};
HessianPattern buildHessianPattern(const MassSpringSystem& system);

struct EnergyModel {
    const MassSpringSystem& system;
    const PhysicalSpace& space;
    double k, gain;
    const std::vector<double>& pairWeight;  // k 2^(L a) per pair
    const std::vector<double>& pairScale2;  // product of the pair's rest lengths, m^2

    // Energy at x (infinity where a spring is shorter than the barrier allows); forces = -gradient when given.
    // With `hessian`, its values are overwritten: exact = false projects every term to positive semi-definite
    // (always a descent direction), exact = true keeps the full Hessian (quadratic convergence near a stable
    // equilibrium, but possibly indefinite).
    double evaluate(const std::vector<glm::dvec2>& x, std::vector<glm::dvec2>* forces, HessianPattern* hessian,
                    bool exact = false) const;
};

}  // namespace foldvr::fold_detail
