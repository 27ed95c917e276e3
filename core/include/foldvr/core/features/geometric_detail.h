#pragma once
// Geometric detail g (docs/pipeline.md "Step 1", Eq. 1): per vertex, the mean over its one-ring neighbours v_i of
// arccos(n_i . n) / |x_i - x|, with area-weighted vertex normals, on the mesh welded by position (so that split
// normals at UV seams or per-face vertices do not hide creases). Normalised to [0, 1] by a percentile.
#include <vector>

#include "foldvr/core/scene/scene.h"

namespace foldvr {

struct GeometricDetailOptions {
    double weldTolerance = 1e-4;     // metres; vertices closer than this are one position
    double percentile = 95.0;        // g is divided by this percentile of the raw values, then clamped to [0, 1]
    double minEdgeLength = 1e-3;     // metres; shorter one-ring edges count as this long (bounds g on slivers)
};

struct GeometricDetail {
    std::vector<float> perVertex;  // normalised g for every Scene::vertices entry, in [0, 1]
    double normaliser = 0.0;       // the raw value that maps to 1 (radians per metre); 0 when the scene is flat
    size_t weldedVertices = 0;
    size_t facesOutsideManifold = 0;  // faces OpenMesh refused (non-manifold, duplicated); they take g by position
};

GeometricDetail computeGeometricDetail(const Scene& scene, const GeometricDetailOptions& options = {});

}  // namespace foldvr
