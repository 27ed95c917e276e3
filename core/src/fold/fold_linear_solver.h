#pragma once
// The linear solve of each implicit step, (H + inertia I) dx = rhs, on the Hessian's fixed pattern. Not part of
// the public API.
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

namespace foldvr::fold_detail {

// A sparse LDLT factorisation per step, its symbolic analysis (AMD ordering, elimination tree) done once because
// the pattern never changes. Conjugate gradients preconditioned by the previous step's factorisation was tried and
// measured slower on the warehouse fold (3,200 masses): consecutive matrices differ too much (time-step growth,
// switches between the exact and the projected Hessian), and CG needed more than 12 iterations in 3 of 4 steps.
class SteppingLinearSolver {
public:
    // Solves `matrix` x = rhs. Returns false when the matrix is not positive definite (a non-positive pivot);
    // x is then unusable.
    bool solve(const Eigen::SparseMatrix<double>& matrix, const Eigen::VectorXd& rhs, Eigen::VectorXd& x);

    size_t factorisations() const { return factorisations_; }

private:
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
    bool analysed_ = false;
    size_t factorisations_ = 0;
};

}  // namespace foldvr::fold_detail
