#include "services/redirection_session.h"

#include <algorithm>
#include <chrono>
#include <limits>

#include "foldvr/core/features/feature_map_io.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/redirection/redirection_inputs.h"
#include "foldvr/core/scene/gltf_loader.h"
#include "foldvr/core/scene/plan_canvas.h"
#include "foldvr/runtime/errors.h"
#include "foldvr/runtime/package.h"
#include "foldvr/runtime/tracker.h"

namespace foldvr::services {

RedirectionSession::RedirectionSession(const std::string& projectPath, Context& context, Gl gl, Mapped mapped) {
    const Project project = loadProject(projectPath);
    settings_ = {project.file, project.render, project.walk, project.bake.eyeHeight, project.space.corners()};
    RedirectionInputs in = loadRedirectionInputs(project, context);
    if (mapped == Mapped::Now)
        redirected_ = foldvr::buildRedirectedScene(in.scene, *in.navmesh, *in.map, in.atlas, in.featureMap.map, project.render, context);
    else
        pendingMapped_ = std::make_unique<PendingMapped>(PendingMapped{std::move(in.atlas), std::move(in.featureMap.map), project.render});
    takeInputs(std::move(in));
    startRendering(gl);
}

RedirectedScene RedirectionSession::buildRedirectedScene(Context& context) const {
    if (!pendingMapped_) throw InternalError("the redirected scene of " + settings_.source + " is built already");
    return foldvr::buildRedirectedScene(scene_, *navmesh_, *map_, pendingMapped_->atlas, pendingMapped_->featureMap, pendingMapped_->render,
                                        context);
}

void RedirectionSession::setRedirectedScene(RedirectedScene redirected) {
    if (!pendingMapped_) throw InternalError("the redirected scene of " + settings_.source + " is set already");
    redirected_ = std::move(redirected);
    pendingMapped_.reset();
    if (gpu_) startMappedRendering();
}

RedirectedScene RedirectionSession::releaseRedirectedScene(std::unique_ptr<RedirectionSession> session) {
    session->requireRedirectedScene();
    session->redirectedRenderer_.reset();  // drawn from the scene: it goes first
    RedirectedScene out = std::move(session->redirected_);
    return out;
}

void RedirectionSession::requireRedirectedScene() const {
    if (pendingMapped_) throw InternalError("the redirected scene of " + settings_.source + " is still being built");
}

RedirectionSession::RedirectionSession(SessionSettings settings, RedirectionInputs&& inputs, Gl gl) : settings_(std::move(settings)) {
    pendingMapped_ = std::make_unique<PendingMapped>(PendingMapped{std::move(inputs.atlas), std::move(inputs.featureMap.map), settings_.render});
    takeInputs(std::move(inputs));
    startRendering(gl);
}

void RedirectionSession::takeInputs(RedirectionInputs&& in) {
    scene_ = std::move(in.scene);
    navmesh_ = std::move(in.navmesh);
    foldedVertices_ = std::move(in.folding.vertices);
    map_ = std::move(in.map);
}

RedirectionSession::RedirectionSession(const std::string& packagePath, const std::string& scenePath, Context& context) {
    Package package = readPackage(packagePath);
    settings_ = {packagePath, package.info.render, {package.info.walkSpeed, package.info.walkFrameRate}, package.info.eyeHeight,
                 package.info.space};
    const std::string fingerprint = sceneFingerprint(scenePath);
    if (fingerprint != package.info.sceneFingerprint)
        throw InputError(scenePath, "is not the scene " + packagePath + " was exported from (fingerprint " + fingerprint + ", the package's " +
                                        package.info.sceneFingerprint + ")");
    scene_ = loadGltf(scenePath, context);
    // M as a NavMesh, for the walkthrough path and the top views; the map is the package's own.
    RawPolygonMesh raw;
    for (const glm::dvec2& v : package.mesh.vertices()) raw.vertices.emplace_back(v.x, package.mesh.floorHeight(), v.y);
    for (const auto& q : package.mesh.quads()) raw.faces.emplace_back(q.begin(), q.end());
    navmesh_ = std::make_unique<NavMesh>(NavMesh::fromRaw(raw, packagePath));
    foldedVertices_ = package.foldedVertices;
    map_ = std::make_unique<BezierMap>(package.mesh, package.foldedVertices, package.foldedMidpoints);
    redirected_ = foldvr::buildRedirectedScene(scene_, package.mesh, *map_, std::move(package.featureBuffer), package.info.render, context);
    startRendering(Gl::OwnHeadless);
}

RedirectionSession::RedirectionSession(SessionSettings settings, const Scene& scene, const NavMesh& navmesh,
                                       std::vector<glm::dvec2> foldedVertices, const std::vector<glm::dvec2>& foldedMidpoints,
                                       RedirectedScene redirected)
    : settings_(std::move(settings)), scene_(scene), navmesh_(std::make_unique<NavMesh>(navmesh)),
      foldedVertices_(std::move(foldedVertices)), redirected_(std::move(redirected)) {
    map_ = std::make_unique<BezierMap>(navmesh_->quadMesh(), foldedVertices_, foldedMidpoints);
    startRendering(Gl::OwnHeadless);
}

VisitorSummary scoreVisitorWalk(const RedirectionSession& session, const std::vector<WalkFrame>& frames, int width, int height) {
    std::vector<VisitorFrameScore> scores;
    std::vector<double> headMotion;
    for (const WalkFrame& f : frames) {
        RedirectionSession::VisitorFrames views;
        scores.push_back(session.scoreVisitor(f, width, height, &views));
        headMotion.push_back(session.headMotionSsim(f, views.drawn));
    }
    return summariseVisitorFrames(scores, headMotion);
}

void RedirectionSession::attachToCurrentContext() {
    if (!gpu_) startRendering(Gl::Current);
}

void RedirectionSession::startRendering(Gl gl) {
    if (gl == Gl::Later) return;
    if (gl == Gl::OwnHeadless) gl_ = createHeadlessContext();
    else GlContext::requireGl45();
    gpu_ = std::make_unique<SceneGpu>(scene_);
    sceneRenderer_ = std::make_unique<SceneRenderer>();
    fogBand_ = fogBand(navmesh_->quadMesh(), settings_.render.geodesicRadius, settings_.render.fogDistance);
    rigidView_ = std::make_unique<RigidView>(navmesh_->quadMesh(), *map_);
    allQuads_.resize(navmesh_->faceCount());
    for (size_t f = 0; f < allQuads_.size(); ++f) allQuads_[f] = int(f);
    if (!pendingMapped_) startMappedRendering();
}

void RedirectionSession::startMappedRendering() {
    redirectedRenderer_ = std::make_unique<RedirectedRenderer>(*gpu_, redirected_);
    redirectedRenderer_->setOcclusionSlack(float(medianQuadDiagonal(navmesh_->quadMesh())));
}

double RedirectionSession::viewYawDegrees(int quad, glm::dvec2 virtualPosition, double physicalYaw, const WalkingDirection& walking) const {
    if (!settings_.render.rigidView) return virtualYawDegrees(*map_, virtualPosition, physicalYaw);
    return rigidView_->viewYawDegrees(quad >= 0 ? quad : map_->nearestQuad(virtualPosition), virtualPosition, physicalYaw, walking);
}

RenderParameters RedirectionSession::drawnParameters() const {
    RenderParameters p = settings_.render;
    if (!p.rigidView) return p;
    p.geodesicRadius = std::numeric_limits<double>::infinity();
    p.fogDistance = 0.0;
    p.occlusionAlongMesh = p.shownFacesOnly = p.homesPerFrame = false;
    return p;
}

const FogBand& RedirectionSession::drawnFogBand() const {
    static const FogBand kNoFog{};
    return settings_.render.rigidView ? kNoFog : fogBand_;
}

namespace {

// Exact (hexadecimal) text of the numbers a shared frame depends on: equal keys only for equal inputs.
std::string frameKey(std::initializer_list<double> values) {
    std::string key;
    char number[32];
    for (const double v : values) std::snprintf(number, sizeof number, "%a ", v), key += number;
    return key;
}

// The drawn frame's face ids are the redirected scene's triangles, and which copies it draws follows the scene's
// homes, which depend on the folding (docs/method.md "Homes chosen per frame"): foldings share a drawn frame only
// where their scenes have the same copies (their pieces' unmapped positions), batches and home choices. Two FNV-1a
// hashes of different seeds over those arrays (the mapped positions do not reach an unmapped frame).
std::string structureKey(const RedirectedScene& r) {
    std::uint64_t a = 0xcbf29ce484222325ull, b = 0x84222325cbf29ce4ull;
    const auto add = [&](const void* data, size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < bytes; ++i) a = (a ^ p[i]) * 0x100000001b3ull, b = (b ^ p[i]) * 0x100000001b3ull + 0x9e3779b9ull;
    };
    const auto addVector = [&](const auto& v) {
        const std::uint64_t n = v.size();
        add(&n, sizeof n);
        if (!v.empty()) add(v.data(), v.size() * sizeof v[0]);
    };
    addVector(r.sourceTriangle);
    for (const RedirectedVertex& v : r.vertices) add(&v.position, sizeof v.position);  // which piece each copy is
    for (const RedirectedBatch& batch : r.batches) {
        const std::int64_t fields[4] = {batch.firstVertex, batch.vertexCount, batch.range, batch.homeQuad};
        add(fields, sizeof fields);
    }
    addVector(r.homeChoices.start);
    addVector(r.homeChoices.copy);
    addVector(r.homeChoices.home);
    addVector(r.homeChoices.offMesh);
    addVector(r.homeChoices.fixed);
    char key[40];
    std::snprintf(key, sizeof key, "%016llx%016llx", (unsigned long long)a, (unsigned long long)b);
    return key;
}

}  // namespace

