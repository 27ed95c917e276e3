// The per-step sparse LDLT solve (fold_linear_solver.h).
#include "fold_linear_solver.h"

namespace foldvr::fold_detail {

bool SteppingLinearSolver::solve(const Eigen::SparseMatrix<double>& matrix, const Eigen::VectorXd& rhs,
                                 Eigen::VectorXd& x) {
    if (!analysed_) {
        ldlt_.analyzePattern(matrix);
        analysed_ = true;
    }
    ldlt_.factorize(matrix);
    ++factorisations_;
    if (ldlt_.info() != Eigen::Success || !(ldlt_.vectorD().minCoeff() > 0.0)) return false;
    x = ldlt_.solve(rhs);
    return true;
}

}  // namespace foldvr::fold_detail
