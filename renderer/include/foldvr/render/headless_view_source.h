#pragma once
// The view source a headless bake renders through (bake_project.h BakeOptions::viewSources): its own EGL context on
// the calling thread (so a bake may run on a worker thread beside a window's context), the scene on the GPU and the
// scene renderer, dropped together.
#include <memory>

#include "foldvr/core/features/bake_project.h"

namespace foldvr {

std::unique_ptr<ViewSource> makeHeadlessViewSource(const Scene& scene);

// BakeOptions with the headless view source.
BakeOptions headlessBake(bool force);

}  // namespace foldvr
