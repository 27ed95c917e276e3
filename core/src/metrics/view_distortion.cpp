#include "foldvr/core/metrics/view_distortion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <array>

#include <glm/matrix.hpp>

#include "foldvr/core/fold/sensitivity.h"
#include "foldvr/core/metrics/distortion_metrics.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/redirection/redirection.h"
#include "foldvr/core/redirection/walkthrough.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/camera.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

// Pixel position of a world point, false when it is not in front of the near plane.
bool project(const glm::dmat4& viewProjection, const glm::dvec3& p, int width, int height, double nearPlane, glm::dvec2& pixel) {
    const glm::dvec4 clip = viewProjection * glm::dvec4(p, 1.0);
    if (clip.w <= nearPlane) return false;
    pixel = {(clip.x / clip.w + 1.0) * 0.5 * width, (1.0 - clip.y / clip.w) * 0.5 * height};
    return true;
}

double area2d(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    return 0.5 * std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

}  // namespace

double sorkineDistortion2d(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 a2, glm::dvec2 b2, glm::dvec2 c2) {
    auto lift = [](glm::dvec2 p) { return glm::dvec3(p.x, p.y, 0.0); };
    return sorkineDistortion(lift(a), lift(b), lift(c), lift(a2), lift(b2), lift(c2));
}

double stretchDistortion2d(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 a2, glm::dvec2 b2, glm::dvec2 c2) {
    auto lift = [](glm::dvec2 p) { return glm::dvec3(p.x, p.y, 0.0); };
    return stretchDistortion(lift(a), lift(b), lift(c), lift(a2), lift(b2), lift(c2));
}

struct ViewDistortionMeter::Impl {
    const Scene& scene;
    const Atlas& atlas;
    const NavMesh& navmesh;
    const RedirectedScene& redirected;
    RenderParameters parameters;
    double eyeY;
    ViewDistortionOptions options;
    SceneRayCaster caster;
    const std::vector<float>& anyLayer;  // castCubeFace samples a layer; only its depth is used here

    Impl(const Scene& s, const Atlas& a, const std::vector<float>& l, const NavMesh& m, const RedirectedScene& r,
         const RenderParameters& p, double y, const ViewDistortionOptions& o)
        : scene(s), atlas(a), navmesh(m), redirected(r), parameters(p), eyeY(y), options(o), caster(s), anyLayer(l) {
        FOLDVR_CHECK(l.size() == a.texelTriangle.size(), "one layer value per atlas texel");
        if (o.width < 8 || o.width > 8192 || o.height < 8 || o.height > 8192 || o.visibilityResolution < 8 ||
            o.visibilityResolution > 2048 || !(o.minProjectedArea >= 0.0) || !(o.depthTolerance >= 0.0))
            throw InputError("view distortion options", "frame size, visibility resolution, minimum area or tolerance out of range");
    }

    // Stretch of every scored triangle copy, appended frame after frame; the one-region ones also apart.
    struct StretchSamples {
        std::vector<double> refined, global, refinedOneRegion, globalOneRegion;
    };
    // delta_v of one frame; appends its triangles' stretches to `samples`.
    FrameViewDistortion score(const WalkFrame& frame, StretchSamples& samples) const;

    PerspectiveCamera camera(glm::dvec2 position, double yaw) const {
        PerspectiveCamera c;
        c.eye = {position.x, eyeY, position.y};
        c.yawDegrees = yaw;
        c.fovYDegrees = parameters.fieldOfViewDegrees;
        return c;
    }

