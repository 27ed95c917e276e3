#pragma once
// Viewpoints V of Step 1: a regular grid over the navigation mesh at eye height (docs/pipeline.md "Step 1").
#include <vector>

#include <glm/vec3.hpp>

namespace foldvr {

class NavMesh;

// Grid points (lo + spacing * (i + 1/2, j + 1/2)) of the mesh's top-view bounds that lie on a quad, lifted to
// floorHeight + eyeHeight; in row-major order (z, then x), so the result is deterministic. Every quad whose area
// holds no grid point (a mesh narrower than the spacing) gets one viewpoint at its centre, so no part of M goes
// unseen. Spacing in metres (> 0).
std::vector<glm::dvec3> sampleViewpoints(const NavMesh& navmesh, double spacing, double eyeHeight);

}  // namespace foldvr