template <class Render> RenderedFrame RedirectionSession::sharedFrame(const std::string& key, Render render) const {
    if (!shared_) return render();
    const auto found = shared_->frames.find(key);
    if (found != shared_->frames.end()) return found->second;
    return shared_->frames.emplace(key, render()).first->second;
}

RenderedFrame RedirectionSession::conventional(glm::dvec2 v, double yaw, int width, int height, int guard) const {
    const std::string key = "conventional " + frameKey({v.x, v.y, yaw, double(width), double(height), double(guard)});
    return sharedFrame(key, [&] { return renderConventional(v, yaw, width, height, guard); });
}

RenderedFrame RedirectionSession::renderConventional(glm::dvec2 v, double yaw, int width, int height, int guard) const {
    PerspectiveCamera camera;
    camera.eye = glm::dvec3(v.x, eyeY(), v.y);
    camera.yawDegrees = yaw;
    camera.fovYDegrees = settings_.render.fieldOfViewDegrees;
    camera = withGuardBand(camera, height, guard);
    width += 2 * guard, height += 2 * guard;
    RenderedFrame frame = sceneRenderer_->render(*gpu_, camera.transform(double(width) / height), width, height);
    lastFrame_ = {sceneRenderer_->lastDrawnTriangles(), 0.0, 0};
    return frame;
}

