#include "block_pattern.h"

#include <algorithm>

#include "foldvr/runtime/errors.h"

namespace foldvr::fold_detail {

Eigen::SparseMatrix<double> blockPatternMatrix(int n, const std::vector<std::array<int, 2>>& blocks) {
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(4 * (2 * blocks.size() + size_t(n)));
    const auto block = [&](int p, int q) {
        for (int r = 0; r < 2; ++r)
            for (int c = 0; c < 2; ++c) entries.emplace_back(2 * p + r, 2 * q + c, 0.0);
    };
    for (int i = 0; i < n; ++i) block(i, i);
    for (const auto& b : blocks) block(b[0], b[1]), block(b[1], b[0]);
    Eigen::SparseMatrix<double> matrix(2 * n, 2 * n);
    matrix.setFromTriplets(entries.begin(), entries.end());  // keeps the explicit zeros: the pattern
    matrix.makeCompressed();
    return matrix;
}

BlockSlot blockSlot(const Eigen::SparseMatrix<double>& m, int p, int q) {
    const auto find = [&](int row, int column) {
        const int* begin = m.innerIndexPtr() + m.outerIndexPtr()[column];
        const int* end = m.innerIndexPtr() + m.outerIndexPtr()[column + 1];
        const int* it = std::lower_bound(begin, end, row);
        FOLDVR_CHECK(it != end && *it == row && it + 1 != end && it[1] == row + 1, "Hessian block missing");
        return int(it - m.innerIndexPtr());
    };
    return BlockSlot{find(2 * p, 2 * q), find(2 * p, 2 * q + 1)};
}

}  // namespace foldvr::fold_detail
