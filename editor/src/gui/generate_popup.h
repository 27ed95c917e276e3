#pragma once
// "Generate from floor": the navigation mesh generated from the scene's walkable floor (navmesh_autogen.h) with the
// designer's cell size, head room and slope, or a path network of the floor (generatePathNetwork), replacing the
// mesh as one undoable edit.
#include <functional>
#include <string>

#include "foldvr/core/navmesh/navmesh_autogen.h"
#include "foldvr/core/navmesh/navmesh_edit.h"
#include "foldvr/core/scene/scene.h"

namespace foldvr::gui {

class GeneratePopup {
public:
    explicit GeneratePopup(std::function<void(const std::string&)> log) : log_(std::move(log)) {}
    // A button that opens the popup; Generate runs generateNavMesh and executes replaceMesh on `doc`. Path networks
    // are split for the project's room, of shorter side `roomShorterSide` metres (PathNetworkParameters).
    void draw(const Scene& scene, const std::string& sceneName, double roomShorterSide, NavMeshDocument& doc);

private:
    std::function<void(const std::string&)> log_;
    NavMeshGenerationParameters parameters_;
    PathNetworkParameters pathParameters_;
    bool paths_ = false;
};

}  // namespace foldvr::gui
