#pragma once
// Draws a SceneGpu unlit (base colour x texture) with linear depth, into an offscreen target that is read back, or
// into whatever framebuffer is bound (the editor's window). Every call sets the GL state it needs and restores it.
#include <array>
#include <memory>

#include "foldvr/core/scene/camera.h"
#include "foldvr/core/scene/image.h"
#include "foldvr/core/scene/view_source.h"
#include "foldvr/render/gl_handles.h"
#include "foldvr/render/scene_gpu.h"
#include "foldvr/render/shader_program.h"

namespace foldvr {

// A rendered view (core's RenderedView: colour RGBA8 with alpha 0 where nothing was drawn, linear depth in metres,
// 0 where nothing was drawn, row 0 at the top).
using RenderedFrame = RenderedView;

// An offscreen colour + linear-depth + depth-buffer framebuffer of a fixed size.
class RenderTarget {
public:
    RenderTarget(int width, int height);
    int width() const { return width_; }
    int height() const { return height_; }
    unsigned framebuffer() const { return fbo_.get(); }
    unsigned colourTexture() const { return colour_.get(); }
    unsigned faceIdTexture() const { return faceIds_.get(); }  // GL_R32UI, 0 where no face
    void clear() const;
    RenderedFrame read() const;

private:
    int width_, height_;
    gl::Framebuffer fbo_;
    gl::Texture colour_, depth_, faceIds_;
    gl::Renderbuffer depthStencil_;
};

class SceneRenderer {
public:
    SceneRenderer();  // requires a current GL 4.5 context; compiles shaders/scene.{vert,frag}

    // Draws into the currently bound framebuffer with the current viewport. Detail::Coarse and Coarser draw each
    // cluster's largest triangles only (DrawCluster::coarseIndexCount, SceneGpu::kCoarseAreas), for views that are
    // replaced a frame later.
    enum class Detail { Full, Coarse, Coarser };
    void draw(const SceneGpu& scene, const ViewTransform& view, Detail detail = Detail::Full) const;
    // Clears `target`, draws into it and reads it back.
    RenderedFrame render(const SceneGpu& scene, const ViewTransform& view, RenderTarget& target) const;
    RenderedFrame render(const SceneGpu& scene, const ViewTransform& view, int width, int height) const;
    // The six faces of a cube map around `eye` (order +X, -X, +Y, -Y, +Z, -Z; see camera.h).
    std::array<RenderedFrame, 6> renderCube(const SceneGpu& scene, glm::dvec3 eye, int size, double nearPlane = 0.05,
                                            double farPlane = 1000.0) const;

    // Triangles the last draw() (or render()) submitted (clusters that passed frustum culling).
    size_t lastDrawnTriangles() const { return drawnTriangles_; }

private:
    ShaderProgram program_;
    mutable size_t drawnTriangles_ = 0;  // statistics of the last draw
};

}  // namespace foldvr
