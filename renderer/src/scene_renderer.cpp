#include "foldvr/render/scene_renderer.h"

#include "frustum.h"
#include "gl_state_guard.h"
#include "material_binding.h"

#include <epoxy/gl.h>

namespace foldvr {

SceneRenderer::SceneRenderer() : program_("scene.vert", "scene.frag") {}

void SceneRenderer::draw(const SceneGpu& gpu, const ViewTransform& view, Detail detail) const {
    GlStateGuard guard;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    // Scenes from game maps mix windings and single-sided walls seen from either side: draw both faces.
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glUseProgram(program_.id());
    program_.set("uView", glm::mat4(view.view));
    program_.set("uProjection", glm::mat4(view.projection));
    glBindVertexArray(gpu.vertexArray());
    const glm::mat4 viewProjection(view.projection * view.view);
    int boundRange = -1;
    drawnTriangles_ = 0;
    for (const DrawCluster& cluster : gpu.clusters()) {
        if (!boxMayBeVisible(viewProjection, cluster.lo, cluster.hi)) continue;
        const std::uint32_t count = detail == Detail::Coarse     ? cluster.coarseIndexCount[0]
                                    : detail == Detail::Coarser ? cluster.coarseIndexCount[1]
                                                                : cluster.indexCount;
        drawnTriangles_ += count / 3;
        if (cluster.range != boundRange) {
            bindSceneMaterial(program_, gpu, cluster.range);
            boundRange = cluster.range;
        }
        glDrawElements(GL_TRIANGLES, GLsizei(count), GL_UNSIGNED_INT,
                       reinterpret_cast<const void*>(size_t(cluster.firstIndex) * sizeof(std::uint32_t)));
    }
    glBindTextureUnit(0, 0);
}

RenderedFrame SceneRenderer::render(const SceneGpu& gpu, const ViewTransform& view, RenderTarget& target) const {
    GlStateGuard guard;
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer());
    glViewport(0, 0, target.width(), target.height());
    target.clear();
    draw(gpu, view);
    return target.read();
}

RenderedFrame SceneRenderer::render(const SceneGpu& gpu, const ViewTransform& view, int width, int height) const {
    RenderTarget target(width, height);
    return render(gpu, view, target);
}

std::array<RenderedFrame, 6> SceneRenderer::renderCube(const SceneGpu& gpu, glm::dvec3 eye, int size, double nearPlane,
                                                       double farPlane) const {
    RenderTarget target(size, size);
    std::array<RenderedFrame, 6> faces;
    const auto views = cubeMapFaces(eye, nearPlane, farPlane);
    for (int f = 0; f < 6; ++f) faces[f] = render(gpu, views[f], target);
    return faces;
}

}  // namespace foldvr
