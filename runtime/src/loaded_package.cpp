#include "foldvr/runtime/loaded_package.h"

#include <algorithm>

#include "embedded_shaders.h"
#include "foldvr/runtime/errors.h"
#include "foldvr/runtime/geodesic_quads.h"

namespace foldvr {

namespace {
constexpr std::uint32_t kNoChoice = ~std::uint32_t(0);
}  // namespace

LoadedPackage::LoadedPackage(Package package) : package_(std::move(package)) {
    map_ = std::make_unique<BezierMap>(package_.mesh, package_.foldedVertices, package_.foldedMidpoints);
    const HomeChoices& choices = package_.homeChoices;
    choiceOfTriangle_.assign(package_.triangleHome.size(), kNoChoice);
    for (size_t g = 0; g < choices.groups(); ++g) choiceOfTriangle_[choices.copy[choices.start[g]]] = std::uint32_t(g);
    trianglesOfQuad_.assign(package_.mesh.quadCount(), {});
    for (size_t t = 0; t < package_.triangleHome.size(); ++t)
        if (choiceOfTriangle_[t] == kNoChoice) trianglesOfQuad_[size_t(package_.triangleHome[t])].push_back(std::uint32_t(t));
    fogBand_ = foldvr::fogBand(package_.mesh, render().geodesicRadius, render().fogDistance);
    rigidView_ = std::make_unique<RigidView>(package_.mesh, *map_);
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

std::vector<LoadedPackage::DrawnTriangle> LoadedPackage::trianglesNearWithHomes(int quad, glm::dvec2 virtualPosition) const {
    const std::vector<int> near = quadsNear(quad, virtualPosition);
    std::vector<DrawnTriangle> out;
    for (const int q : near)
        for (const std::uint32_t t : trianglesOfQuad_[size_t(q)]) out.push_back({t, q});
    const HomeChoices& choices = package_.homeChoices;
    if (choices.groups() > 0) {
        // The choice as the editor's renderer makes it (RedirectedRenderer::placeUser).
        const std::vector<float> distance = homeDistancesAround(package_.mesh, quad, virtualPosition, render().geodesicRadius);
        for (const std::uint32_t i : chosenEntries(choices, distance))
            if (std::binary_search(near.begin(), near.end(), choices.home[i])) out.push_back({choices.copy[i], choices.home[i]});
    }
    std::sort(out.begin(), out.end(), [](const DrawnTriangle& a, const DrawnTriangle& b) { return a.triangle < b.triangle; });
    return out;
}

std::vector<std::uint32_t> LoadedPackage::trianglesNear(int quad, glm::dvec2 virtualPosition) const {
    std::vector<std::uint32_t> out;
    for (const DrawnTriangle& d : trianglesNearWithHomes(quad, virtualPosition)) out.push_back(d.triangle);
    return out;
}

std::vector<int> LoadedPackage::homesOf(std::uint32_t triangle) const {
    FOLDVR_CHECK(triangle < package_.triangleHome.size(), "triangle out of range");
    const std::uint32_t g = choiceOfTriangle_[triangle];
    if (g == kNoChoice) return {package_.triangleHome[triangle]};
    const HomeChoices& c = package_.homeChoices;
    return std::vector<int>(c.home.begin() + c.start[g], c.home.begin() + c.start[g + 1]);
}

void LoadedPackage::featureWindow(glm::dvec2 virtualPosition, double margin, FeatureBuffer& out) const {
    featureBufferAround(package_.featureBuffer, virtualPosition, render().geodesicRadius + margin, render(), out);
}

const char* redirectionGlsl() { return embeddedShader("redirect_map.glsl"); }

}  // namespace foldvr
