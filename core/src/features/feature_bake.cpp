#include "foldvr/core/features/feature_bake.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include <glm/mat4x4.hpp>

#include "foldvr/core/features/feature_terms.h"
#include "foldvr/core/features/geometric_detail.h"
#include "foldvr/core/features/viewpoints.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

constexpr double kNearPlane = 0.05;   // metres: closer surfaces than this are inside the visitor's head
constexpr double kFarPlane = 1000.0;  // metres: beyond any indoor scene

// 3x3 maximum: edges, lines and corners are one pixel wide while a texel covers one to a few pixels at typical
// distances, so a texel samples the strongest value around its centre pixel rather than missing a thin line.
ImageFloat dilate3x3(const ImageFloat& in) {
    ImageFloat out(in.width, in.height);
    const cv::Mat src(in.height, in.width, CV_32F, const_cast<float*>(in.pixels.data()));
    cv::Mat dst(out.height, out.width, CV_32F, out.pixels.data());
    cv::dilate(src, dst, cv::Mat::ones(3, 3, CV_8U));
    return out;
}

// Splits [0, count) over the machine's cores.
// `grain`: the fewest items worth a thread of their own.
template <class Body> void parallelFor(size_t count, size_t grain, Body&& body) {
    const size_t workers = std::max<size_t>(1, std::min<size_t>(std::thread::hardware_concurrency(), count / grain));
    std::vector<std::thread> threads;
    for (size_t w = 0; w < workers; ++w)
        threads.emplace_back([&, w] {
            for (size_t i = count * w / workers, end = count * (w + 1) / workers; i < end; ++i) body(i);
        });
    for (std::thread& t : threads) t.join();
}

// The cube face a direction falls into, in cubeMapFaces' order (+X, -X, +Y, -Y, +Z, -Z).
int cubeFaceOf(const glm::vec3& d) {
    const glm::vec3 a = glm::abs(d);
    if (a.x >= a.y && a.x >= a.z) return d.x >= 0 ? 0 : 1;
    if (a.y >= a.z) return d.y >= 0 ? 2 : 3;
    return d.z >= 0 ? 4 : 5;
}

// The structure factor of each combination c = E + 2 L + 4 C of the binary layers (feature_terms.h).
std::array<float, 8> structureFactors(const BakeParameters& p) {
    std::array<float, 8> out{};
    for (int c = 0; c < 8; ++c) out[size_t(c)] = structureFactor(p, c & 1, (c >> 1) & 1, (c >> 2) & 1);
    return out;
}

}  // namespace

// Per pixel of one face: the salience S, the combination of the binary layers E, L, C (feature_terms.h) and depth.
struct FeatureBaker::FaceResult {
    int size = 0;
    glm::mat4 viewProjection{1.0f};
    std::vector<float> salience, depth;
    std::vector<std::uint8_t> combination;
};

FeatureBaker::FeatureBaker(const Scene& scene, const NavMesh& navmesh, const BakeParameters& parameters, Context& context,
                           FeatureTerms* resumeFrom)
    : scene_(scene), parameters_(parameters), context_(context) {
    auto start = Clock::now();
    AtlasOptions atlasOptions;
    atlasOptions.texelsPerMetre = parameters.atlasTexelsPerMetre;
    atlas_ = buildAtlas(scene, atlasOptions, context);
    timings_.atlas = secondsSince(start);

    start = Clock::now();
    GeometricDetailOptions detailOptions;
    detailOptions.percentile = parameters.detailPercentile;
    const GeometricDetail detail = computeGeometricDetail(scene, detailOptions);
    for (size_t t = 0; t < atlas_.texelTriangle.size(); ++t) {
        const int triangle = atlas_.texelTriangle[t];
        if (triangle < 0) continue;
        const glm::vec2 b = atlas_.texelBarycentric[t];
        const std::uint32_t* corner = &scene.indices[size_t(triangle) * 3];
        texels_.push_back(t);
        texelPosition_.push_back(atlas_.texelPosition(scene, t));
        texelDetail_.push_back((1.0f - b.x - b.y) * detail.perVertex[corner[0]] + b.x * detail.perVertex[corner[1]] +
                               b.y * detail.perVertex[corner[2]]);
    }
    timings_.detail = secondsSince(start);
    viewpoints_ = sampleViewpoints(navmesh, parameters.viewpointSpacing, parameters.eyeHeight);
    // Resume from earlier terms when they hold only viewpoints that are still here: the maximum over the views they
    // hold is part of the maximum over all, so only the others are baked (feature_terms.h).
    std::vector<char> baked(viewpoints_.size(), 0);
    bool resume = resumeFrom && resumeFrom->matchesAtlas(atlas_) && resumeFrom->seen.size() == texels_.size();
    if (resume) {
        for (const glm::dvec3& v : resumeFrom->viewpoints) {
            const auto at = std::find(viewpoints_.begin(), viewpoints_.end(), v);
            if (at == viewpoints_.end()) {
                resume = false;  // a viewpoint was taken away: its maximum cannot be undone
                break;
            }
            baked[size_t(at - viewpoints_.begin())] = 1;
        }
    }
    if (resume) {
        terms_ = std::move(*resumeFrom);
    } else {
        terms_ = FeatureTerms::forAtlas(atlas_, texels_.size());
        std::fill(baked.begin(), baked.end(), 0);
    }
    resumed_ = resume;
    for (size_t v = 0; v < viewpoints_.size(); ++v)
        if (!baked[v]) toBake_.push_back(v);
    context.info("bake: " + std::to_string(toBake_.size()) + " of " + std::to_string(viewpoints_.size()) + " viewpoints, " +
                 std::to_string(texels_.size()) + " texels, " + std::to_string(scene.triangleCount()) + " triangles");
}

