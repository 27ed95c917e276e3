#include "foldvr/render/redirected_renderer.h"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <utility>

#include <epoxy/gl.h>
#include <glm/common.hpp>

#include "foldvr/runtime/errors.h"
#include "frustum.h"
#include "gl_state_guard.h"
#include "material_binding.h"

namespace foldvr {
namespace {

constexpr GLuint kFeatureUnit = 1;  // unit 0 is scene.frag's base colour texture
constexpr int kFeatureLayers = 1;

// TB as one RGBA32F layer (layout in redirect.vert): density and p_max. p'_max and J travel per vertex copy
// (RedirectedVertex), so FeatureBuffer::localMaxMapped / jacobian are not uploaded. An empty buffer becomes one
// texel of density 0, so the shader's fetch stays defined and refinement leaves p' unchanged.
std::vector<float> packFeatureBuffer(const FeatureBuffer& tb, int& width, int& height) {
    const bool empty = tb.width <= 0 || tb.height <= 0;
    width = empty ? 1 : tb.width;
    height = empty ? 1 : tb.height;
    const size_t texels = size_t(width) * size_t(height);
    if (!empty) {
        FOLDVR_CHECK(tb.density.size() == texels && tb.localMax.size() == texels,
                     "feature buffer arrays do not match its size");
    }
    std::vector<float> data(texels * 4 * kFeatureLayers, 0.0f);
    for (size_t i = 0; i < texels && !empty; ++i) {
        float* layer0 = &data[i * 4];
        layer0[0] = tb.density[i];
        layer0[1] = tb.localMax[i].x;
        layer0[2] = tb.localMax[i].y;
    }
    return data;
}

gl::Texture createFeatureTexture(int width, int height) {
    unsigned name = 0;
    glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &name);
    gl::Texture texture(name);
    glTextureStorage3D(name, 1, GL_RGBA32F, width, height, kFeatureLayers);
    // texelFetch ignores filtering, but an incomplete (mipmapped-filter) texture would read as zero.
    glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return texture;
}

void writeFeatureTexture(unsigned name, int width, int height, const std::vector<float>& data) {
    GLint unpackAlignment = 4;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &unpackAlignment);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTextureSubImage3D(name, 0, 0, 0, 0, width, height, kFeatureLayers, GL_RGBA, GL_FLOAT, data.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, unpackAlignment);
}

// The texture-array binding of kFeatureUnit, put back at scope exit (GlStateGuard covers unit 0 only).
class FeatureUnitGuard {
public:
    FeatureUnitGuard() {
        glGetIntegeri_v(GL_TEXTURE_BINDING_2D_ARRAY, kFeatureUnit, &previous_);
    }
    ~FeatureUnitGuard() { glBindTextureUnit(kFeatureUnit, GLuint(previous_)); }

private:
    GLint previous_ = 0;
};

bool batchVisible(const RedirectedBatch& batch, const std::vector<int>& visibleQuads) {
    return visibleQuads.empty() || std::binary_search(visibleQuads.begin(), visibleQuads.end(), batch.homeQuad);
}

}  // namespace

