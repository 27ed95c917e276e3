#pragma once
// The walkthrough `foldvr walk` (from a project) and `foldvr play` (from a package) write: the covering path walked
// at the session's speed, `frameCount` frames sampled evenly along it as out/frame_NNNN.png (conventional,
// redirected with and without refinement, top views; each view width x height) and out/walk.csv with every frame's
// poses. The same code for both, so a package plays exactly what its project walks.
#include <cstddef>
#include <string>
#include <vector>

#include "foldvr/core/metrics/view_motion.h"
#include "foldvr/core/redirection/steered_walk.h"
#include "services/redirection_session.h"
#include "services/visitor_images.h"

namespace foldvr::cli {

// The walk's figures at the draw radius, with which faces a pixel showed (docs/method.md "Which faces a pixel shows").
void printVisitorSummary(const VisitorSummary& summary, const RenderParameters& render);
// The rigid view's crab and view turn (view_motion.h), two lines under the visitor summary.
void printViewMotion(const ViewMotionSummary& motion);

// Also writes out/visitor.csv: per written frame its holes, ghosts, cut-off, SSIM and the SSIM of a 5 cm head
// motion, and prints their summary (visitor_metrics.h).
// The route: the covering walk (every quad) or the middle walk (along M's skeleton, walking_gain.h).
enum class WalkRoute { Cover, Middle };
// Parses "cover" or "middle"; throws UsageError otherwise.
WalkRoute parseWalkRoute(const std::string& name);
// What a steering visitor sees targets by (steered_walk.h): the session's rigid-view camera yaw, or none for the
// mapped rendering.
ViewYawFunction seenViewYaw(const services::RedirectionSession& session);

// Steered: the visitor walks the room and steers toward the route by what they see (steered_walk.h), instead of
// being put on it (walkPath).
enum class WalkVisitor { OnRoute, Steered };
void writeWalkthrough(const services::RedirectionSession& session, const std::string& out, size_t frameCount, int width, int height,
                      WalkRoute route = WalkRoute::Cover, WalkVisitor visitor = WalkVisitor::OnRoute);

}  // namespace foldvr::cli
