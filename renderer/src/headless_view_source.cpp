// The headless bake's view source (headless_view_source.h).
#include "foldvr/render/headless_view_source.h"

#include "foldvr/render/gl_context.h"
#include "foldvr/render/scene_gpu.h"
#include "foldvr/render/scene_renderer.h"
#include "foldvr/render/scene_view_source.h"

namespace foldvr {
namespace {

// Members in creation order: the context first, so the GL objects after it are made, and destroyed, while it is
// current.
class HeadlessViewSource final : public ViewSource {
public:
    explicit HeadlessViewSource(const Scene& scene) : gl_(createHeadlessContext()), gpu_(scene), source_(gpu_, renderer_) {}
    RenderedView render(const ViewTransform& view, int width, int height) override { return source_.render(view, width, height); }

private:
    std::unique_ptr<GlContext> gl_;
    SceneGpu gpu_;
    SceneRenderer renderer_;
    SceneViewSource source_;
};

}  // namespace

std::unique_ptr<ViewSource> makeHeadlessViewSource(const Scene& scene) { return std::make_unique<HeadlessViewSource>(scene); }

BakeOptions headlessBake(bool force) {
    BakeOptions options;
    options.force = force;
    options.viewSources = makeHeadlessViewSource;
    return options;
}

}  // namespace foldvr
