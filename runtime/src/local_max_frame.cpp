// p'_max and J per vertex copy (redirect_vertex.h, localMaxFrame), and the seam test that drops them.
#include <glm/geometric.hpp>

#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/redirect_vertex.h"

namespace foldvr {
namespace {

// Metres: mapFrom(anchor, p_max) within this of map(p_max) is the same region's map there, whose Jacobian
// BezierMap::jacobian gives (analytically inside M).
constexpr double kSameRegion = 1e-9;
// Metres: the central-difference step of mapFrom(anchor, .) where the anchor's region differs from p_max's own.
constexpr double kJacobianStep = 1e-4;
// Relative to |p_max - p|: how far p'_max may lie from its first-order prediction p' + J (p_max - p) before p and
// p_max count as lying on two sides of a seam of the copy's map. Within a piece the error is second order, about
// |d^2 map| |p_max - p|^2 / 2 with |p_max - p| under 0.75 m: under half of |p_max - p| wherever the map is smooth
// at the window's scale, while a seam is a jump of metres.
constexpr double kSeamTolerance = 0.5;

}  // namespace

LocalMaxFrame localMaxFrame(const BezierMap& map, int anchorQuad, glm::dvec2 pMax) {
    const glm::dvec2 mapped = map.mapFrom(anchorQuad, pMax);
    glm::dmat2 j;
    if (glm::length(mapped - map.map(pMax)) <= kSameRegion) {
        j = map.jacobian(pMax);
    } else {
        const glm::dvec2 hx(kJacobianStep, 0), hz(0, kJacobianStep);
        j = glm::dmat2((map.mapFrom(anchorQuad, pMax + hx) - map.mapFrom(anchorQuad, pMax - hx)) / (2 * kJacobianStep),
                       (map.mapFrom(anchorQuad, pMax + hz) - map.mapFrom(anchorQuad, pMax - hz)) / (2 * kJacobianStep));
    }
    return {glm::vec2(mapped), glm::vec4(j[0][0], j[0][1], j[1][0], j[1][1])};
}

bool acrossSeam(glm::dvec2 p, glm::dvec2 mapped, glm::dvec2 pMax, const LocalMaxFrame& frame) {
    // Within one piece the map is smooth at the scale of the window; a seam (the region changes between p and
    // p_max, or J at p_max straddles one) puts p'_max metres from where p's piece of the map puts p_max, and W
    // anchored there would carry the vertex metres away.
    const glm::dmat2 j(frame.jacobian.x, frame.jacobian.y, frame.jacobian.z, frame.jacobian.w);
    const glm::dvec2 predicted = mapped + j * (pMax - p);
    return glm::length(glm::dvec2(frame.mapped) - predicted) > kSeamTolerance * glm::length(pMax - p);
}

}  // namespace foldvr