RedirectedRenderer::RedirectedRenderer(const SceneGpu& sceneGpu, const RedirectedScene& redirected)
    : sceneGpu_(sceneGpu), batches_(redirected.batches), vertexCount_(redirected.vertices.size()),
      program_("redirect.vert", "scene.frag"), markShown_("shown_faces.comp") {
    const int rangeCount = int(sceneGpu.scene().ranges.size());
    for (const RedirectedBatch& b : batches_) {
        FOLDVR_CHECK(size_t(b.firstVertex) + b.vertexCount <= vertexCount_, "redirected batch past the vertices");
        FOLDVR_CHECK(b.range >= 0 && b.range < rangeCount, "redirected batch names no scene range");
        glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
        for (std::uint32_t v = b.firstVertex; v < b.firstVertex + b.vertexCount; ++v)
            lo = glm::min(lo, redirected.vertices[v].position), hi = glm::max(hi, redirected.vertices[v].position);
        batchBounds_.emplace_back(lo, hi);
    }
    setFeatureBuffer(redirected.featureBuffer);

    unsigned name = 0;
    glCreateBuffers(1, &name);
    vertices_ = gl::Buffer(name);
    // A zero-size store is invalid for some drivers' mapping paths; one vertex's worth keeps it well-formed.
    const size_t bytes = std::max<size_t>(1, redirected.vertices.size()) * sizeof(RedirectedVertex);
    glNamedBufferStorage(name, GLsizeiptr(bytes), redirected.vertices.empty() ? nullptr : redirected.vertices.data(), 0);

    // The shown-faces gate (redirect.vert): the scene triangle of each redirected one, and a flag per scene
    // triangle. By scene triangle, as the visitor metrics count, not by piece of the tessellation: where M bends,
    // the redirected frame shows other pieces of the walls the conventional one shows, and gating pieces would
    // replace them by fog (docs/method.md "Which faces a pixel shows"). One element at least, as for the vertices; a
    // scene built without them (tests of the map alone): each triangle is its own.
    std::vector<std::uint32_t> source = redirected.sourceTriangle;
    if (source.empty())
        for (size_t t = 0; t < vertexCount_ / 3; ++t) source.push_back(std::uint32_t(t));
    FOLDVR_CHECK(source.size() * 3 == vertexCount_, "redirected scene: source triangles do not match the vertices");
    for (const std::uint32_t t : source) sceneTriangles_ = std::max<size_t>(sceneTriangles_, size_t(t) + 1);
    glCreateBuffers(1, &name);
    sourceTriangle_ = gl::Buffer(name);
    glNamedBufferStorage(name, GLsizeiptr(std::max<size_t>(1, source.size()) * sizeof(std::uint32_t)), source.empty() ? nullptr : source.data(), 0);
    glCreateBuffers(1, &name);
    shownTriangle_ = gl::Buffer(name);
    glNamedBufferStorage(name, GLsizeiptr(std::max<size_t>(1, sceneTriangles_) * sizeof(std::uint32_t)), nullptr, GL_DYNAMIC_STORAGE_BIT);
    // Homes chosen per frame (docs/method.md "Homes chosen per frame"): every copy is drawn until placeUser chooses.
    homeChoices_ = redirected.homeChoices;

    glCreateVertexArrays(1, &name);
    vao_ = gl::VertexArray(name);
    glVertexArrayVertexBuffer(name, 0, vertices_.get(), 0, sizeof(RedirectedVertex));
    const struct { GLuint location; GLint size; size_t offset; } attributes[] = {
        {0, 3, offsetof(RedirectedVertex, position)},
        {1, 2, offsetof(RedirectedVertex, mapped)},
        {2, 2, offsetof(RedirectedVertex, uv)},
        {3, 2, offsetof(RedirectedVertex, localMaxMapped)},
        {4, 4, offsetof(RedirectedVertex, jacobian)},
        {5, 2, offsetof(RedirectedVertex, homeST)},
        {6, 1, offsetof(RedirectedVertex, offMesh)},
    };
    for (const auto& a : attributes) {
        glEnableVertexArrayAttrib(name, a.location);
        glVertexArrayAttribFormat(name, a.location, a.size, GL_FLOAT, GL_FALSE, GLuint(a.offset));
        glVertexArrayAttribBinding(name, a.location, 0);
    }
}

void RedirectedRenderer::setFeatureBuffer(const FeatureBuffer& tb) {
    FOLDVR_CHECK(tb.texelSize > 0.0, "feature buffer texel size must be positive");
    int width = 1, height = 1;
    const std::vector<float> data = packFeatureBuffer(tb, width, height);
    // Same size as the last one (a per-frame window away from the buffer's border): rewrite the texels in place.
    if (!featureBuffer_.get() || width != width_ || height != height_) featureBuffer_ = createFeatureTexture(width, height);
    writeFeatureTexture(featureBuffer_.get(), width, height, data);
    width_ = width, height_ = height;
    origin_ = tb.origin;
    offset_ = tb.offset;
    texelSize_ = tb.texelSize;
}

void RedirectedRenderer::setFog(std::vector<glm::vec4> cornerDistances, FogBand band, float grey) {
    fogCorners_ = std::move(cornerDistances);
    fogBand_ = band;
    fogGrey_ = grey;
}

