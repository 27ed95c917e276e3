#include "cli/cmd_evaluate_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>

#include "cli/walkthrough_frames.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/redirection/redirection.h"
#include "foldvr/core/redirection/walkthrough.h"
#include "foldvr/core/scene/camera.h"
#include "foldvr/core/scene/plan_canvas.h"
#include "foldvr/core/scene/view_defaults.h"
#include "foldvr/render/layer_renderer.h"
#include "foldvr/render/redirected_renderer.h"
#include "foldvr/render/scene_gpu.h"
#include "foldvr/render/scene_renderer.h"
#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/errors.h"
#include "foldvr/runtime/geodesic_quads.h"
#include "services/redirection_session.h"

namespace foldvr::cli {
namespace {

constexpr int kPlanHeight = 480;               // pixels of a floor-plan panel
constexpr int kFrameWidth = 400, kFrameHeight = 300;  // pixels of a rendered frame

// value in [lo, hi] through viridis (image.h's colour map), as one colour: the map's 256 colours are made once and
// the value quantised as colourise does. Colourising a 1 x 1 image per spring and quad took a quarter of evaluate's
// time on a gallery (OpenCV's set-up per call).
Rgba heat(double value, double lo, double hi) {
    static const ImageRGBA8 palette = [] {
        ImageFloat ramp(256, 1);
        for (int i = 0; i < 256; ++i) ramp.at(i, 0) = float(i);
        return colourise(ramp, 0.0f, 255.0f);
    }();
    const float scale = float(hi) > float(lo) ? 255.0f / (float(hi) - float(lo)) : 0.0f;
    const size_t i = size_t(std::uint8_t(std::clamp((float(value) - float(lo)) * scale, 0.0f, 255.0f)));
    return {palette.pixels[4 * i], palette.pixels[4 * i + 1], palette.pixels[4 * i + 2], 255};
}

double percentile(std::vector<double> v, double p) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
    if (v.empty()) return 1.0;
    const size_t k = std::min(v.size() - 1, size_t(p * double(v.size() - 1)));
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
    return v[k];
}

void label(PlanCanvas& canvas, const std::string& text) { canvas.text({10, 20}, text, {235, 235, 235, 255}); }

ImageRGBA8 padToHeight(const ImageRGBA8& in, int height) {
    ImageRGBA8 out(in.width, height);
    for (size_t i = 3; i < out.pixels.size(); i += 4) out.pixels[i] = 255;
    for (int y = 0; y < std::min(height, in.height); ++y) std::copy(in.at(0, y), in.at(0, y) + 4 * in.width, out.at(0, y));
    return out;
}

ImageRGBA8 row(const std::vector<ImageRGBA8>& panels) {
    int height = 0;
    for (const ImageRGBA8& p : panels) height = std::max(height, p.height);
    std::vector<ImageRGBA8> padded;
    for (const ImageRGBA8& p : panels) padded.push_back(padToHeight(p, height));
    std::vector<const ImageRGBA8*> pointers;
    for (const ImageRGBA8& p : padded) pointers.push_back(&p);
    return services::sideBySide(pointers);
}

void bounds(const std::vector<glm::dvec2>& points, glm::dvec2& lo, glm::dvec2& hi) {
    lo = glm::dvec2(INFINITY), hi = glm::dvec2(-INFINITY);
    for (const glm::dvec2& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
}

// A colour bar with its range as text, for the heat maps.
ImageRGBA8 legend(double lo, double hi, const std::string& what, int height) {
    ImageFloat bar(24, height - 60);
    for (int y = 0; y < bar.height; ++y)
        for (int x = 0; x < bar.width; ++x) bar.at(x, y) = float(hi - (hi - lo) * y / std::max(1, bar.height - 1));
    const ImageRGBA8 colours = colourise(bar, float(lo), float(hi));
    PlanCanvas canvas({0, 0}, {1, 1}, 150);
    ImageRGBA8 out(150, height);
    for (size_t i = 3; i < out.pixels.size(); i += 4) out.pixels[i] = 255;
    for (int y = 0; y < colours.height; ++y) std::copy(colours.at(0, y), colours.at(0, y) + 4 * colours.width, out.at(10, y + 30));
    PlanCanvas text(out, {0, 0}, {1, 1});
    char b[64];
    std::snprintf(b, sizeof b, "%.3g", hi);
    text.text({40, 40}, b, {235, 235, 235, 255});
    std::snprintf(b, sizeof b, "%.3g", lo);
    text.text({40, double(height - 30)}, b, {235, 235, 235, 255});
    text.text({4, 16}, what, {235, 235, 235, 255}, 0.4);
    return text.image();
}

// The feature intensity f over the floor plan (top view), with M drawn over it.
ReportFigure featureFigure(const EvaluationInputs& in, const std::string& dir) {
    const Bounds3 sceneBounds = in.scene.statistics().bounds;
    glm::dvec2 lo, hi;
    in.navmesh.bounds(lo, hi);
    const double aspect = std::clamp((hi.x - lo.x + 2.0) / std::max(hi.y - lo.y + 2.0, 1e-3), 0.25, 4.0);
    const TopViewCamera top = defaultTopView(in.navmesh, sceneBounds, aspect);
    const int height = kPlanHeight, width = std::max(16, int(std::lround(kPlanHeight * aspect)));
    std::vector<double> f(in.featureMap.f.begin(), in.featureMap.f.end());
    f.erase(std::remove(f.begin(), f.end(), 0.0), f.end());
    const double fHi = std::max(percentile(f, 0.99), 1e-6);
    const LayerRenderer renderer(in.scene, in.atlas, in.featureMap.f, LayerFilter::Linear);
    const LayerFrame frame = renderer.render(top.transform(), width, height);
    ImageRGBA8 image = colourise(frame.value, 0.0f, float(fHi));
    for (size_t p = 0; p < frame.coverage.pixels.size(); ++p)
        if (frame.coverage.pixels[p] == 0.0f) image.pixels[4 * p] = image.pixels[4 * p + 1] = image.pixels[4 * p + 2] = 40;
    PlanCanvas canvas(image, top.centre - top.size * 0.5, top.centre + top.size * 0.5);
    for (size_t q = 0; q < in.navmesh.faceCount(); ++q) {
        const auto v = in.navmesh.faceVertices(int(q));
        canvas.polygon({in.navmesh.vertex(v[0]), in.navmesh.vertex(v[1]), in.navmesh.vertex(v[2]), in.navmesh.vertex(v[3])}, {255, 255, 255, 90});
    }
    label(canvas, "feature intensity f (top view) and M");
    writePng(dir + "/features.png", row({canvas.image(), legend(0.0, fHi, "f", height)}));
    return {"features.png", "Feature layers on the floor plan",
            "The baked feature intensity f seen from above (ceilings cut away), viridis from 0 to its 99th percentile; "
            "M drawn in white."};
}

// Angle change per spring: the mean |dtheta| of the spring pairs the spring belongs to.
std::vector<double> springAngleChange(const MassSpringSystem& s, const std::vector<double>& pairAngleChange) {
    std::map<std::pair<int, int>, size_t> index;
    for (size_t i = 0; i < s.springs.size(); ++i) index[{s.springs[i][0], s.springs[i][1]}] = i;
    std::vector<double> sum(s.springs.size(), 0.0);
    std::vector<int> count(s.springs.size(), 0);
    for (size_t p = 0; p < s.pairs.size(); ++p)
        for (const int other : {s.pairs[p].a, s.pairs[p].b}) {
            const auto it = index.find({std::min(s.pairs[p].centre, other), std::max(s.pairs[p].centre, other)});
            if (it == index.end()) continue;
            sum[it->second] += std::abs(pairAngleChange[p]);
            ++count[it->second];
        }
    for (size_t i = 0; i < sum.size(); ++i)
        if (count[i]) sum[i] /= count[i];
    return sum;
}

ImageRGBA8 springPanel(const EvaluationInputs& in, const std::vector<glm::dvec2>& masses, const std::vector<double>& value,
                       double hi, const std::string& title, bool inP) {
    glm::dvec2 lo, up;
    bounds(masses, lo, up);
    if (inP)
        for (const glm::dvec2& c : in.project.space.corners()) lo = glm::min(lo, c), up = glm::max(up, c);
    const double aspect = std::clamp((up.x - lo.x + 1.0) / std::max(up.y - lo.y + 1.0, 1e-3), 0.25, 4.0);
    PlanCanvas canvas(lo - 0.5, up + 0.5, int(kPlanHeight * aspect));
    if (inP) {
        const auto corners = in.project.space.corners();
        canvas.polygon({corners.begin(), corners.end()}, {255, 255, 255, 255}, 2);
    }
    std::vector<size_t> order(value.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return value[a] < value[b]; });  // hot on top
    for (const size_t i : order)
        canvas.line(masses[size_t(in.system.springs[i][0])], masses[size_t(in.system.springs[i][1])], heat(value[i], 0.0, hi), 2);
    label(canvas, title);
    return canvas.image();
}

ReportFigure angleFigure(const EvaluationInputs& in, const std::string& dir) {
    const std::vector<double> with = springAngleChange(in.system, in.foldings.withGuidance.pairAngleChange);
    const std::vector<double> without = springAngleChange(in.system, in.foldings.withoutGuidance.pairAngleChange);
    std::vector<double> both = with;
    both.insert(both.end(), without.begin(), without.end());
    const double hi = std::max(percentile(both, 0.98), 1e-3);
    glm::dvec2 lo, up;
    bounds(in.system.rest, lo, up);
    const double aspect = std::clamp((up.x - lo.x + 1.0) / std::max(up.y - lo.y + 1.0, 1e-3), 0.25, 4.0);
    PlanCanvas levels(lo - 0.5, up + 0.5, int(kPlanHeight * aspect));
    std::vector<int> level = std::vector<int>(in.system.massCount(), 0);
    {
        const std::vector<int> l = sensitivityLevels(in.foldings.sensitivity);
        level = l;
    }
    for (const auto& s : in.system.springs) levels.line(in.system.rest[size_t(s[0])], in.system.rest[size_t(s[1])], {90, 90, 100, 255});
    for (size_t m = 0; m < in.system.massCount(); ++m) levels.disc(in.system.rest[m], 2, levelColour(level[m]));
    label(levels, "M: sensitivity level of each mass");
    const ImageRGBA8 image = row({levels.image(), springPanel(in, in.foldings.withGuidance.masses, with, hi, "M' with FG", true),
                                  springPanel(in, in.foldings.withoutGuidance.masses, without, hi, "M' without FG", true),
                                  legend(0.0, hi, "deg", kPlanHeight)});
    writePng(dir + "/angle_change.png", image);
    return {"angle_change.png", "Fig. 6: M and M' with the angle change per spring",
            "Left: M with the sensitivity level of each mass (blue 0, green 1, orange 2, red 3). Middle and right: M' "
            "inside P (white) with and without feature guidance, each spring coloured by the mean angle change of the "
            "spring pairs it belongs to (degrees, common scale)."};
}

// delta_g of the scene's triangles seen from above, drawn low to high so the top-most surface shows.
ImageRGBA8 distortionPanel(const EvaluationInputs& in, const std::vector<double>& delta, double hi, const std::string& title) {
    glm::dvec2 lo, up;
    in.navmesh.bounds(lo, up);
    lo -= 1.0, up += 1.0;
    const double aspect = std::clamp((up.x - lo.x) / std::max(up.y - lo.y, 1e-3), 0.25, 4.0);
    PlanCanvas canvas(lo, up, int(kPlanHeight * aspect));
    const Scene& s = in.scene;
    const double ceiling = in.navmesh.floorHeight() + 2.0;  // ceilings cut away, as the floor-plan view
    std::vector<std::pair<float, size_t>> order;
    for (size_t t = 0; t < s.triangleCount(); ++t) {
        float top = -INFINITY;
        glm::dvec2 tlo(INFINITY), thi(-INFINITY);  // the triangle's top-view box, which must overlap the plan's
        for (int k = 0; k < 3; ++k) {
            const glm::vec3& p = s.vertices[s.indices[3 * t + size_t(k)]].position;
            top = std::max(top, p.y);
            tlo = glm::min(tlo, glm::dvec2(p.x, p.z)), thi = glm::max(thi, glm::dvec2(p.x, p.z));
        }
        const bool overlaps = tlo.x <= up.x && thi.x >= lo.x && tlo.y <= up.y && thi.y >= lo.y;
        if (overlaps && top <= ceiling) order.push_back({top, t});
    }
    std::stable_sort(order.begin(), order.end());
    for (const auto& [top, t] : order) {
        std::vector<glm::dvec2> corners;
        for (int k = 0; k < 3; ++k) {
            const glm::vec3& p = s.vertices[s.indices[3 * t + size_t(k)]].position;
            corners.emplace_back(p.x, p.z);
        }
        const double d = delta[t];
        canvas.polygon(corners, std::isfinite(d) ? heat(std::log2(d), 0.0, std::log2(hi)) : Rgba{255, 0, 255, 255}, 1, true);
    }
    label(canvas, title);
    return canvas.image();
}

ReportFigure distortionFigure(const EvaluationInputs& in, const std::string& dir) {
    const auto& with = in.result.withGuidance.deltaG.perTriangle;
    const auto& without = in.result.withoutGuidance.deltaG.perTriangle;
    std::vector<double> both = with;
    both.insert(both.end(), without.begin(), without.end());
    const double hi = std::max(percentile(both, 0.98), 1.01);
    writePng(dir + "/delta_g.png", row({distortionPanel(in, with, hi, "delta_g with FG"), distortionPanel(in, without, hi, "delta_g without FG"),
                                        legend(0.0, std::log2(hi), "log2 delta_g", kPlanHeight)}));
    return {"delta_g.png", "Triangle distortion delta_g",
            "Each scene triangle (top view of the virtual scene, below 2 m above the floor) coloured by log2 of its "
            "delta_g under the Step 2 map, with and without feature guidance; magenta: degenerate."};
}

// Frames of one folding: its redirected scene and renderer.
struct FoldingView {
    BezierMap map;
    RedirectedScene redirected;
    std::unique_ptr<RedirectedRenderer> renderer;
    std::vector<WalkFrame> walk;
    FogBand fog;
};

std::unique_ptr<FoldingView> viewOf(const EvaluationInputs& in, const Folding& run, const SceneGpu& gpu, BuiltRedirectedScenes& built,
                                    Context& context) {
    auto v = std::unique_ptr<FoldingView>(new FoldingView{BezierMap(in.navmesh.quadMesh(), run.vertices, run.masses), {}, nullptr, {}, {}});
    if (std::optional<RedirectedScene> kept = built.take(run)) v->redirected = std::move(*kept);
    else v->redirected = buildRedirectedScene(in.scene, in.navmesh, v->map, in.atlas, in.featureMap, in.project.render, context);
    v->renderer = std::make_unique<RedirectedRenderer>(gpu, v->redirected);
    v->renderer->setOcclusionSlack(float(medianQuadDiagonal(in.navmesh.quadMesh())));
    v->walk = walkPath(in.navmesh, v->map, coveringPath(in.navmesh), in.project.walk.speed, in.project.walk.frameRate);
    v->fog = fogBand(in.navmesh.quadMesh(), in.project.render.geodesicRadius, in.project.render.fogDistance);
    return v;
}

ImageRGBA8 redirectedFrame(const EvaluationInputs& in, const FoldingView& v, const WalkFrame& f, bool refinement) {
    PerspectiveCamera camera;
    camera.eye = glm::dvec3(f.physicalPosition.x, in.navmesh.floorHeight() + in.project.bake.eyeHeight, f.physicalPosition.y);
    camera.yawDegrees = f.physicalYawDegrees;
    camera.fovYDegrees = in.project.render.fieldOfViewDegrees;
    RenderParameters parameters = in.project.render;
    parameters.refinement = refinement;
    // As the visitor sees it (RedirectionSession::redirected): the fog, and which faces a pixel shows.
    const std::vector<int> quads = v.renderer->placeUser(in.navmesh.quadMesh(), f.quad, f.virtualPosition, parameters, v.fog);
    const double aspect = double(kFrameWidth) / kFrameHeight;
    PerspectiveCamera virtualCamera = camera;
    virtualCamera.eye = glm::dvec3(f.virtualPosition.x, camera.eye.y, f.virtualPosition.y);
    virtualCamera.yawDegrees = f.virtualYawDegrees;
    v.renderer->setConventionalCamera(virtualCamera.transform(aspect));
    return services::overFog(v.renderer->render(camera.transform(aspect), quads, parameters, kFrameWidth, kFrameHeight).colour, parameters.fogGrey);
}

ImageRGBA8 titled(ImageRGBA8 image, const std::string& title) {
    PlanCanvas canvas(image, {0, 0}, {1, 1});
    canvas.text({8, 18}, title, {255, 255, 120, 255});
    return canvas.image();
}

ImageRGBA8 stacked(const std::vector<ImageRGBA8>& rows) {
    int height = 0;
    for (const ImageRGBA8& r : rows) height += r.height;
    ImageRGBA8 out(rows.front().width, height);
    size_t at = 0;
    for (const ImageRGBA8& r : rows) {
        FOLDVR_CHECK(r.width == out.width, "stacked rows have one width");
        std::copy(r.pixels.begin(), r.pixels.end(), out.pixels.begin() + std::ptrdiff_t(at));
        at += r.pixels.size();
    }
    return out;
}

// The frame of `v`'s walk at index i of another folding's walk: walkPath samples the same virtual path at the same
// virtual speed, so equal indices are equal virtual poses (clamped in case a walk is a frame shorter).
const WalkFrame& frameAt(const FoldingView& v, size_t i) { return v.walk[std::min(i, v.walk.size() - 1)]; }

// The S2C walker's physical path in P, older steps darker, resets in red.
ReportFigure trajectoryFigure(const EvaluationInputs& in, const SteerToCenterResult& r, const std::string& dir) {
    writePng(dir + "/s2c_trajectory.png", steerToCenterTrajectoryImage(in.project.space, r, kPlanHeight));
    return {"s2c_trajectory.png", "Steer-to-Center: the physical trajectory",
            "The simulated S2C walker's path in P (white) along the same walk, older steps darker, 2:1-turn resets in red."};
}

}  // namespace

