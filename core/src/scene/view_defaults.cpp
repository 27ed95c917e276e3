#include "foldvr/core/scene/view_defaults.h"

#include <algorithm>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/scene/scene.h"

namespace foldvr {

PerspectiveCamera defaultCamera(const NavMesh& navmesh, const Project& project) {
    PerspectiveCamera camera;
    const glm::dvec2 c = navmesh.faceCount() ? navmesh.faceCentroid(0) : glm::dvec2(0.0);
    camera.eye = glm::dvec3(c.x, navmesh.floorHeight() + project.bake.eyeHeight, c.y);
    camera.fovYDegrees = project.render.fieldOfViewDegrees;
    return camera;
}

TopViewCamera defaultTopView(const NavMesh& navmesh, const Bounds3& sceneBounds, double aspect) {
    glm::dvec2 lo, hi;
    navmesh.bounds(lo, hi);
    const double margin = 1.0;  // metres, so that walls at the edge of the walkable area show
    glm::dvec2 size = hi - lo + 2.0 * margin;
    // Grow one side so the rectangle has the image's aspect ratio (square pixels).
    if (size.x / size.y < aspect) size.x = size.y * aspect;
    else size.y = size.x / aspect;
    TopViewCamera top;
    top.centre = (lo + hi) * 0.5;
    top.size = size;
    top.lowY = sceneBounds.empty ? navmesh.floorHeight() - 100.0 : double(sceneBounds.lo.y) - 1.0;
    // Indoor scenes have ceilings: cut everything higher than kTopViewCut above the floor away, as a floor plan does.
    constexpr double kTopViewCut = 2.0;  // metres
    top.highY = navmesh.floorHeight() + kTopViewCut;
    return top;
}

}  // namespace foldvr
