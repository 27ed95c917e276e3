#pragma once
// A package ready to play: the package's data with its Bezier map built, and the per-frame queries an engine makes
// (docs/integration.md). Runtime library (glm and std only). Immutable after construction, so one LoadedPackage
// may be read from any number of threads; each user keeps their own Tracker (tracker.h) and feature window.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/geodesic_quads.h"
#include "foldvr/runtime/package.h"
#include "foldvr/runtime/redirect_vertex.h"
#include "foldvr/runtime/rigid_view.h"

namespace foldvr {

class LoadedPackage {
public:
    explicit LoadedPackage(Package package);
    static LoadedPackage open(const std::string& path) { return LoadedPackage(readPackage(path)); }

    const Package& package() const { return package_; }
    const QuadMesh& mesh() const { return package_.mesh; }
    const BezierMap& map() const { return *map_; }
    const RenderParameters& render() const { return package_.info.render; }
    // The fog band of the package's mesh and parameters (a median over the quads: computed once, at load).
    const FogBand& fogBand() const { return fogBand_; }
    // The rigid view's camera yaw (render().rigidView; rigid_view.h): where the visitor looks in the virtual scene.
    const RigidView& rigidView() const { return *rigidView_; }

    // The global step of a virtual top-view point: p -> p' (BezierMap::map).
    glm::dvec2 mapPoint(glm::dvec2 virtualPoint) const { return map_->map(virtualPoint); }
    // The vertex program's inputs for a vertex of a face drawn from home quad `homeQuad` (a face's home: the quad
    // nearest its centroid): p' in the piece of the map the vertex follows, and p'_max and J there (J = 0 across a
    // seam). What buildRedirectedScene gives each vertex copy of the baked scene.
    RedirectedVertex prepareVertex(glm::vec3 position, glm::vec2 uv, int homeQuad) const;
    // The quads within the geodesic radius of the user (at virtualPosition, in quad `quad`), ascending.
    std::vector<int> quadsNear(int quad, glm::dvec2 virtualPosition) const;
    // The baked scene's triangles to draw around the user, each with the home it is drawn from this frame: its
    // home quad, or for a triangle with a choice of homes (Package::homeChoices) the one chooseHomes picks; those
    // whose home is among quadsNear, ascending by triangle.
    struct DrawnTriangle {
        std::uint32_t triangle;  // index / 3 into the baked scene's index buffer
        int home;
    };
    std::vector<DrawnTriangle> trianglesNearWithHomes(int quad, glm::dvec2 virtualPosition) const;
    // Their triangles alone.
    std::vector<std::uint32_t> trianglesNear(int quad, glm::dvec2 virtualPosition) const;
    // The homes a baked triangle may be drawn from, its home quad first (one unless it has a choice).
    std::vector<int> homesOf(std::uint32_t triangle) const;
    // The per-frame feature buffer around the user (featureBufferAround over the package's TB): the geodesic radius
    // plus `margin` metres. `out` keeps its storage between frames.
    void featureWindow(glm::dvec2 virtualPosition, double margin, FeatureBuffer& out) const;

private:
    Package package_;
    std::unique_ptr<BezierMap> map_;
    std::vector<std::vector<std::uint32_t>> trianglesOfQuad_;  // of the triangles with one home
    std::vector<std::uint32_t> choiceOfTriangle_;             // per triangle: its group in homeChoices, or none
    FogBand fogBand_;
    std::unique_ptr<RigidView> rigidView_;
};

// The GLSL of the vertex program's refinement (shaders/redirect_map.glsl): uniforms, the TB lookup and
// foldvrRefine(). An engine inserts it into its vertex shader after the #version line.
const char* redirectionGlsl();

}  // namespace foldvr