FeatureBaker::~FeatureBaker() {
    try {
        waitForPending();
    } catch (...) {
        // Destroyed while unwinding (cancelled or failed): the background job's error is not the one to report.
    }
}

FeatureBaker::FaceResult FeatureBaker::processFace(const RenderedView& view, const ViewTransform& transform, ViewLayers* keepLayers,
                                                   BakeTimings& timings) const {
    auto start = Clock::now();
    ViewLayers layers;
    layers.salience = ittiKochSalience(view.colour);
    timings.salience += secondsSince(start);
    start = Clock::now();
    layers.edges = detectEdges(view.colour, view.depth, parameters_);
    layers.segments = detectLineSegments(layers.edges, parameters_);
    layers.lines = drawSegments(layers.segments, view.colour.width, view.colour.height);
    layers.corners = detectRightAngleCorners(layers.segments, view.depth, transform.projection, parameters_);
    const ImageFloat e = dilate3x3(layers.edges), l = dilate3x3(layers.lines), c = dilate3x3(layers.corners);
    FaceResult r;
    r.size = view.colour.width;
    r.viewProjection = glm::mat4(transform.projection * transform.view);
    const size_t n = view.depth.pixels.size();
    r.salience = layers.salience.pixels;
    r.combination.resize(n);
    for (size_t i = 0; i < n; ++i) r.combination[i] = std::uint8_t(featureCombination(e.pixels[i], l.pixels[i], c.pixels[i]));
    r.depth = view.depth.pixels;
    timings.edgesLinesCorners += secondsSince(start);
    if (keepLayers) *keepLayers = std::move(layers);
    return r;
}

void FeatureBaker::accumulate(size_t viewpoint, const std::array<FaceResult, 6>& faces, std::array<FaceInspection, 6>* inspection) {
    const auto start = Clock::now();
    const glm::vec3 eye(viewpoints_[viewpoint]);
    const float epsilon = float(parameters_.occlusionEpsilon), w6 = float(parameters_.detailWeight);
    const std::array<float, 8> structure = structureFactors(parameters_);
    auto visit = [&](size_t i, auto&& onVisible) {
        const glm::vec3 p = texelPosition_[i];
        const int face = cubeFaceOf(p - eye);
        const FaceResult& r = faces[face];
        const glm::vec4 clip = r.viewProjection * glm::vec4(p, 1.0f);
        if (clip.w <= float(kNearPlane)) return;
        const float nx = clip.x / clip.w, ny = clip.y / clip.w;
        const int px = int((nx * 0.5f + 0.5f) * float(r.size)), py = int((0.5f - ny * 0.5f) * float(r.size));
        if (px < 0 || py < 0 || px >= r.size || py >= r.size) return;
        const size_t pixel = size_t(py) * size_t(r.size) + size_t(px);
        const float zb = r.depth[pixel];
        // For a perspective projection clip.w is the linear depth -z_view.
        if (zb <= 0.0f || std::abs(clip.w - zb) > epsilon * zb) return;  // occluded (or nothing drawn there)
        onVisible(face, r, pixel);
    };
    if (inspection) {
        for (size_t i = 0; i < texels_.size(); ++i)
            visit(i, [&](int face, const FaceResult& r, size_t pixel) {
                const float fv = viewFeature(salienceFactor(parameters_, r.salience[pixel]), structure[r.combination[pixel]], w6, texelDetail_[i]);
                (*inspection)[face].detail.pixels[pixel] = std::max((*inspection)[face].detail.pixels[pixel], texelDetail_[i]);
                (*inspection)[face].combined.pixels[pixel] = std::max((*inspection)[face].combined.pixels[pixel], fv);
            });
        return;
    }
    // Each texel is written by one thread only: no synchronisation needed.
    parallelFor(texels_.size(), /*grain=*/4096, [&](size_t i) {
        visit(i, [&](int, const FaceResult& r, size_t pixel) { terms_.add(i, r.combination[pixel], r.salience[pixel]); });
    });
    timings_.projection += secondsSince(start);
}

