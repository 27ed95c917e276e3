// Alg. 2 line 1: the mass-spring system of M (masses on interior edges, springs within quads, spring pairs at
// masses) and the discretisation of sensitivities into levels (Eq. 2).
#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "foldvr/core/fold/mass_spring.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {

double signedAngle(glm::dvec2 u, glm::dvec2 v) {
    const double cross = u.x * v.y - u.y * v.x, dot = u.x * v.x + u.y * v.y;
    double angle = std::atan2(cross, dot);
    if (angle <= -M_PI) angle = M_PI;  // keep the half-open range (-pi, pi]
    return angle;
}

MassSpringSystem buildMassSpringSystem(const NavMesh& mesh) {
    MassSpringSystem system;
    system.edges = mesh.interiorEdges();
    const size_t n = system.edges.size();
    system.rest.reserve(n);
    std::vector<std::vector<int>> faceMasses(mesh.faceCount());
    for (size_t i = 0; i < n; ++i) {
        const InteriorEdge& e = system.edges[i];
        system.rest.push_back(0.5 * (mesh.vertex(e.v0) + mesh.vertex(e.v1)));
        faceMasses[size_t(e.face0)].push_back(int(i));  // ascending, since masses are visited in order
        faceMasses[size_t(e.face1)].push_back(int(i));
    }

    // Every pair of masses of a quad. Sorting and de-duplicating keeps the order independent of face order and
    // guards against two quads sharing two interior edges (then the spring would be counted twice).
    for (const std::vector<int>& masses : faceMasses)
        for (size_t p = 0; p < masses.size(); ++p)
            for (size_t q = p + 1; q < masses.size(); ++q) system.springs.push_back({masses[p], masses[q]});
    std::sort(system.springs.begin(), system.springs.end());
    system.springs.erase(std::unique(system.springs.begin(), system.springs.end()), system.springs.end());
    system.restLength.reserve(system.springs.size());
    for (const auto& s : system.springs) {
        const glm::dvec2 d = system.rest[size_t(s[1])] - system.rest[size_t(s[0])];
        system.restLength.push_back(std::sqrt(d.x * d.x + d.y * d.y));
    }

    // Pairs of springs meeting at each mass: every two of its springs, in spring order.
    std::vector<std::vector<int>> incident(n);
    for (size_t s = 0; s < system.springs.size(); ++s) {
        incident[size_t(system.springs[s][0])].push_back(int(s));
        incident[size_t(system.springs[s][1])].push_back(int(s));
    }
    for (size_t c = 0; c < n; ++c) {
        const auto other = [&](int s) {
            const auto& sp = system.springs[size_t(s)];
            return sp[0] == int(c) ? sp[1] : sp[0];
        };
        for (size_t p = 0; p < incident[c].size(); ++p)
            for (size_t q = p + 1; q < incident[c].size(); ++q) {
                MassSpringSystem::SpringPair pair;
                pair.centre = int(c);
                pair.a = other(incident[c][p]);
                pair.b = other(incident[c][q]);
                pair.restAngle = signedAngle(system.rest[size_t(pair.a)] - system.rest[c],
                                             system.rest[size_t(pair.b)] - system.rest[c]);
                system.pairs.push_back(pair);
            }
    }
    system.levels.assign(n, 0);
    glm::dvec2 lo, hi;
    mesh.bounds(lo, hi);
    system.meshBoundsCentre = 0.5 * (lo + hi);
    return system;
}

std::vector<int> sensitivityLevels(const std::vector<double>& S) {
    std::vector<int> levels(S.size(), 0);
    if (S.empty()) return levels;
    for (size_t i = 0; i < S.size(); ++i)
        FOLDVR_CHECK(std::isfinite(S[i]), "sensitivity of mass " + std::to_string(i) + " is not finite");
    const auto [lo, hi] = std::minmax_element(S.begin(), S.end());
    if (*lo == *hi) return levels;  // nothing to guide by: no feature guidance
    const double mu = std::accumulate(S.begin(), S.end(), 0.0) / double(S.size());
    double var = 0.0;
    for (double s : S) var += (s - mu) * (s - mu);
    const double sigma = std::sqrt(var / double(S.size()));
    for (size_t i = 0; i < S.size(); ++i) {
        const double s = S[i];
        levels[i] = s < mu - sigma ? 0 : s < mu ? 1 : s <= mu + sigma ? 2 : 3;
    }
    return levels;
}

}  // namespace foldvr
