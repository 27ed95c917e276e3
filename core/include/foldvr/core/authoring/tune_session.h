#pragma once
// The tune loop (docs/method.md "Tune and see"): a project's feature map and folding held in memory, brought up to
// an edited copy of the project by recomputing only what the edit reaches, each step from the current result:
//   weights w1-w6 or the blur   -> f recombined from the bake's kept terms, S_i, the guided run;
//   the sensitivity exponent a  -> the guided run;
//   any other fold setting, the room -> both runs;
//   the draw radius, the evaluation thresholds -> only the figures.
// Each solve starts from the run's current positions (moved into the new room), so a small change converges in a
// few Newton steps; the result is a local minimum near the earlier one, which `foldvr fold` (from M) need not give.
// The scene, the mesh and the layer settings are fixed for a session: changing them needs a bake (InputError).
#include <memory>
#include <string>

#include "foldvr/core/features/feature_bake.h"
#include "foldvr/core/fold/fold_stage.h"
#include "foldvr/core/project/project.h"

namespace foldvr {

class Context;

class TuneSession {
public:
    // Loads the scene's geometry, M, the atlas and the bake's kept terms (InputError naming feature_terms.bin when
    // they are missing or were made with other layer settings: run foldvr bake), combines f for the project's
    // weights and folds from M as `foldvr fold` does.
    TuneSession(const Project& project, Context& context);
    ~TuneSession();

    struct Update {
        bool recombined = false, sensitivity = false, guided = false, unguided = false;  // what was recomputed
        double combineSeconds = 0.0, sensitivitySeconds = 0.0, foldSeconds = 0.0, totalSeconds = 0.0;
    };
    // Brings the session up to `edited`. Progress and cancellation through `context`: a cancelled update throws
    // Cancelled and leaves the session as it was.
    Update retune(const Project& edited, Context& context);

    const Project& project() const { return project_; }
    const FoldStageResult& result() const { return result_; }
    const FeatureMap& featureMap() const { return map_; }
    // What the session holds for one project, to keep and to go back to without recomputing (an undo).
    struct Snapshot {
        Project project;
        FeatureMap map;
        FoldStageResult result;
    };
    Snapshot snapshot() const { return {project_, map_, result_}; }
    // Back to a snapshot of this session (the same scene, mesh and layer settings: the caller kept it).
    void restore(Snapshot snapshot);
    // Writes the feature map and the folding into the project's results folder as `foldvr bake` and `foldvr fold`
    // would, and marks both fresh for project().
    void save() const;

private:
    struct Loaded;
    std::unique_ptr<Loaded> loaded_;  // scene, M, baker (atlas, terms), ray caster
    Project project_;
    FeatureMap map_;
    FoldStageResult result_;
};

}  // namespace foldvr