std::vector<int> RedirectedRenderer::placeUser(const QuadMesh& mesh, int quad, glm::dvec2 virtualPosition,
                                              const RenderParameters& parameters, const FogBand& band) {
    const int start = std::max(quad, 0);
    const double radius = parameters.geodesicRadius;
    const bool fog = band.end > band.start, choose = homeChoices_.groups() > 0 && parameters.homesPerFrame;
    // One Dijkstra for both: to twice the radius, as the fog needs (fogCornerDistancesAround).
    const std::vector<double> vertexDistances =
        fog || choose ? geodesicVertexDistances(mesh, start, virtualPosition, 2.0 * radius) : std::vector<double>{};
    setFog(fog ? fogCornerDistances(mesh, vertexDistances, band.end) : std::vector<glm::vec4>{}, band, float(parameters.fogGrey));
    if (homeChoices_.groups() > 0) {
        // Off (evaluate's row of the paper's rendering on a scene built with the choices): the fixed homes.
        std::vector<std::uint32_t> bits;
        if (choose)
            chooseHomes(homeChoices_, homeDistances(mesh, vertexDistances, radius), vertexCount_ / 3, bits);
        else
            fixedHomes(homeChoices_, vertexCount_ / 3, bits);
        // The index list is rebuilt only when a choice changed (or the visible quads: updateIndices).
        if (bits != drawnBits_) {
            drawnBits_ = std::move(bits);
            indicesStale_ = true;
        }
    }
    return quadsWithinGeodesicRadius(mesh, start, virtualPosition, radius);
}

void RedirectedRenderer::setUniforms(const ViewTransform& camera, const RenderParameters& parameters, bool unmapped,
                                     bool shownOnly) const {
    const unsigned id = program_.id();
    program_.set("uView", glm::mat4(camera.view));
    program_.set("uProjection", glm::mat4(camera.projection));
    glProgramUniform2f(id, program_.uniform("uFoldvrOrigin"), float(origin_.x), float(origin_.y));
    program_.set("uFoldvrTexelSize", float(texelSize_));
    glProgramUniform2i(id, program_.uniform("uFoldvrSize"), width_, height_);
    glProgramUniform2i(id, program_.uniform("uFoldvrOffset"), offset_.x, offset_.y);
    program_.set("uFoldvrEpsilon", float(parameters.epsilon));
    program_.set("uFoldvrSMax", float(parameters.sMax));
    program_.set("uRefinement", parameters.refinement ? 1 : 0);
    program_.set("uUnmapped", unmapped ? 1 : 0);
    // The scene as it is keeps its own occlusion and every face: it is the conventional frame.
    program_.set("uFoldvrOcclusionAlongMesh", !unmapped && parameters.occlusionAlongMesh ? 1 : 0);
    program_.set("uFoldvrShownOnly", shownOnly ? 1 : 0);
    program_.set("uFoldvrOcclusionSlack", occlusionSlack_);
    program_.set("uFoldvrFogStart", float(fogBand_.start));
    program_.set("uFoldvrFogEnd", fogCorners_.empty() ? float(fogBand_.start) : float(fogBand_.end));
    program_.set("uFoldvrCornerDistances", glm::vec4(0.0f));
    glProgramUniform3f(id, program_.uniform("uFogColour"), fogGrey_, fogGrey_, fogGrey_);
    glBindTextureUnit(kFeatureUnit, featureBuffer_.get());
}

// The range's material, exactly as SceneRenderer::draw binds it (same fragment shader, same uniforms).
void RedirectedRenderer::bindRange(int rangeIndex) const { bindSceneMaterial(program_, sceneGpu_, rangeIndex); }

