#pragma once
// The View layers window (docs/editor.md "Layers"): the per-view layers of a viewpoint the designer picks, as the
// paper's Fig. 2 (colour, depth, geometric detail, salience, edges, lines and corners, combined f_v) for one cube
// face, from the same code as `foldvr bake --dump-views` (services/view_layers.h). The viewpoints, atlas and detail are
// built on a worker thread the first time; the chosen viewpoint is marked on the top view.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "foldvr/core/authoring/background_job.h"
#include "foldvr/core/features/feature_bake.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/project.h"
#include "foldvr/render/scene_renderer.h"
#include "gui/image_texture.h"

namespace foldvr::gui {

class ViewLayersPanel {
public:
    explicit ViewLayersPanel(Context& log) : log_(log) {}
    ~ViewLayersPanel();

    // `scene` and `gpu` are the document's and must outlive the panel.
    void draw(const Project& project, const Scene& scene, const SceneGpu& gpu, const RawPolygonMesh& mesh, bool meshValid,
              const SceneRenderer& renderer);
    // The viewpoint shown (top view x, z), when there is one.
    const glm::dvec3* viewpoint() const;

private:
    void inspect(const Scene& scene, const SceneGpu& gpu, const BakeParameters& parameters, const SceneRenderer& renderer);

    Context& log_;
    std::unique_ptr<NavMesh> navmesh_;
    std::unique_ptr<FeatureBaker> baker_;      // written by the worker, used here once it finished
    std::unique_ptr<BackgroundJob> preparing_;  // declared after baker_: joined before baker_ goes
    BakeParameters parameters_;
    int index_ = 0, face_ = 0, shownIndex_ = -1;
    std::vector<std::string> names_;
    std::array<std::vector<ImageTexture>, 6> faces_;
};

}  // namespace foldvr::gui