std::vector<int> RedirectionSession::prepareDrawnFaces(int quad, glm::dvec2 virtualPosition) const {
    requireRedirectedScene();
    if (!settings_.render.rigidView)
        return redirectedRenderer_->placeUser(navmesh_->quadMesh(), quad, virtualPosition, settings_.render, fogBand_);
    // Every quad, also those of parts of M no path joins to the user's: placeUser only sets the fog (none) and the
    // fixed homes, so its search along M is skipped (radius 0).
    RenderParameters none = drawnParameters();
    none.geodesicRadius = 0.0;
    redirectedRenderer_->placeUser(navmesh_->quadMesh(), quad, virtualPosition, none, drawnFogBand());
    return allQuads_;
}

RenderedFrame RedirectionSession::redirected(glm::dvec2 physical, double yaw, int quad, glm::dvec2 virtualPosition,
                                             double virtualYaw, const WalkingDirection& walking, bool refinement, int width,
                                             int height) const {
    // The rigid view is the scene as it is: drawn as an engine draws it, frustum-culled (scoreVisitor draws the same
    // view through the redirected scene's triangles, whose face ids the metrics read).
    if (settings_.render.rigidView) return conventional(virtualPosition, viewYawDegrees(quad, virtualPosition, yaw, walking), width, height);
    PerspectiveCamera camera;
    camera.eye = glm::dvec3(physical.x, eyeY(), physical.y);
    camera.yawDegrees = yaw;
    camera.fovYDegrees = settings_.render.fieldOfViewDegrees;
    RenderParameters parameters = settings_.render;
    parameters.refinement = refinement;
    const std::vector<int> visible = prepareDrawnFaces(quad, virtualPosition);
    lastFrame_ = {};
    if (refinement) {
        // Alg. 3 lines 1-4 for this frame, around the user (the global step needs no TB).
        const auto start = std::chrono::steady_clock::now();
        featureBufferAround(redirected_.featureBuffer, virtualPosition, parameters.geodesicRadius + kFeatureWindowMargin,
                            parameters, frameFeatureBuffer_);
        redirectedRenderer_->setFeatureBuffer(frameFeatureBuffer_);
        lastFrame_.featurePassSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        lastFrame_.featureTexels = frameFeatureBuffer_.width * frameFeatureBuffer_.height;
    }
    PerspectiveCamera virtualCamera = camera;
    virtualCamera.eye = glm::dvec3(virtualPosition.x, eyeY(), virtualPosition.y);
    virtualCamera.yawDegrees = virtualYaw;
    redirectedRenderer_->setConventionalCamera(virtualCamera.transform(double(width) / height));
    redirectedRenderer_->setUnmapped(false);
    RenderedFrame frame = redirectedRenderer_->render(camera.transform(double(width) / height), visible, parameters, width, height);
    lastFrame_.triangles = redirectedRenderer_->lastDrawnTriangles();
    return frame;
}

