// The preview walk (preview_walk.h).
#include "foldvr/core/redirection/preview_walk.h"

#include <algorithm>
#include <cmath>

#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/errors.h"
#include "foldvr/runtime/quad_mesh.h"

namespace foldvr {

PreviewWalk::PreviewWalk(const QuadMesh& mesh, const BezierMap& map, int startQuad)
    : map_(map), tracker_(mesh, map, startQuad) {
    FOLDVR_CHECK(startQuad >= 0 && size_t(startQuad) < mesh.quadCount(), "the preview starts on a quad of M");
    const auto& q = mesh.quads()[size_t(startQuad)];
    const auto& v = mesh.vertices();
    const glm::dvec2 centre = quadCentroid({v[size_t(q[0])], v[size_t(q[1])], v[size_t(q[2])], v[size_t(q[3])]});
    const glm::dvec2 physical = map.map(centre);
    // Facing the middle of M' (inside P): a start on the rim of P would otherwise face a wall of the room.
    glm::dvec2 middle(0.0);
    for (const glm::dvec2& vertex : v) middle += map.map(vertex);
    middle /= double(std::max<size_t>(1, v.size()));
    const glm::dvec2 along = middle - physical;
    tracker_.reset(startQuad);
    pose_.quad = startQuad;
    if (!place(physical, std::hypot(along.x, along.y) > 1e-12 ? yawOf(along) : 0.0)) {
        // The centre of a degenerate folded quad: stand there anyway, the virtual pose is the centre's.
        pose_.physical = physical;
        pose_.virtualPosition = centre;
    }
}

bool PreviewWalk::place(glm::dvec2 physical, double physicalYawDegrees) {
    const int before = tracker_.currentQuad();
    const Tracker::Result r = tracker_.update(physical);
    if (!r.onMesh) {
        tracker_.reset(before);
        return false;
    }
    // The walk's own steps (the tracker starts again after a refused step, which is no step of the user's).
    if (placed_) pose_.walking.moved(r.virtualPosition - pose_.virtualPosition, physical - pose_.physical);
    placed_ = true;
    pose_.physical = physical;
    pose_.physicalYawDegrees = std::remainder(physicalYawDegrees, 360.0);
    pose_.virtualPosition = r.virtualPosition;
    pose_.virtualYawDegrees = virtualYawDegrees(map_, r.virtualPosition, pose_.physicalYawDegrees);
    pose_.walking.faced(headingOf(pose_.virtualYawDegrees));
    pose_.quad = r.quad;
    return true;
}

void PreviewWalk::forgetSteps() {
    tracker_.reset(tracker_.currentQuad());
    pose_.walking.reset();
    placed_ = false;
}

bool PreviewWalk::step(double forward, double right, double turnDegrees) {
    const double yaw = pose_.physicalYawDegrees + turnDegrees;
    const glm::dvec2 ahead = headingOf(yaw);
    const glm::dvec2 rightward(-ahead.y, ahead.x);  // ahead turned clockwise seen from above (+Y up)
    if (place(pose_.physical + forward * ahead + right * rightward, yaw)) return true;
    place(pose_.physical, yaw);  // the turn alone
    return false;
}

}  // namespace foldvr