std::optional<RedirectedScene> BuiltRedirectedScenes::take(const Folding& folding) {
    const auto found = scenes_.find(keyOf(folding));
    if (found == scenes_.end()) return std::nullopt;
    std::optional<RedirectedScene> out(std::move(found->second));
    scenes_.erase(found);
    return out;
}

std::string BuiltRedirectedScenes::keyOf(const Folding& folding) {
    std::string key(reinterpret_cast<const char*>(folding.vertices.data()), folding.vertices.size() * sizeof(glm::dvec2));
    key.append(reinterpret_cast<const char*>(folding.masses.data()), folding.masses.size() * sizeof(glm::dvec2));
    return key;
}

std::vector<ReportFigure> writeEvaluationFigures(const EvaluationInputs& in, const std::string& dir, Context& context,
                                                 BuiltRedirectedScenes& built) {
    std::vector<ReportFigure> figures;
    figures.push_back(featureFigure(in, dir));
    figures.push_back(angleFigure(in, dir));
    figures.push_back(distortionFigure(in, dir));

    // Fig. 7 and 8: the walk frames (same virtual path for both foldings) where the nearest mass is the most and the
    // least sensitive (S_i: the feature density seen from there).
    const SceneGpu gpu(in.scene);
    const SceneRenderer sceneRenderer;
    const auto with = viewOf(in, in.foldings.withGuidance, gpu, built, context);
    const auto without = viewOf(in, in.foldings.withoutGuidance, gpu, built, context);
    const size_t frames = std::min(with->walk.size(), without->walk.size());
    if (frames == 0) return figures;
    size_t most = 0, least = 0;
    double high = -INFINITY, low = INFINITY;
    const size_t step = std::max<size_t>(1, frames / 400);
    for (size_t i = 0; i < frames; i += step) {
        size_t nearest = 0;
        double best = INFINITY;
        for (size_t m = 0; m < in.system.massCount(); ++m) {
            const double d = glm::length(in.system.rest[m] - with->walk[i].virtualPosition);
            if (d < best) best = d, nearest = m;
        }
        const double s = in.foldings.sensitivity.empty() ? 0.0 : in.foldings.sensitivity[nearest];
        if (s > high) high = s, most = i;
        if (s < low) low = s, least = i;
    }
    std::vector<ImageRGBA8> rows;
    for (const auto& [i, name] : {std::pair{most, "most feature-dense"}, std::pair{least, "least feature-dense"}}) {
        const WalkFrame& f = with->walk[i];
        PerspectiveCamera camera;
        camera.eye = glm::dvec3(f.virtualPosition.x, in.navmesh.floorHeight() + in.project.bake.eyeHeight, f.virtualPosition.y);
        camera.yawDegrees = f.virtualYawDegrees;
        camera.fovYDegrees = in.project.render.fieldOfViewDegrees;
        const ImageRGBA8 conventional =
            sceneRenderer.render(gpu, camera.transform(double(kFrameWidth) / kFrameHeight), kFrameWidth, kFrameHeight).colour;
        rows.push_back(row({titled(conventional, std::string("conventional, ") + name), titled(redirectedFrame(in, *with, f, true), "with FG"),
                            titled(redirectedFrame(in, *without, without->walk[i], true), "without FG")}));
    }
    writePng(dir + "/frames.png", stacked(rows));
    figures.push_back({"frames.png", "Fig. 7: conventional, with FG and without FG",
                       "Walkthrough frames at the most (top) and least (bottom) feature-dense places along the walk (the "
                       "nearest mass's sensitivity S_i): the virtual view, and the redirected views of the two foldings "
                       "from the matching physical poses, both with refinement."});
    const WalkFrame& f = with->walk[most];
    writePng(dir + "/refinement.png", row({titled(redirectedFrame(in, *with, f, true), "with FG, refinement on"),
                                           titled(redirectedFrame(in, *with, f, false), "with FG, refinement off")}));
    figures.push_back({"refinement.png", "Fig. 8: refinement on and off",
                       "The feature-guided folding at the most feature-dense place, with the local detail-preserving "
                       "refinement (Eq. 6) and with the global Bezier map only."});
    if (in.isometric) {
        const auto isometric = viewOf(in, in.isometric->withoutGuidance, gpu, built, context);
        const auto weighted = viewOf(in, in.isometric->withGuidance, gpu, built, context);
        std::vector<ImageRGBA8> methods;
        for (const auto& [i, name] : {std::pair{most, "most feature-dense"}, std::pair{least, "least feature-dense"}})
            if (!isometric->walk.empty() && !weighted->walk.empty())
                methods.push_back(row({titled(redirectedFrame(in, *with, with->walk[i], true), std::string("mass-spring FG, ") + name),
                                       titled(redirectedFrame(in, *isometric, frameAt(*isometric, i), true), "isometric (SAM-style)"),
                                       titled(redirectedFrame(in, *weighted, frameAt(*weighted, i), true), "isometric with FG")}));
        if (!methods.empty()) {
            writePng(dir + "/methods_frames.png", stacked(methods));
            figures.push_back({"methods_frames.png", "Fig. 9: mass-spring with FG, isometric, isometric with FG",
                               "The same places as Fig. 7 (most feature-dense on top, least below), seen through each "
                               "folding method's map from its matching physical pose, with refinement."});
        }
    }
    if (in.walk) figures.push_back(trajectoryFigure(in, *in.walk, dir));
    return figures;
}

}  // namespace foldvr::cli