RenderedFrame RedirectionSession::drawnConventional(glm::dvec2 virtualPosition, double yaw, int quad, glm::dvec2 eye, int width,
                                                    int height, int guard) const {
    requireRedirectedScene();
    const RenderParameters& r = settings_.render;
    const std::string pose = frameKey({virtualPosition.x, virtualPosition.y, yaw, double(quad), eye.x, eye.y, double(width), double(height),
                                       double(guard), double(r.rigidView), double(r.occlusionAlongMesh), double(r.shownFacesOnly),
                                       double(r.homesPerFrame), r.geodesicRadius, r.fogDistance, r.fogGrey});
    const auto render = [&] { return renderDrawnConventional(virtualPosition, yaw, quad, eye, width, height, guard); };
    if (!shared_) return render();
    if (!drawnParameters().homesPerFrame) {
        // Fixed homes (the rigid view's drawn frame, the paper's rendering): every folding of one M draws the same
        // pieces from them, the fixed homes being M's alone (docs/method.md "Homes chosen per frame"), so the frame is
        // shared by all, kept with scene triangles for face ids and read back as this scene's copies of them. The
        // visitor metrics read a face id only as its scene triangle, so they score it as if drawn here.
        const std::string key = "fixed " + pose;
        auto found = shared_->frames.find(key);
        if (found == shared_->frames.end()) found = shared_->frames.emplace(key, withSceneTriangleIds(render())).first;
        return withOwnCopyIds(found->second);
    }
    if (structureKey_.empty()) structureKey_ = structureKey(redirected_);
    if (shared_->drawnStructure != structureKey_) {
        std::erase_if(shared_->frames, [](const auto& entry) { return entry.first.starts_with("drawn "); });
        shared_->drawnStructure = structureKey_;
    }
    return sharedFrame("drawn " + structureKey_ + " " + pose, render);
}

RenderedFrame RedirectionSession::withSceneTriangleIds(RenderedFrame frame) const {
    for (std::uint32_t& id : frame.faceIds)
        if (id != 0) {
            FOLDVR_CHECK(id - 1 < redirected_.sourceTriangle.size(), "face id outside the redirected scene");
            id = 1 + redirected_.sourceTriangle[id - 1];
        }
    return frame;
}

RenderedFrame RedirectionSession::withOwnCopyIds(RenderedFrame frame) const {
    if (firstCopyOf_.empty()) {
        std::uint32_t triangles = 0;
        for (const std::uint32_t t : redirected_.sourceTriangle) triangles = std::max(triangles, t + 1);
        firstCopyOf_.assign(triangles, 0);
        for (size_t c = redirected_.sourceTriangle.size(); c-- > 0;) firstCopyOf_[redirected_.sourceTriangle[c]] = std::uint32_t(c + 1);
    }
    for (std::uint32_t& id : frame.faceIds)
        if (id != 0) {
            FOLDVR_CHECK(id - 1 < firstCopyOf_.size() && firstCopyOf_[id - 1] != 0, "a shared drawn frame shows a face this scene lacks");
            id = firstCopyOf_[id - 1];
        }
    return frame;
}

RenderedFrame RedirectionSession::renderDrawnConventional(glm::dvec2 virtualPosition, double yaw, int quad, glm::dvec2 eye, int width,
                                                          int height, int guard) const {
    PerspectiveCamera camera;
    camera.eye = glm::dvec3(eye.x, eyeY(), eye.y);
    camera.yawDegrees = yaw;
    camera.fovYDegrees = settings_.render.fieldOfViewDegrees;
    camera = withGuardBand(camera, height, guard);
    width += 2 * guard, height += 2 * guard;
    const std::vector<int> visible = prepareDrawnFaces(quad, virtualPosition);
    redirectedRenderer_->setUnmapped(true);
    RenderedFrame frame = redirectedRenderer_->render(camera.transform(double(width) / height), visible, drawnParameters(), width, height);
    redirectedRenderer_->setUnmapped(false);
    return frame;
}

