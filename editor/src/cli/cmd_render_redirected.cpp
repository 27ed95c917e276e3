// foldvr render PROJECT --redirected --physical x,z,yaw: one redirected frame from a physical head pose.
#include <cstdio>

#include "cli/arguments.h"
#include "foldvr/core/redirection/walkthrough.h"
#include "services/redirection_session.h"

namespace foldvr::cli {

int renderRedirected(const Arguments& args) {
    const std::string out = args.required("out");
    const auto [width, height] = args.size("size").value_or(std::make_pair(640, 480));
    const auto pose = args.vector3("physical");
    if (!pose) throw UsageError("--redirected needs --physical x,z,yaw (metres, metres, degrees)");
    ConsoleContext context;
    services::RedirectionSession session(args.positional()[0], context);
    int startQuad = 0;
    if (auto q = args.number("quad")) {
        if (*q < 0 || *q >= double(session.navmesh().faceCount())) throw UsageError("--quad must be a face index of the navigation mesh");
        startQuad = int(*q);
    }
    // Tracking from the given quad: where M' overlaps itself, the quad the user came from decides.
    Tracker tracker(session.navmesh().quadMesh(), session.map(), startQuad);
    const glm::dvec2 physical(pose->x, pose->y);
    const Tracker::Result at = tracker.update(physical);
    const double virtualYaw = virtualYawDegrees(session.map(), at.virtualPosition, pose->z);
    tracker.faced(virtualYaw);  // as the runtime's first frame: the view looks along where the visitor faces
    if (!at.onMesh) std::fprintf(stderr, "warning: the physical position is off the folded navigation mesh; clamped to quad %d\n", at.quad);
    const RenderedFrame frame = session.redirected(physical, pose->z, at.quad, at.virtualPosition,
                                                   virtualYaw, tracker.walking(), !args.flag("no-refinement"), width, height);
    writePng(out, frame.colour);
    if (auto depth = args.value("depth")) writeDepthPng(*depth, frame.depth);
    std::printf("wrote %s (%dx%d): physical (%.3f, %.3f) yaw %.1f -> virtual (%.3f, %.3f) in quad %d\n", out.c_str(), width, height,
                physical.x, physical.y, pose->z, at.virtualPosition.x, at.virtualPosition.y, at.quad);
    return 0;
}

}  // namespace foldvr::cli
