#pragma once
// The PNG figures of report.html (cmd_evaluate_figures.cpp): feature layers on the floor plan, M and M' with the
// angle change per spring (Fig. 6), delta_g heat maps, conventional / with FG / without FG frames at the most and
// least feature-dense places (Fig. 7), refinement on / off (Fig. 8),
// and with the baselines: mass-spring FG / isometric / isometric FG frames at the same places (Fig. 9) and the S2C
// physical trajectory. Needs a current headless GL context.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "foldvr/core/evaluation/evaluate_project.h"
#include "foldvr/core/evaluation/evaluation.h"
#include "foldvr/core/evaluation/evaluation_report.h"
#include "foldvr/core/evaluation/steer_to_center.h"
#include "foldvr/core/features/feature_bake.h"
#include "foldvr/core/fold/mass_spring.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/redirection/redirection.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/scene.h"

namespace foldvr::cli {

// The redirected scenes the visitor scores were drawn with, kept for the figures' frames of the same foldings
// (building one takes seconds on a large scene), keyed by the folding's M' and masses, the map's only inputs.
class BuiltRedirectedScenes {
public:
    void keep(const Folding& folding, RedirectedScene scene) { scenes_[keyOf(folding)] = std::move(scene); }
    // The scene kept for this folding, taken out; none when it was not kept.
    std::optional<RedirectedScene> take(const Folding& folding);

private:
    static std::string keyOf(const Folding& folding);  // the positions' bytes: equal keys for equal maps only
    std::map<std::string, RedirectedScene> scenes_;
};

// Writes the figures into `dir` and returns them in report order; the foldings' redirected scenes are taken from
// `built` where it has them, else built.
std::vector<ReportFigure> writeEvaluationFigures(const EvaluationInputs& in, const std::string& dir, Context& context,
                                                 BuiltRedirectedScenes& built);

}  // namespace foldvr::cli
