#pragma once
// Checks of generated and edited navigation meshes shared by the tests: one piece, no T-junction.
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "foldvr/core/navmesh/navmesh.h"

namespace foldvr::test {

// How many faces are reachable from face 0 through shared edges (the face count when the mesh is one piece).
inline size_t facesReachableFromFirst(const NavMesh& mesh) {
    if (mesh.faceCount() == 0) return 0;
    std::vector<char> seen(mesh.faceCount(), 0);
    std::vector<int> stack{0};
    seen[0] = 1;
    size_t reached = 1;
    while (!stack.empty()) {
        const int f = stack.back();
        stack.pop_back();
        for (const int n : mesh.faceNeighbours(f))
            if (!seen[size_t(n)]) seen[size_t(n)] = 1, ++reached, stack.push_back(n);
    }
    return reached;
}

// No vertex lies inside an edge it does not end (a T-junction would leave a crack the folding can open).
inline void expectNoTJunction(const NavMesh& mesh) {
    for (size_t f = 0; f < mesh.faceCount(); ++f) {
        const auto q = mesh.faceVertices(int(f));
        for (size_t k = 0; k < 4; ++k) {
            const glm::dvec2 a = mesh.vertex(q[k]), d = mesh.vertex(q[(k + 1) % 4]) - a;
            for (size_t v = 0; v < mesh.vertexCount(); ++v) {
                if (int(v) == q[k] || int(v) == q[(k + 1) % 4]) continue;
                const glm::dvec2 p = mesh.vertex(int(v));
                const double u = glm::dot(p - a, d) / glm::dot(d, d);
                if (u <= 0.01 || u >= 0.99) continue;
                EXPECT_GT(glm::length(p - (a + u * d)), 1e-3) << "vertex " << v << " inside an edge of quad " << f;
            }
        }
    }
}

}  // namespace foldvr::test