VisitorFrameScore RedirectionSession::scoreVisitor(const WalkFrame& f, int width, int height, VisitorFrames* keep) const {
    requireRedirectedScene();
    VisitorFrames frames;
    frames.guard = visitorGuardPixels(height);
    frames.guardedConventional = conventional(f.virtualPosition, f.virtualYawDegrees, width, height, frames.guard);
    frames.guardedDrawn = drawnConventional(f.virtualPosition, f.virtualYawDegrees, f.quad, f.virtualPosition, width, height, frames.guard);
    frames.redirected = settings_.render.rigidView
                            // turned by this folding's view yaw: its own, not shared
                            ? renderDrawnConventional(f.virtualPosition, viewYawDegrees(f.quad, f.virtualPosition, f.physicalYawDegrees, f.walking),
                                                      f.quad, f.virtualPosition, width, height)
                            : redirected(f.physicalPosition, f.physicalYawDegrees, f.quad, f.virtualPosition, f.virtualYawDegrees,
                                         f.walking, settings_.render.refinement, width, height);
    const VisitorFrameScore score = scoreVisitorFrame(frames.guardedConventional, frames.guardedDrawn, frames.redirected,
                                                      redirected_.sourceTriangle, settings_.render.fogGrey, &scene_, frames.guard);
    if (keep) {
        // The frames as the visitor's figures show them, inside the band.
        frames.conventional = withoutGuard(frames.guardedConventional, frames.guard);
        frames.drawn = withoutGuard(frames.guardedDrawn, frames.guard);
        *keep = std::move(frames);
    }
    return score;
}

double RedirectionSession::headMotionSsim(const WalkFrame& f, const RenderedFrame& drawn) const {
    // 5 cm to the right of the view direction: what a tiny head motion alone costs the SSIM.
    const glm::dvec2 forward = headingOf(f.virtualYawDegrees), right(-forward.y, forward.x);
    const RenderedFrame moved = drawnConventional(f.virtualPosition, f.virtualYawDegrees, f.quad, f.virtualPosition + 0.05 * right,
                                                  drawn.colour.width, drawn.colour.height);
    return frameSsim(drawn.colour, moved.colour, settings_.render.fogGrey);
}

ImageRGBA8 RedirectionSession::topViews(glm::dvec2 virtualPosition, glm::dvec2 physicalPosition, int height) const {
    glm::dvec2 lo, hi;
    navmesh_->bounds(lo, hi);
    PlanCanvas plan(lo - 1.0, hi + 1.0, height);
    for (size_t f = 0; f < navmesh_->faceCount(); ++f) {
        const auto q = navmesh_->faceVertices(int(f));
        plan.polygon({navmesh_->vertex(q[0]), navmesh_->vertex(q[1]), navmesh_->vertex(q[2]), navmesh_->vertex(q[3])}, {70, 110, 160, 255});
    }
    plan.disc(virtualPosition, 5, {255, 80, 60, 255});
    plan.text({10, 20}, "virtual (M)", {230, 230, 230, 255});
    const auto& corners = settings_.space;
    glm::dvec2 plo(INFINITY), phi(-INFINITY);
    for (const glm::dvec2& c : corners) plo = glm::min(plo, c), phi = glm::max(phi, c);
    PlanCanvas room(plo - 0.5, phi + 0.5, height);
    for (size_t f = 0; f < navmesh_->faceCount(); ++f) {
        const auto q = navmesh_->faceVertices(int(f));
        room.polygon({foldedVertices_[q[0]], foldedVertices_[q[1]], foldedVertices_[q[2]], foldedVertices_[q[3]]}, {70, 110, 160, 120});
    }
    room.polygon({corners.begin(), corners.end()}, {255, 255, 255, 255}, 2);
    room.disc(physicalPosition, 5, {255, 80, 60, 255});
    room.text({10, 20}, "physical (P)", {230, 230, 230, 255});
    ImageRGBA8 a = plan.image(), b = room.image();
    // Equal heights for side by side: crop or pad the shorter one.
    auto fit = [&](const ImageRGBA8& in) {
        ImageRGBA8 out(in.width, height);
        for (int y = 0; y < std::min(height, in.height); ++y) std::copy(in.at(0, y), in.at(0, y) + 4 * in.width, out.at(0, y));
        return out;
    };
    const ImageRGBA8 fa = fit(a), fb = fit(b);
    return sideBySide({&fa, &fb});
}

ImageRGBA8 sideBySide(const std::vector<const ImageRGBA8*>& images) {
    int width = 0, height = 0;
    for (const ImageRGBA8* i : images) width += i->width, height = std::max(height, i->height);
    ImageRGBA8 out(width, height);
    int x0 = 0;
    for (const ImageRGBA8* i : images) {
        for (int y = 0; y < i->height; ++y) std::copy(i->at(0, y), i->at(0, y) + 4 * i->width, out.at(x0, y));
        x0 += i->width;
    }
    return out;
}

}  // namespace foldvr::services
