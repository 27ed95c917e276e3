#pragma once
// The folding view (docs/editor.md): the mass-spring solver of Step 2 run, paused, stepped and reset on the current
// navigation mesh while M folds into P; masses coloured by sensitivity level, springs by angle change, with live
// plots of the energy and the average angle change. The solver runs on FoldAnimation's thread, so the UI never
// waits for a step.
#include <cstdint>
#include <functional>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "foldvr/core/fold/fold_animation.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/project.h"
#include "gui/canvas_cache.h"

namespace foldvr::gui {

class FoldingPanel {
public:
    explicit FoldingPanel(std::function<void(const std::string&)> log) : log_(std::move(log)) {}

    // `mesh` is the document's mesh as edited; folding needs it valid. `project` gives P and the parameters.
    void draw(const RawPolygonMesh& mesh, bool meshValid, const Project& project);

private:
    void prepare(const RawPolygonMesh& mesh, const Project& project);  // a fresh animation of the current mesh
    void drawCanvas(const FoldSnapshot& snapshot, const PhysicalSpace& space);

    std::function<void(const std::string&)> log_;
    std::unique_ptr<FoldAnimation> animation_;
    std::uint64_t generation_ = 0;    // counts prepare(): a new animation is a new drawing
    CanvasCache canvas_;              // the masses and springs, drawn again when a step changed them
    std::vector<int> levels_;         // per mass, as used by the animation
    std::uint64_t preparedMesh_ = 0;  // fingerprint of the mesh the animation folds
    std::string levelSource_;         // where the levels came from, shown under the controls
    bool featureGuidance_ = true;
};

}  // namespace foldvr::gui
