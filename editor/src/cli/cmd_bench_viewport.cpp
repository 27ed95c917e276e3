// foldvr bench viewport PROJECT: the editor's 3D viewport cost on a scene, at full resolution and detail (the camera
// at rest) against the half resolution and coarse detail it draws while the camera moves (SceneViewport), from the
// editor's opening orbit and from eye height along the navigation mesh, with the triangles drawn.
#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "cli/commands.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/project/project_geometry.h"
#include "foldvr/core/scene/camera.h"
#include "foldvr/render/gl_context.h"
#include "foldvr/render/scene_renderer.h"

namespace foldvr::cli {
namespace {

struct Timing {
    double milliseconds = 0.0, triangles = 0.0;
};

// Draws `cameras` into a target of width x height, each once to warm up and then timed to the GPU's end (glFinish).
Timing timeViews(const SceneRenderer& renderer, const SceneGpu& gpu, const std::vector<PerspectiveCamera>& cameras, int width,
                 int height, SceneRenderer::Detail detail) {
    RenderTarget target(width, height);
    Timing t;
    for (const PerspectiveCamera& c : cameras) {
        const ViewTransform view = c.transform(double(width) / height);
        glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer());
        glViewport(0, 0, width, height);
        target.clear();
        renderer.draw(gpu, view, detail);
        glFinish();
        const auto start = std::chrono::steady_clock::now();
        target.clear();
        renderer.draw(gpu, view, detail);
        glFinish();
        t.milliseconds += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        t.triangles += double(renderer.lastDrawnTriangles());
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    t.milliseconds /= double(std::max<size_t>(1, cameras.size()));
    t.triangles /= double(std::max<size_t>(1, cameras.size()));
    return t;
}

}  // namespace

int runBenchViewport(const std::string& projectPath, size_t views, int width, int height) {
    const Project project = loadProject(projectPath);
    ConsoleContext context;
    const ProjectGeometry geometry = loadProjectGeometry(project, context);
    const Scene& scene = geometry.scene;
    const NavMesh& navmesh = geometry.navmesh;
    auto gl = createHeadlessContext();
    const SceneGpu gpu(scene);
    const SceneRenderer renderer;
    glm::dvec2 lo, hi;
    navmesh.bounds(lo, hi);
    const glm::dvec2 centre = (lo + hi) * 0.5;
    // The editor's opening orbit (editor_app.cpp: 1.2 x the mesh's extent, pitch -35 degrees), turned about the mesh.
    std::vector<PerspectiveCamera> orbit, eye;
    for (size_t i = 0; i < views; ++i) {
        PerspectiveCamera c;
        c.yawDegrees = 30.0 + 360.0 * double(i) / double(views);
        c.pitchDegrees = -35.0;
        c.fovYDegrees = 60.0;
        c.eye = glm::dvec3(centre.x, navmesh.floorHeight(), centre.y) - c.forward() * (1.2 * std::max(hi.x - lo.x, hi.y - lo.y));
        orbit.push_back(c);
        // Flying through the rooms at eye height: quads spread over the mesh, looking in turning directions.
        const size_t f = i * navmesh.faceCount() / views;
        const auto q = navmesh.faceVertices(int(f));
        const glm::dvec2 p = 0.25 * (navmesh.vertex(q[0]) + navmesh.vertex(q[1]) + navmesh.vertex(q[2]) + navmesh.vertex(q[3]));
        PerspectiveCamera e;
        e.yawDegrees = 360.0 * double(i) / double(views);
        e.fovYDegrees = 60.0;
        e.eye = glm::dvec3(p.x, navmesh.floorHeight() + project.bake.eyeHeight, p.y);
        eye.push_back(e);
    }
    std::printf("bench viewport: %s\n  %zu triangles; OpenGL: %s\n", project.file.c_str(), scene.triangleCount(),
                GlContext::describeCurrent().c_str());
    for (const auto& [name, cameras] : {std::pair{"orbit", &orbit}, std::pair{"eye height", &eye}}) {
        const Timing full = timeViews(renderer, gpu, *cameras, width, height, SceneRenderer::Detail::Full);
        const Timing coarse = timeViews(renderer, gpu, *cameras, width / 2, height / 2, SceneRenderer::Detail::Coarse);
        const Timing coarser = timeViews(renderer, gpu, *cameras, width / 2, height / 2, SceneRenderer::Detail::Coarser);
        std::printf("  %-10s at rest %dx%d %6.1f ms (%.0f triangles after culling); moving %dx%d: coarse %6.1f ms (%.0f "
                    "triangles, ratio %.2f), coarser %6.1f ms (%.0f, %.2f)\n",
                    name, width, height, full.milliseconds, full.triangles, width / 2, height / 2, coarse.milliseconds,
                    coarse.triangles, coarse.milliseconds / std::max(1e-9, full.milliseconds), coarser.milliseconds,
                    coarser.triangles, coarser.milliseconds / std::max(1e-9, full.milliseconds));
    }
    return 0;
}

}  // namespace foldvr::cli
