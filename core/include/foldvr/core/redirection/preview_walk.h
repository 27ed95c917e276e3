#pragma once
// The editor's preview walk (docs/editor.md "Preview"): a user walking the physical space with the keys. The physical
// pose moves; the virtual pose follows through M' (Tracker) with the heading pulled back through the map's local
// linear part, as the runtime's tracker gives an engine. A step that would leave M' is refused, so the user stays
// on the folded mesh (and so inside P, which holds M').
#include <glm/vec2.hpp>

#include "foldvr/runtime/tracker.h"

namespace foldvr {

class BezierMap;
class QuadMesh;

struct PreviewPose {
    glm::dvec2 physical{0.0};
    double physicalYawDegrees = 0.0;
    glm::dvec2 virtualPosition{0.0};
    double virtualYawDegrees = 0.0;
    int quad = -1;  // of M, under the virtual position
    WalkingDirection walking;  // the physical steps so far
};

class PreviewWalk {
public:
    // Starts at the centre of `startQuad`, facing the middle of M' (the centroid of its vertices).
    PreviewWalk(const QuadMesh& mesh, const BezierMap& map, int startQuad = 0);

    const PreviewPose& pose() const { return pose_; }
    // Moves `forward` and `right` metres along the physical heading and turns by `turnDegrees` (counter-clockwise
    // seen from above). Returns false, and keeps the position (the turn is kept), when the step leaves M'.
    bool step(double forward, double right, double turnDegrees);
    // Puts the user at a physical pose; false (pose unchanged) when it is off M'.
    bool place(glm::dvec2 physical, double physicalYawDegrees);
    // The next place() is a jump, not a step: the tracker finds the pose afresh (from the current quad's rings, then
    // all of M) instead of walking to it through M', and the walking direction starts again.
    void forgetSteps();

private:
    const BezierMap& map_;
    Tracker tracker_;
    PreviewPose pose_;
    bool placed_ = false;  // false until the first place() (and after forgetSteps): no step to count
};

}  // namespace foldvr
