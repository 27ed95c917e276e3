#pragma once
// The stages a command runs on the way when their results are missing or stale, called directly (not through
// another command's argv): `evaluate` bakes, `export --update` bakes and folds, as `foldvr bake` and `foldvr fold`
// do, with their progress bars and Ctrl-C through `context`.
#include "cli/progress_bar.h"
#include "foldvr/core/project/project.h"

namespace foldvr::cli {

// Bakes when the feature map is missing or stale (from the kept terms where they serve: bake_project.h).
void bakeIfStale(const Project& project, StageConsole& context);
// Folds with feature guidance, by the project's method, when the folding is missing or stale; InputError naming the
// project when it does not fit.
void foldIfStale(const Project& project, StageConsole& context);

}  // namespace foldvr::cli