void FeatureBaker::step(ViewSource& source) {
    FOLDVR_CHECK(!finished(), "every viewpoint is baked already");
    const size_t viewpoint = toBake_[done_];
    const auto transforms = cubeMapFaces(viewpoints_[viewpoint], kNearPlane, kFarPlane);
    // Rendering stays on the calling (GL) thread. llvmpipe shades vertices on that thread, so a vertex-bound scene
    // leaves the other cores idle: the image stages of this viewpoint run in the background while the caller
    // renders the next one. One viewpoint is in flight at a time, so f is only ever written by one job.
    auto views = std::make_shared<std::array<RenderedView, 6>>();
    for (int f = 0; f < 6; ++f) {
        auto start = Clock::now();
        (*views)[f] = source.render(transforms[f], parameters_.viewResolution, parameters_.viewResolution);
        timings_.render += secondsSince(start);
    }
    waitForPending();
    pending_ = std::async(std::launch::async, [this, views, transforms, viewpoint] {
        std::array<FaceResult, 6> faces;
        std::array<BakeTimings, 6> faceTimings{};
        parallelFor(6, /*grain=*/1, [&](size_t f) { faces[f] = processFace((*views)[f], transforms[f], nullptr, faceTimings[f]); });
        for (const BakeTimings& t : faceTimings) {
            timings_.salience += t.salience;
            timings_.edgesLinesCorners += t.edgesLinesCorners;
        }
        accumulate(viewpoint, faces, nullptr);
        terms_.viewpoints.push_back(viewpoints_[viewpoint]);
    });
    ++done_;
}

void FeatureBaker::waitForPending() {
    if (pending_.valid()) pending_.get();  // rethrows what the background job threw
}

std::array<FaceInspection, 6> FeatureBaker::inspect(size_t index, ViewSource& source) {
    FOLDVR_CHECK(index < viewpoints_.size(), "viewpoint index out of range");
    waitForPending();
    const auto transforms = cubeMapFaces(viewpoints_[index], kNearPlane, kFarPlane);
    std::array<FaceResult, 6> faces;
    std::array<FaceInspection, 6> out;
    for (int f = 0; f < 6; ++f) {
        out[f].transform = transforms[f];
        out[f].view = source.render(transforms[f], parameters_.viewResolution, parameters_.viewResolution);
        BakeTimings ignored;
        faces[f] = processFace(out[f].view, transforms[f], &out[f].layers, ignored);
        out[f].detail = ImageFloat(parameters_.viewResolution, parameters_.viewResolution);
        out[f].combined = ImageFloat(parameters_.viewResolution, parameters_.viewResolution);
    }
    accumulate(index, faces, &out);
    return out;
}

FeatureMap FeatureBaker::finish() {
    FOLDVR_CHECK(finished(), "finish() before every viewpoint was baked");
    waitForPending();
    const auto start = Clock::now();
    FeatureMap map = combine(terms_, parameters_);
    timings_.blur = secondsSince(start);
    return map;
}

FeatureMap FeatureBaker::combine(const FeatureTerms& terms, const BakeParameters& parameters) const {
    FOLDVR_CHECK(terms.matchesAtlas(atlas_) && terms.seen.size() == texels_.size(), "feature terms of another atlas");
    const std::vector<float> f = combineFeatureTerms(terms, texelDetail_, parameters);
    FeatureMap map;
    map.f.assign(atlas_.texelTriangle.size(), 0.0f);
    for (size_t i = 0; i < texels_.size(); ++i) map.f[texels_[i]] = f[i];
    blurWithinCharts(atlas_, map.f, parameters.blurSigma);
    map.g = detailLayer();
    return map;
}

std::vector<float> FeatureBaker::detailLayer() const {
    std::vector<float> g(atlas_.texelTriangle.size(), 0.0f);
    for (size_t i = 0; i < texels_.size(); ++i) g[texels_[i]] = texelDetail_[i];
    return g;
}

ImageFloat combineViewLayers(const ViewLayers& layers, const ImageFloat& detail, const BakeParameters& p) {
    ImageFloat out(layers.salience.width, layers.salience.height);
    for (size_t i = 0; i < out.pixels.size(); ++i)
        out.pixels[i] = viewFeature(salienceFactor(p, layers.salience.pixels[i]),
                                    structureFactor(p, layers.edges.pixels[i], layers.lines.pixels[i], layers.corners.pixels[i]),
                                    float(p.detailWeight), detail.pixels[i]);
    return out;
}

FeatureMap bakeFeatureMap(const Scene& scene, const NavMesh& navmesh, const BakeParameters& parameters,
                          ViewSource& source, Context& context, BakeTimings* timings) {
    FeatureBaker baker(scene, navmesh, parameters, context);
    while (!baker.finished()) {
        context.throwIfCancelled();
        baker.step(source);
        context.progress("bake", baker.viewpointsDone(), baker.viewpointsToBake());
    }
    FeatureMap map = baker.finish();
    if (timings) *timings = baker.timings();
    return map;
}

}  // namespace foldvr
