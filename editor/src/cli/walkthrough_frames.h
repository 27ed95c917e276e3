#pragma once
// The walkthrough `foldvr walk` (from a project) and `foldvr play` (from a package) write: the covering path walked
// at the session's speed, `frameCount` frames sampled evenly along it as out/frame_NNNN.png (conventional,
// redirected with and without refinement, top views; each view width x height) and out/walk.csv with every frame's
// poses. The same code for both, so a package plays exactly what its project walks.
#include <cstddef>
#include <string>

#include "cli/redirection_session.h"

namespace foldvr::cli {

void writeWalkthrough(const RedirectionSession& session, const std::string& out, size_t frameCount, int width, int height);

}  // namespace foldvr::cli