    // Per face copy (3 vertices of RedirectedScene): 1 when its centroid lies inside the virtual camera's view and
    // is not hidden (its depth along the cube face's axis within depthTolerance of the ray cast's).
    std::vector<char> visibleMask(const WalkFrame& frame) const {
        const PerspectiveCamera virtualCamera = camera(frame.virtualPosition, frame.virtualYawDegrees);
        const ViewTransform vt = virtualCamera.transform(double(options.width) / options.height);
        const glm::dmat4 vp = vt.projection * vt.view;
        const auto faces = cubeMapFaces(virtualCamera.eye, virtualCamera.nearPlane, virtualCamera.farPlane);
        const int r = options.visibilityResolution;
        std::array<ImageFloat, 6> depth;
        std::array<glm::dmat4, 6> faceVp;
        ImageFloat value;
        for (int face = 0; face < 6; ++face) {
            caster.castCubeFace(virtualCamera.eye, face, r, atlas, anyLayer, value, depth[size_t(face)], virtualCamera.nearPlane,
                                virtualCamera.farPlane);
            faceVp[size_t(face)] = faces[size_t(face)].projection * faces[size_t(face)].view;
        }
        std::vector<char> seen(redirected.vertices.size() / 3, 0);
        for (size_t c = 0; c < seen.size(); ++c) {
            const glm::dvec3 centroid = (glm::dvec3(redirected.vertices[3 * c].position) + glm::dvec3(redirected.vertices[3 * c + 1].position) +
                                         glm::dvec3(redirected.vertices[3 * c + 2].position)) / 3.0;
            const glm::dvec4 clip = vp * glm::dvec4(centroid, 1.0);
            if (clip.w <= virtualCamera.nearPlane || std::abs(clip.x) > clip.w || std::abs(clip.y) > clip.w) continue;
            // The cube face that sees it: the major axis of its direction (order +X, -X, +Y, -Y, +Z, -Z).
            const glm::dvec3 d = centroid - virtualCamera.eye;
            const glm::dvec3 ad = glm::abs(d);
            const int axis = ad.x >= ad.y && ad.x >= ad.z ? 0 : (ad.y >= ad.z ? 1 : 2);
            const int face = 2 * axis + (d[axis] < 0.0 ? 1 : 0);
            const glm::dvec4 fc = faceVp[size_t(face)] * glm::dvec4(centroid, 1.0);
            const int x = std::clamp(int((fc.x / fc.w + 1.0) * 0.5 * r), 0, r - 1);
            const int y = std::clamp(int((1.0 - fc.y / fc.w) * 0.5 * r), 0, r - 1);
            const double hit = depth[size_t(face)].at(x, y), own = ad[axis];
            if (hit > 0.0 && own <= hit * (1.0 + options.depthTolerance) + options.depthTolerance) seen[c] = 1;
        }
        return seen;
    }
};

ViewDistortionMeter::ViewDistortionMeter(const Scene& scene, const Atlas& atlas, const std::vector<float>& atlasLayer,
                                         const NavMesh& navmesh, const RedirectedScene& redirected,
                                         const RenderParameters& parameters, double eyeY, const ViewDistortionOptions& options)
    : impl_(std::make_unique<Impl>(scene, atlas, atlasLayer, navmesh, redirected, parameters, eyeY, options)) {}

ViewDistortionMeter::~ViewDistortionMeter() = default;

std::vector<int> ViewDistortionMeter::visibleCopies(const WalkFrame& frame) const {
    const std::vector<char> mask = impl_->visibleMask(frame);
    std::vector<int> out;
    for (size_t i = 0; i < mask.size(); ++i)
        if (mask[i]) out.push_back(int(i));
    return out;
}