void RedirectedRenderer::updateIndices(const std::vector<int>& visibleQuads) const {
    if (!indicesStale_ && visibleQuads == indexedQuads_) return;
    indices_.clear();
    batchIndices_.assign(batches_.size(), {0, 0});
    for (size_t b = 0; b < batches_.size(); ++b) {
        const RedirectedBatch& batch = batches_[b];
        if (batch.vertexCount == 0 || !batchVisible(batch, visibleQuads)) continue;
        batchIndices_[b].first = indices_.size();
        for (std::uint32_t v = batch.firstVertex; v < batch.firstVertex + batch.vertexCount; v += 3) {
            const std::uint32_t t = v / 3;
            if (((drawnBits_[t / 32] >> (t % 32)) & 1u) == 0) continue;
            indices_.insert(indices_.end(), {v, v + 1, v + 2});
        }
        batchIndices_[b].second = indices_.size() - batchIndices_[b].first;
    }
    if (indices_.size() > indexCapacity_ || !indexBuffer_.get()) {
        indexCapacity_ = std::max<size_t>(indices_.size(), 3);
        unsigned name = 0;
        glCreateBuffers(1, &name);
        indexBuffer_ = gl::Buffer(name);
        glNamedBufferStorage(name, GLsizeiptr(indexCapacity_ * sizeof(std::uint32_t)), nullptr, GL_DYNAMIC_STORAGE_BIT);
        glVertexArrayElementBuffer(vao_.get(), name);
    }
    if (!indices_.empty())
        glNamedBufferSubData(indexBuffer_.get(), 0, GLsizeiptr(indices_.size() * sizeof(std::uint32_t)), indices_.data());
    indexedQuads_ = visibleQuads;
    indicesStale_ = false;
}

void RedirectedRenderer::drawBatches(const std::vector<int>& visibleQuads, const glm::mat4* unmappedViewProjection) const {
    const bool indexed = !drawnBits_.empty();
    if (indexed) updateIndices(visibleQuads);
    glBindVertexArray(vao_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, sourceTriangle_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, shownTriangle_.get());
    int boundRange = -1;
    drawnTriangles_ = 0;
    for (size_t b = 0; b < batches_.size(); ++b) {
        const RedirectedBatch& batch = batches_[b];
        if (batch.vertexCount == 0 || !batchVisible(batch, visibleQuads)) continue;
        if (indexed && batchIndices_[b].second == 0) continue;
        // Unmapped, a batch is where its box is: one out of view draws nothing (on llvmpipe its vertex program
        // was most of an unmapped frame of every face, as the rigid view's scored frames draw).
        if (unmappedViewProjection && !boxMayBeVisible(*unmappedViewProjection, batchBounds_[b].first, batchBounds_[b].second)) continue;
        drawnTriangles_ += indexed ? batchIndices_[b].second / 3 : batch.vertexCount / 3;
        if (batch.range != boundRange) {
            bindRange(batch.range);
            boundRange = batch.range;
        }
        if (!fogCorners_.empty() && size_t(batch.homeQuad) < fogCorners_.size())
            program_.set("uFoldvrCornerDistances", fogCorners_[size_t(batch.homeQuad)]);
        if (indexed)
            glDrawElements(GL_TRIANGLES, GLsizei(batchIndices_[b].second), GL_UNSIGNED_INT,
                           reinterpret_cast<const void*>(batchIndices_[b].first * sizeof(std::uint32_t)));
        else
            glDrawArrays(GL_TRIANGLES, GLint(batch.firstVertex), GLsizei(batch.vertexCount));
    }
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, 0);
    glBindTextureUnit(0, 0);
}

void RedirectedRenderer::markShownTriangles(const std::vector<int>& visibleQuads, const RenderParameters& parameters) const {
    GLint viewport[4] = {};
    glGetIntegerv(GL_VIEWPORT, viewport);
    const int width = std::max(1, int(viewport[2])), height = std::max(1, int(viewport[3]));
    if (!shownTarget_ || shownTarget_->width() != width || shownTarget_->height() != height)
        shownTarget_ = std::make_unique<RenderTarget>(width, height);
    {
        GlStateGuard guard;
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, shownTarget_->framebuffer());
        glViewport(0, 0, width, height);
        shownTarget_->clear();
        setUniforms(*conventionalCamera_, parameters, true, false);
        const glm::mat4 viewProjection(conventionalCamera_->projection * conventionalCamera_->view);
        drawBatches(visibleQuads, &viewProjection);
    }
    const GLuint zero = 0;
    glClearNamedBufferData(shownTriangle_.get(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    // The face ids (framebuffer writes) and the cleared flags reach the compute pass in command order; its own writes
    // (shader storage, incoherent) need the barrier after it before the vertex pass reads them.
    glUseProgram(markShown_.id());
    glBindImageTexture(0, shownTarget_->faceIdTexture(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32UI);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, sourceTriangle_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, shownTriangle_.get());
    glDispatchCompute(GLuint((width + 7) / 8), GLuint((height + 7) / 8), 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32UI);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, 0);
}

