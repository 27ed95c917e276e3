#pragma once
// Sensible default views of a project: where a camera starts when the user gives none.
#include "foldvr/core/scene/camera.h"

namespace foldvr {

class NavMesh;
struct Project;
struct Bounds3;

// At the centre of the navigation mesh's first quad, at the bake's eye height, looking along -Z.
PerspectiveCamera defaultCamera(const NavMesh& navmesh, const Project& project);
// An orthographic view from above framing the navigation mesh with a 1 m margin, fitted to `aspect` (width/height),
// seeing the scene from its bottom up to 2 m above the floor (ceilings cut away, like a floor plan).
TopViewCamera defaultTopView(const NavMesh& navmesh, const Bounds3& sceneBounds, double aspect);

}  // namespace foldvr
