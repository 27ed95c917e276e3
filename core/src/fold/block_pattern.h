#pragma once
// A symmetric sparse matrix of 2x2 blocks, one per pair of points of the plane, on a pattern fixed before the first
// assembly. Every term of a fold touches the same blocks at every Newton step, so assembly adds straight into the
// value array through slots found once: no triplets, no sorting (setFromTriplets took a quarter of each mass-spring
// step on 3,200 masses, and three quarters of each isometric step on a split path network, whose spring pairs give
// 4.4 M triplets). Shared by the solver sources; not part of the public API.
#include <array>
#include <vector>

#include <Eigen/SparseCore>

namespace foldvr::fold_detail {

// Where the four values of the 2x2 block between points p and q live in the matrix's value array: column 2q holds
// rows 2p, 2p + 1 at column0, column0 + 1; column 2q + 1 holds them at column1, column1 + 1.
struct BlockSlot {
    int column0 = 0, column1 = 0;
};

// The 2n x 2n matrix with explicit zeros at every block (p, q) listed, its mirror (q, p) and every (i, i); compressed.
Eigen::SparseMatrix<double> blockPatternMatrix(int n, const std::vector<std::array<int, 2>>& blocks);
// The slot of block (p, q) in a matrix built by blockPatternMatrix (checked: the block must be in its pattern).
BlockSlot blockSlot(const Eigen::SparseMatrix<double>& matrix, int p, int q);

// Adds the symmetric-or-not 2x2 block [[h00, h01], [h10, h11]] at `slot`.
inline void addBlock(double* values, BlockSlot slot, double h00, double h01, double h10, double h11) {
    values[slot.column0] += h00;
    values[slot.column0 + 1] += h10;
    values[slot.column1] += h01;
    values[slot.column1 + 1] += h11;
}

}  // namespace foldvr::fold_detail
