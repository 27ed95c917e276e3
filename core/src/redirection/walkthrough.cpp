#include "foldvr/core/redirection/walkthrough.h"

#include <algorithm>
#include <cmath>
#include <queue>

#include <glm/geometric.hpp>
#include <glm/mat2x2.hpp>
#include <glm/trigonometric.hpp>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

glm::dvec2 sharedEdgeMidpoint(const NavMesh& m, int a, int b) {
    const auto va = m.faceVertices(a), vb = m.faceVertices(b);
    std::vector<int> shared;
    for (int x : va)
        if (std::find(vb.begin(), vb.end(), x) != vb.end()) shared.push_back(x);
    FOLDVR_CHECK(shared.size() >= 2, "consecutive quads of a covering path share an edge");
    return 0.5 * (m.vertex(shared[0]) + m.vertex(shared[1]));
}

}  // namespace


std::vector<glm::dvec2> coveringPath(const NavMesh& navmesh) {
    std::vector<glm::dvec2> points;
    if (navmesh.faceCount() == 0) return points;
    std::vector<char> visited(navmesh.faceCount(), 0);
    // Iterative depth-first search; the tour returns through each tree edge, so consecutive quads are adjacent.
    struct Frame {
        int face;
        size_t next;
    };
    std::vector<Frame> stack{{0, 0}};
    visited[0] = 1;
    points.push_back(navmesh.faceCentroid(0));
    while (!stack.empty()) {
        Frame& top = stack.back();
        const std::vector<int> neighbours = navmesh.faceNeighbours(top.face);
        if (top.next < neighbours.size()) {
            const int n = neighbours[top.next++];
            if (visited[n]) continue;
            visited[n] = 1;
            points.push_back(sharedEdgeMidpoint(navmesh, top.face, n));
            points.push_back(navmesh.faceCentroid(n));
            stack.push_back({n, 0});
        } else {
            const int done = top.face;
            stack.pop_back();
            if (!stack.empty()) {
                points.push_back(sharedEdgeMidpoint(navmesh, done, stack.back().face));
                points.push_back(navmesh.faceCentroid(stack.back().face));
            }
        }
    }
    return points;
}

std::vector<WalkFrame> walkPath(const NavMesh& navmesh, const BezierMap& map, const std::vector<glm::dvec2>& path,
                                double speed, double frameRate) {
    FOLDVR_CHECK(speed > 0 && frameRate > 0, "walking speed and frame rate must be positive");
    std::vector<WalkFrame> frames;
    if (path.size() < 2) return frames;
    const double step = speed / frameRate;  // metres per frame
    size_t segment = 0;
    double along = 0.0;  // metres into the current segment
    glm::dvec2 lastHeading = path[1] - path[0];
    glm::dvec2 lastPhysicalHeading{0.0};
    glm::dvec2 previousPhysical = map.map(path[0]), previousVirtual = path[0];
    WalkingDirection walking;
    for (size_t frame = 0;; ++frame) {
        bool turned = false;  // a corner of the path was passed since the last frame
        while (segment + 1 < path.size() && along > glm::length(path[segment + 1] - path[segment])) {
            along -= glm::length(path[segment + 1] - path[segment]);
            ++segment;
            turned = true;
        }
        if (segment + 1 >= path.size()) break;
        const glm::dvec2 a = path[segment], b = path[segment + 1];
        const double length = glm::length(b - a);
        const glm::dvec2 p = length > 0 ? a + (b - a) * (along / length) : a;
        if (length > 0) lastHeading = b - a;
        WalkFrame f;
        f.time = double(frame) / frameRate;
        f.virtualPosition = p;
        f.virtualYawDegrees = yawOf(lastHeading);
        f.physicalPosition = map.map(p);
        const glm::dvec2 motion = f.physicalPosition - previousPhysical;
        // Across a corner the motion is a chord of the turn (at a dead end it points back along the old way): there,
        // as before the first step, the physical heading is the map's image of the new virtual one.
        if (turned) lastPhysicalHeading = map.jacobian(p) * lastHeading;
        else if (glm::length(motion) > 1e-9) lastPhysicalHeading = motion;
        f.physicalYawDegrees = glm::length(lastPhysicalHeading) > 0 ? yawOf(lastPhysicalHeading) : yawOf(map.jacobian(p) * lastHeading);
        f.quad = navmesh.locate(p);
        walking.moved(p - previousVirtual, motion);
        // Only an empty memory takes the heading (WalkingDirection::faced): the first frame's, not every frame's
        // pull-back of the head's yaw.
        if (walking.confidence() == 0.0) walking.faced(headingOf(virtualYawDegrees(map, p, f.physicalYawDegrees)));
        f.walking = walking;
        previousPhysical = f.physicalPosition;
        previousVirtual = p;
        frames.push_back(f);
        along += step;
    }
    return frames;
}

}  // namespace foldvr