void RedirectedRenderer::draw(const ViewTransform& physicalCamera, const std::vector<int>& visibleQuads,
                              const RenderParameters& parameters) const {
    GlStateGuard guard;
    FeatureUnitGuard featureUnit;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);  // as SceneRenderer: mixed windings, single-sided walls seen from both sides
    glDisable(GL_BLEND);
    glUseProgram(program_.id());
    const bool shownOnly = !unmapped_ && parameters.shownFacesOnly && conventionalCamera_;
    if (shownOnly) {
        markShownTriangles(visibleQuads, parameters);
        glUseProgram(program_.id());
    }
    setUniforms(physicalCamera, parameters, unmapped_, shownOnly);
    const glm::mat4 viewProjection(physicalCamera.projection * physicalCamera.view);
    drawBatches(visibleQuads, unmapped_ ? &viewProjection : nullptr);
}

RenderedFrame RedirectedRenderer::render(const ViewTransform& physicalCamera, const std::vector<int>& visibleQuads,
                                         const RenderParameters& parameters, RenderTarget& target) const {
    GlStateGuard guard;
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer());
    glViewport(0, 0, target.width(), target.height());
    target.clear();
    draw(physicalCamera, visibleQuads, parameters);
    return target.read();
}

RenderedFrame RedirectedRenderer::render(const ViewTransform& physicalCamera, const std::vector<int>& visibleQuads,
                                         const RenderParameters& parameters, int width, int height) const {
    RenderTarget target(width, height);
    return render(physicalCamera, visibleQuads, parameters, target);
}

std::vector<glm::vec3> RedirectedRenderer::capturePositions(const RenderParameters& parameters) const {
    std::vector<glm::vec3> positions(vertexCount_);
    // Whole triangles only: transform feedback in GL_TRIANGLES mode drops a trailing partial one.
    const size_t count = vertexCount_ - vertexCount_ % 3;
    if (count == 0) return positions;
    GlStateGuard guard;
    FeatureUnitGuard featureUnit;
    GLint previousFeedback = 0;
    glGetIntegerv(GL_TRANSFORM_FEEDBACK_BINDING, &previousFeedback);
    const GLboolean discardWas = glIsEnabled(GL_RASTERIZER_DISCARD);

    unsigned name = 0;
    glCreateBuffers(1, &name);
    const gl::Buffer capture(name);
    glNamedBufferStorage(name, GLsizeiptr(count * sizeof(glm::vec3)), nullptr, 0);
    const GLuint captureBuffer = name;
    GLuint feedback = 0;  // gl_handles.h has no transform-feedback owner; deleted below
    glCreateTransformFeedbacks(1, &feedback);
    glTransformFeedbackBufferBase(feedback, 0, captureBuffer);

    // Draws need a complete framebuffer even with rasterizer discard, and a headless context's default one is
    // not: an attachment-less 1 x 1 framebuffer is complete and costs nothing.
    glCreateFramebuffers(1, &name);
    const gl::Framebuffer empty(name);
    glNamedFramebufferParameteri(name, GL_FRAMEBUFFER_DEFAULT_WIDTH, 1);
    glNamedFramebufferParameteri(name, GL_FRAMEBUFFER_DEFAULT_HEIGHT, 1);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, name);

    glUseProgram(program_.id());
    setUniforms(ViewTransform{}, parameters, unmapped_, false);
    glBindVertexArray(vao_.get());
    glEnable(GL_RASTERIZER_DISCARD);  // positions only: no fragments
    glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, feedback);
    glBeginTransformFeedback(GL_TRIANGLES);
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(count));
    glEndTransformFeedback();
    glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, GLuint(previousFeedback));
    discardWas ? glEnable(GL_RASTERIZER_DISCARD) : glDisable(GL_RASTERIZER_DISCARD);
    glDeleteTransformFeedbacks(1, &feedback);

    glGetNamedBufferSubData(captureBuffer, 0, GLsizeiptr(count * sizeof(glm::vec3)), positions.data());
    return positions;
}

}  // namespace foldvr