FrameViewDistortion ViewDistortionMeter::Impl::score(const WalkFrame& frame, StretchSamples& samples) const {
    const Impl& m = *this;
    const std::vector<char> visible = m.visibleMask(frame);
    std::vector<char> drawn(m.navmesh.faceCount(), 0);
    for (const int q : quadsWithinGeodesicRadius(m.navmesh.quadMesh(), std::max(frame.quad, 0), frame.virtualPosition, m.parameters.geodesicRadius))
        drawn[size_t(q)] = 1;
    const double aspect = double(m.options.width) / m.options.height;
    const PerspectiveCamera vc = m.camera(frame.virtualPosition, frame.virtualYawDegrees);
    const PerspectiveCamera pc = m.camera(frame.physicalPosition, frame.physicalYawDegrees);
    const ViewTransform vt = vc.transform(aspect), pt = pc.transform(aspect);
    const glm::dmat4 vvp = vt.projection * vt.view, pvp = pt.projection * pt.view;
    RenderParameters refined = m.parameters, global = m.parameters;
    refined.refinement = true;
    global.refinement = false;
    const int w = m.options.width, h = m.options.height;
    FrameViewDistortion out;
    std::vector<double> refinedScores, globalScores;
    const size_t stretchStart = samples.refined.size(), oneRegionStart = samples.refinedOneRegion.size();
    const FeatureBuffer& tb = m.redirected.featureBuffer;
    // Whether the refinement moves the three vertices of a copy by one map: the same p_max and a density > 0 at
    // each (redirectVertex reads both from the vertex's texel), all on the buffer.
    const auto oneRegion = [&](std::uint32_t first) {
        glm::vec2 pMax[3];
        for (int k = 0; k < 3; ++k) {
            const glm::vec3& p = m.redirected.vertices[first + std::uint32_t(k)].position;
            if (!tb.covers({p.x, p.z})) return false;
            const size_t t = tb.texelAt({p.x, p.z});
            if (!(tb.density[t] > 0.0f)) return false;
            pMax[k] = tb.localMax[t];
        }
        return pMax[0] == pMax[1] && pMax[1] == pMax[2];
    };
    for (const RedirectedBatch& batch : m.redirected.batches) {
        if (!drawn[size_t(batch.homeQuad)]) continue;
        for (std::uint32_t v = batch.firstVertex; v < batch.firstVertex + batch.vertexCount; v += 3) {
            if (!visible[v / 3]) continue;
            glm::dvec2 conventional[3], withRefinement[3], withoutRefinement[3];
            bool ok = true;
            for (int k = 0; k < 3 && ok; ++k) {
                const RedirectedVertex& rv = m.redirected.vertices[v + std::uint32_t(k)];
                ok = project(vvp, glm::dvec3(rv.position), w, h, vc.nearPlane, conventional[k]) &&
                     project(pvp, glm::dvec3(redirectVertex(rv, m.redirected.featureBuffer, refined)), w, h, pc.nearPlane, withRefinement[k]) &&
                     project(pvp, glm::dvec3(redirectVertex(rv, m.redirected.featureBuffer, global)), w, h, pc.nearPlane, withoutRefinement[k]);
            }
            if (!ok || area2d(conventional[0], conventional[1], conventional[2]) < m.options.minProjectedArea) continue;
            // One singular value decomposition per map gives both measures (Sorkine's and the stretch).
            const auto lift = [](glm::dvec2 p) { return glm::dvec3(p.x, p.y, 0.0); };
            const auto singular = [&](const glm::dvec2 (&image)[3], SingularValues& out) {
                return affineSingularValues(lift(conventional[0]), lift(conventional[1]), lift(conventional[2]), lift(image[0]),
                                            lift(image[1]), lift(image[2]), out);
            };
            SingularValues refinedMap, globalMap;
            if (!singular(withRefinement, refinedMap) || !singular(withoutRefinement, globalMap)) continue;  // degenerate
            const double r = std::max(refinedMap.largest, 1.0 / refinedMap.smallest);
            const double g = std::max(globalMap.largest, 1.0 / globalMap.smallest);
            out.refined += r;
            out.global += g;
            refinedScores.push_back(r);
            globalScores.push_back(g);
            samples.refined.push_back(refinedMap.largest / refinedMap.smallest);
            samples.global.push_back(globalMap.largest / globalMap.smallest);
            if (oneRegion(v)) {  // false everywhere without a feature buffer (covers() is false)
                samples.refinedOneRegion.push_back(samples.refined.back());
                samples.globalOneRegion.push_back(samples.global.back());
            }
            ++out.triangles;
        }
    }
    if (out.triangles) {
        out.refined /= double(out.triangles), out.global /= double(out.triangles);
        out.refinedMedian = median(refinedScores);
        out.globalMedian = median(globalScores);
        const auto since = [](const std::vector<double>& v, size_t first) {
            return median(std::vector<double>(v.begin() + std::ptrdiff_t(first), v.end()));
        };
        out.refinedStretchMedian = since(samples.refined, stretchStart);
        out.globalStretchMedian = since(samples.global, stretchStart);
        out.refinedStretchMedianOneRegion = since(samples.refinedOneRegion, oneRegionStart);
        out.globalStretchMedianOneRegion = since(samples.globalOneRegion, oneRegionStart);
        out.oneRegionTriangles = samples.refinedOneRegion.size() - oneRegionStart;
    }
    return out;
}

FrameViewDistortion ViewDistortionMeter::measure(const WalkFrame& frame) const {
    Impl::StretchSamples samples;
    return impl_->score(frame, samples);
}

ViewDistortionSummary ViewDistortionMeter::measure(const std::vector<WalkFrame>& frames) const {
    ViewDistortionSummary s;
    Impl::StretchSamples pooled;
    for (const WalkFrame& f : frames) {
        s.perFrame.push_back(impl_->score(f, pooled));
        const FrameViewDistortion& d = s.perFrame.back();
        if (!d.triangles) continue;
        ++s.frames;
        s.refinedAverage += d.refined;
        s.globalAverage += d.global;
        s.refinedMedian += d.refinedMedian;
        s.globalMedian += d.globalMedian;
        s.refinedMaximum = std::max(s.refinedMaximum, d.refined);
        s.globalMaximum = std::max(s.globalMaximum, d.global);
    }
    if (s.frames) {
        s.refinedAverage /= double(s.frames), s.globalAverage /= double(s.frames);
        s.refinedMedian /= double(s.frames), s.globalMedian /= double(s.frames);
    }
    // Pooled over every scored (frame, triangle): a frame that sees a handful of triangles up close would otherwise
    // weigh as much as one that sees thousands.
    s.refinedStretchMedian = median(pooled.refined);
    s.globalStretchMedian = median(pooled.global);
    s.refinedStretchMedianOneRegion = median(pooled.refinedOneRegion);
    s.globalStretchMedianOneRegion = median(pooled.globalOneRegion);
    if (!pooled.refined.empty()) s.oneRegionFraction = double(pooled.refinedOneRegion.size()) / double(pooled.refined.size());
    return s;
}

}  // namespace foldvr
