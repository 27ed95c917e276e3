#pragma once
// Draws a RedirectedScene (Step 3, paper Alg. 3) from the user's physical camera: shaders/redirect.vert moves every
// vertex to its physical position (global Bezier step baked per vertex + the per-frame detail-preserving step
// guided by the feature buffer TB), shaders/scene.frag colours it like SceneRenderer. Every call sets the GL state
// it needs and restores it.
#include <memory>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "foldvr/core/project/parameters.h"
#include "foldvr/core/redirection/redirection.h"
#include "foldvr/core/scene/camera.h"
#include "foldvr/render/gl_handles.h"
#include "foldvr/render/scene_gpu.h"
#include "foldvr/render/scene_renderer.h"
#include "foldvr/render/shader_program.h"
#include "foldvr/runtime/geodesic_quads.h"

namespace foldvr {

class RedirectedRenderer {
public:
    // Uploads the vertices (with their per-copy p'_max and J as attributes 3 and 4) and TB's density and p_max
    // (requires a current GL 4.5 context). `sceneGpu` supplies the materials and
    // textures of the ranges the batches name; it must outlive the renderer. `redirected` is copied.
    RedirectedRenderer(const SceneGpu& sceneGpu, const RedirectedScene& redirected);

    // Draws into the currently bound framebuffer with the current viewport the batches whose home quad is in
    // `visibleQuads` (ascending; empty = every batch).
    void draw(const ViewTransform& physicalCamera, const std::vector<int>& visibleQuads,
              const RenderParameters& parameters) const;
    // Clears `target`, draws into it and reads it back.
    RenderedFrame render(const ViewTransform& physicalCamera, const std::vector<int>& visibleQuads,
                         const RenderParameters& parameters, RenderTarget& target) const;
    RenderedFrame render(const ViewTransform& physicalCamera, const std::vector<int>& visibleQuads,
                         const RenderParameters& parameters, int width, int height) const;

    // The physical world position the vertex program gives every vertex, in RedirectedScene::vertices order
    // (transform feedback of redirect.vert's vPhysical): compares the shader with the CPU reference.
    std::vector<glm::vec3> capturePositions(const RenderParameters& parameters) const;

    size_t vertexCount() const { return vertexCount_; }

    // Replaces TB (the per-frame window around the user, featureBufferAround, or any other buffer on the same
    // grid): re-uploads density and p_max, in place when the size is unchanged. The vertices' p'_max and J stay.
    void setFeatureBuffer(const FeatureBuffer& tb);
    // The fog of the next draws (docs/method.md "Draw radius and fog"): per quad of M, the distances along M of its
    // corners this frame (fogCornerDistances; empty: no fog), the band and the fog's grey level.
    void setFog(std::vector<glm::vec4> cornerDistances, FogBand band, float grey);
    // The user's place on M for the next draws: the fog around `virtualPosition` in `quad` (with `band`, from
    // fogBand, and parameters.fogGrey) and the home each face with several is drawn from (chooseHomes; with
    // parameters.homesPerFrame off, its fixed homes); returns the quads whose faces are drawn, those within the
    // geodesic radius.
    std::vector<int> placeUser(const QuadMesh& mesh, int quad, glm::dvec2 virtualPosition, const RenderParameters& parameters,
                               const FogBand& band);
    // The slack of the occlusion along M (foldvrOcclusionDepth in shaders/redirect_map.glsl): medianQuadDiagonal
    // of M. 0 until set.
    void setOcclusionSlack(float metres) { occlusionSlack_ = metres; }
    // On: the next draws put every vertex at its virtual position (the conventional frame of the faces drawn, with
    // the same fog), for the visitor metrics. Off (the default): the redirected frame.
    void setUnmapped(bool unmapped) { unmapped_ = unmapped; }
    // The virtual camera of this frame (the conventional frame's). With RenderParameters::shownFacesOnly, each
    // redirected draw first renders the faces unmapped from it into face ids at the viewport's size and draws only
    // the scene triangles seen there (docs/method.md "Which faces a pixel shows"); none set: every face is drawn.
    void setConventionalCamera(std::optional<ViewTransform> camera) { conventionalCamera_ = std::move(camera); }
    // Triangles the last draw() (or render()) submitted.
    size_t lastDrawnTriangles() const { return drawnTriangles_; }

private:
    void setUniforms(const ViewTransform& camera, const RenderParameters& parameters, bool unmapped, bool shownOnly) const;
    void bindRange(int range) const;
    // `unmappedViewProjection`: the draw puts vertices where they are in the scene, so batches whose box lies
    // outside this frustum are skipped (they would change no pixel); null: every visible batch is drawn.
    void drawBatches(const std::vector<int>& visibleQuads, const glm::mat4* unmappedViewProjection = nullptr) const;
    // Fills shownTriangle_ from the conventional camera's face ids, at the current viewport's size.
    void markShownTriangles(const std::vector<int>& visibleQuads, const RenderParameters& parameters) const;

    const SceneGpu& sceneGpu_;
    std::vector<RedirectedBatch> batches_;
    std::vector<std::pair<glm::vec3, glm::vec3>> batchBounds_;  // per batch: its vertices' box in the scene
    size_t vertexCount_ = 0;
    std::vector<glm::vec4> fogCorners_;
    FogBand fogBand_;
    float fogGrey_ = 0.0f;
    float occlusionSlack_ = 0.0f;
    bool unmapped_ = false;
    std::optional<ViewTransform> conventionalCamera_;
    glm::dvec2 origin_{0.0};
    glm::ivec2 offset_{0};
    mutable size_t drawnTriangles_ = 0;  // statistics of the last draw
    double texelSize_ = 1.0;
    int width_ = 1, height_ = 1;
    ShaderProgram program_;
    gl::Buffer vertices_;
    gl::VertexArray vao_;
    gl::Texture featureBuffer_;  // GL_TEXTURE_2D_ARRAY, RGBA32F, 1 layer (see redirect.vert)
    ShaderProgram markShown_;    // shaders/shown_faces.comp
    gl::Buffer sourceTriangle_;  // per redirected triangle: its scene triangle (RedirectedScene::sourceTriangle)
    gl::Buffer shownTriangle_;   // per scene triangle: 1 where the conventional frame shows it
    HomeChoices homeChoices_;    // RedirectedScene::homeChoices
    // With home choices, the draws submit only the chosen copies: an index list per frame of the visible batches'
    // drawn triangles (on llvmpipe the vertex program of the unchosen copies, clipped, cost a third of the frame).
    std::vector<std::uint32_t> drawnBits_;               // one bit per redirected triangle (chooseHomes); empty: all
    mutable bool indicesStale_ = true;
    mutable std::vector<int> indexedQuads_;               // the visibleQuads the index list was built for
    mutable std::vector<std::uint32_t> indices_;
    mutable std::vector<std::pair<size_t, size_t>> batchIndices_;  // per batch: first index, count
    mutable gl::Buffer indexBuffer_;
    mutable size_t indexCapacity_ = 0;                    // indices the buffer holds room for
    void updateIndices(const std::vector<int>& visibleQuads) const;
    size_t sceneTriangles_ = 0;
    mutable std::unique_ptr<RenderTarget> shownTarget_;  // the conventional pass's face ids, resized with the viewport
};

}  // namespace foldvr
