#pragma once
// Step 2, the distortion sensitivity S_i of each mass (docs/pipeline.md "Step 2", paper Sect. 3.3): a cube map at the
// mass's eye showing the baked feature intensity f, and S_i = mean over all 6 R^2 cube texels of f x depth (linear
// depth in metres along the face's view axis; texels that see nothing count 0).
//
// Thousands of masses make a GL render per mass slow (a draw + read-back per face), so the cube maps are ray cast
// on the CPU with Embree, on several threads. The rays follow camera.h's cubeMapFaces exactly (pixel centres, row 0
// at the top), so an image cast here matches a GL render of the same face pixel for pixel; f is read from the
// atlas texel that contains the hit's atlas UV (nearest filtering, as LayerRenderer's LayerFilter::Nearest).
// Like LayerRenderer, alpha-masked materials are treated as opaque.
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "foldvr/core/scene/image.h"

namespace foldvr {

struct Atlas;
struct Scene;
class Context;

struct SensitivityOptions {
    int resolution = 64;      // cube face side in texels [8, 1024]; FoldParameters::sensitivityResolution
    double nearPlane = 0.05;  // metres; hits closer than this are clipped, as a GL camera's near plane
    double farPlane = 1000.0; // metres; the GL cube cameras' far plane (camera.h), beyond which nothing counts
};

// The scene's triangles in an Embree BVH, built once and ray cast from any number of threads at once.
class SceneRayCaster {
public:
    // Builds the BVH (copies the triangles: nothing refers to `scene` afterwards). Throws foldvr::Error with
    // Embree's message when Embree fails (no device, out of memory), FOLDVR_CHECK for an index out of range.
    // `packetWidth`: rays traced per Embree call, 1, 4, 8 or 16; 0 = the widest packet this CPU traces natively
    // (16 with AVX-512). Other widths are for tests and benchmarks; all give the same images up to round-off.
    explicit SceneRayCaster(const Scene& scene, int packetWidth = 0);
    ~SceneRayCaster();
    SceneRayCaster(const SceneRayCaster&) = delete;
    SceneRayCaster& operator=(const SceneRayCaster&) = delete;
    int packetWidth() const;

    // Face `face` (0..5, cubeMapFaces' order) of the cube map at `eye`, resolution x resolution, row 0 at the top:
    // `value` = layer (one float per atlas texel) at the hit, `depth` = linear depth in metres; both 0 where the
    // ray hits nothing within [nearPlane, farPlane]. For tests and the editor.
    void castCubeFace(glm::dvec3 eye, int face, int resolution, const Atlas& atlas, const std::vector<float>& layer,
                      ImageFloat& value, ImageFloat& depth, double nearPlane = 0.05, double farPlane = 1000.0) const;

    // Sum over all six faces' texels of layer x depth at `eye` (S_i before dividing by 6 R^2). Thread-safe.
    double cubeSumLayerTimesDepth(glm::dvec3 eye, const Atlas& atlas, const std::vector<float>& layer,
                                  const SensitivityOptions& options) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// S_i for each eye (world position, metres: a mass's top-view (x, z) at floor height + eye height). `f` has one
// float per atlas texel (FeatureMap::f). Runs on all cores; the result does not depend on the thread count.
// Reports progress ("sensitivity", eyes done) and polls `context` for cancellation (throws Cancelled). Throws
// InputError for options outside their limits.
std::vector<double> computeSensitivity(const Scene& scene, const Atlas& atlas, const std::vector<float>& f,
                                       const std::vector<glm::dvec3>& eyes, const SensitivityOptions& options,
                                       Context& context);
// The same with a caster already built (the editor keeps one per scene).
std::vector<double> computeSensitivity(const SceneRayCaster& caster, const Atlas& atlas, const std::vector<float>& f,
                                       const std::vector<glm::dvec3>& eyes, const SensitivityOptions& options,
                                       Context& context);

}  // namespace foldvr
