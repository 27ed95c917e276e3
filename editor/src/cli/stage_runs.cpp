// Stages run on the way (stage_runs.h).
#include "cli/stage_runs.h"

#include <cstdio>

#include "foldvr/core/fold/fold_stage.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/render/headless_view_source.h"
#include "foldvr/runtime/errors.h"

namespace foldvr::cli {

void bakeIfStale(const Project& project, StageConsole& context) {
    const ResultStatus status = DerivedResults(project).status(Stage::Bake);
    if (status == ResultStatus::Fresh) return;
    std::printf("the feature map is %s: baking\n", toString(status));
    std::fflush(stdout);  // in order with the progress bars on stderr, also in a log file
    const BakeStageResult result = bakeProject(project, headlessBake(false), context);
    context.done();
    std::printf("%s in %.1f s: %s\n", describeBake(result).c_str(), result.seconds, result.mapPath.c_str());
    std::fflush(stdout);
}

void foldIfStale(const Project& project, StageConsole& context) {
    const ResultStatus status = DerivedResults(project).status(Stage::Fold);
    if (status == ResultStatus::Fresh) return;
    std::printf("the folding is %s: folding\n", toString(status));
    std::fflush(stdout);
    const FoldStageResult result = foldProject(project, FoldOptions{}, context);
    context.done();
    if (!result.chosen().report.fitted) throw InputError(project.file, result.chosen().report.problem);
    std::printf("folded (%s): average angle change %.2f deg\n", toString(result.method), result.chosen().distortion.all.average);
    std::fflush(stdout);
}

}  // namespace foldvr::cli
