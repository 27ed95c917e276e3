// The Step 3 vertex program on the CPU (redirect_vertex.h has the math; shaders/redirect_map.glsl must match it), and the
// nearest-texel lookup of the feature buffer TB that both use.
#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/redirect_vertex.h"

namespace foldvr {

namespace {
// Metres: below this |p - p_max| the direction p_max -> p is undefined; the vertex keeps its global p'.
constexpr double kMinOffset = 1e-6;
// Metres: below this |q' - p'_max| the map is (numerically) singular at p_max, so W has no direction.
constexpr double kMinMappedOffset = 1e-12;
}  // namespace

size_t FeatureBuffer::texelAt(glm::dvec2 p) const {
    if (width <= 0 || height <= 0) return 0;  // callers check for an empty buffer; 0 keeps the index harmless
    const double fx = std::floor((p.x - origin.x) / texelSize) - offset.x, fy = std::floor((p.y - origin.y) / texelSize) - offset.y;
    // Clamp in double first: a point far outside would overflow int.
    const int x = int(std::clamp(fx, 0.0, double(width - 1))), y = int(std::clamp(fy, 0.0, double(height - 1)));
    return size_t(y) * size_t(width) + size_t(x);
}

bool FeatureBuffer::covers(glm::dvec2 p) const {
    const double fx = std::floor((p.x - origin.x) / texelSize) - offset.x, fy = std::floor((p.y - origin.y) / texelSize) - offset.y;
    return fx >= 0.0 && fy >= 0.0 && fx < double(width) && fy < double(height);
}

glm::vec3 redirectVertex(const RedirectedVertex& vertex, const FeatureBuffer& tb, const RenderParameters& parameters) {
    const glm::dvec2 p(vertex.position.x, vertex.position.z);
    const glm::dvec2 mapped(vertex.mapped);  // p', the global step
    glm::dvec2 final = mapped;
    if (parameters.refinement && tb.width > 0 && tb.height > 0 && tb.covers(p)) {
        const size_t t = tb.texelAt(p);
        const double density = tb.density[t];
        const glm::dvec2 pMax(tb.localMax[t]);
        // p'_max and J of this copy, in its home region (not TB's, taken in p_max's own region).
        const glm::dvec2 pMaxMapped(vertex.localMaxMapped);
        const glm::vec4 jv = vertex.jacobian;
        const glm::dmat2 J(jv.x, jv.y, jv.z, jv.w);  // column-major, as stored
        const glm::dvec2 offset = p - pMax;
        const double distance = glm::length(offset);
        if (density > 0.0 && distance > kMinOffset) {
            const glm::dvec2 q = pMax + parameters.epsilon * offset / distance;
            const glm::dvec2 qMapped = pMaxMapped + J * (q - pMax);
            const glm::dvec2 d = q - pMax, dMapped = qMapped - pMaxMapped;
            const double dMappedLength = glm::length(dMapped);
            if (dMappedLength > kMinMappedOffset) {
                // W: rotation by the angle from d to d', then p_max -> p'_max.
                const glm::dvec2 a = d / glm::length(d), b = dMapped / dMappedLength;
                const double c = a.x * b.x + a.y * b.y, s = a.x * b.y - a.y * b.x;
                const glm::dvec2 rel = p - pMax;
                glm::dvec2 pr = pMaxMapped + glm::dvec2(c * rel.x - s * rel.y, s * rel.x + c * rel.y);
                // Eq. 6, written without the division so that p' == p'_max needs no special case.
                if (glm::length(pMaxMapped - pr) > parameters.sMax * glm::length(pMaxMapped - mapped))
                    pr = (mapped - pMaxMapped) * parameters.sMax + pMaxMapped;
                final = mapped + density * (pr - mapped);
            }
        }
    }
    return {float(final.x), vertex.position.y, float(final.y)};
}

void setFogCoordinates(RedirectedVertex& vertex, const std::array<glm::dvec2, 4>& homeCorners) {
    const glm::dvec2 p(vertex.position.x, vertex.position.z);
    const glm::dvec2 st = glm::clamp(bezier::invertBilinear(homeCorners, p), 0.0, 1.0);
    vertex.homeST = glm::vec2(st);
    vertex.offMesh = float(glm::length(p - bezier::bilinear(homeCorners, st)));
}

}  // namespace foldvr
