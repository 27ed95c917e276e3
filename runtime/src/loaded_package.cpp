#include "foldvr/runtime/loaded_package.h"

#include <algorithm>

#include "embedded_shaders.h"
#include "foldvr/runtime/geodesic_quads.h"

namespace foldvr {

LoadedPackage::LoadedPackage(Package package) : package_(std::move(package)) {
    map_ = std::make_unique<BezierMap>(package_.mesh, package_.foldedVertices, package_.foldedMidpoints);
    trianglesOfQuad_.assign(package_.mesh.quadCount(), {});
    for (size_t t = 0; t < package_.triangleHome.size(); ++t) trianglesOfQuad_[size_t(package_.triangleHome[t])].push_back(std::uint32_t(t));
    fogBand_ = foldvr::fogBand(package_.mesh, render().geodesicRadius, render().fogDistance);
}

RedirectedVertex LoadedPackage::prepareVertex(glm::vec3 position, glm::vec2 uv, int homeQuad) const {
    RedirectedVertex v;
    v.position = position;
    v.uv = uv;
    const glm::dvec2 p(position.x, position.z);
    const int anchor = map_->mapFromQuad(homeQuad, p);
    v.mapped = glm::vec2(map_->mapAtNearest(anchor, p));
    setFogCoordinates(v, package_.mesh.corners(homeQuad));  // as the editor's redirected scene does
    const FeatureBuffer& tb = package_.featureBuffer;
    if (tb.width <= 0 || tb.height <= 0) return v;
    const glm::dvec2 pMax(tb.localMax[tb.texelAt(p)]);
    const LocalMaxFrame frame = localMaxFrame(*map_, anchor, pMax);
    v.localMaxMapped = frame.mapped;
    v.jacobian = acrossSeam(p, glm::dvec2(v.mapped), pMax, frame) ? glm::vec4(0.0f) : frame.jacobian;
    return v;
}

std::vector<int> LoadedPackage::quadsNear(int quad, glm::dvec2 virtualPosition) const {
    return quadsWithinGeodesicRadius(package_.mesh, quad, virtualPosition, render().geodesicRadius);
}

std::vector<std::uint32_t> LoadedPackage::trianglesNear(int quad, glm::dvec2 virtualPosition) const {
    std::vector<std::uint32_t> out;
    for (const int q : quadsNear(quad, virtualPosition))
        out.insert(out.end(), trianglesOfQuad_[size_t(q)].begin(), trianglesOfQuad_[size_t(q)].end());
    std::sort(out.begin(), out.end());
    return out;
}

void LoadedPackage::featureWindow(glm::dvec2 virtualPosition, double margin, FeatureBuffer& out) const {
    featureBufferAround(package_.featureBuffer, virtualPosition, render().geodesicRadius + margin, render(), out);
}

const char* redirectionGlsl() { return embeddedShader("redirect_map.glsl"); }

}  // namespace foldvr
