#include "cli/walkthrough_frames.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cli/arguments.h"
#include "cli/progress_bar.h"
#include "foldvr/core/metrics/view_motion.h"
#include "foldvr/core/metrics/walking_gain.h"
#include "foldvr/core/project/atomic_file.h"
#include "foldvr/core/redirection/walkthrough.h"
#include "foldvr/runtime/errors.h"
#include "services/visitor_images.h"

namespace foldvr::cli {

void printVisitorSummary(const VisitorSummary& s, const RenderParameters& render) {
    std::printf("what the visitor sees, %zu frames at draw radius %.1f m (median / 90th percentile / worst):\n", s.frames,
                render.geodesicRadius);
    if (render.rigidView)
        std::printf("  rendering: rigid view (the scene as it is, from the tracked virtual pose; the folding turns the view)\n");
    else
        std::printf("  rendering: mapped into P, %s%s%s\n", render.occlusionAlongMesh ? "occlusion along M" : "depth in P",
                    render.shownFacesOnly ? ", shown faces only (no ghost can occur: holes carry the cost)" : ", every face within the radius",
                    render.homesPerFrame ? ", homes chosen per frame" : "");
    std::printf("  holes    %6.2f %% %6.2f %% %6.2f %%   (goal: 0 / under 1 %% / under 5 %%)\n", 100 * s.holes.median,
                100 * s.holes.p90, 100 * s.holes.worst);
    std::printf("  ghosts   %6.2f %% %6.2f %% %6.2f %%   (goal: under 1 %% in every frame)\n", 100 * s.ghosts.median,
                100 * s.ghosts.p90, 100 * s.ghosts.worst);
    std::printf("  cut-off  %6.2f %% %6.2f %% %6.2f %%   (culled by design beyond the radius, faded by the fog)\n",
                100 * s.cutOff.median, 100 * s.cutOff.p90, 100 * s.cutOff.worst);
    std::printf("  faded    %6.2f %% %6.2f %% %6.2f %%   (within the radius, but the fog has faded it all the way)\n",
                100 * s.faded.median, 100 * s.faded.p90, 100 * s.faded.worst);
    std::printf("  displaced %5.2f %% %6.2f %% %6.2f %%   (a face the conventional frame shows, thrown across the view)\n",
                100 * s.displaced.median, 100 * s.displaced.p90, 100 * s.displaced.worst);
    std::printf("  SSIM     %6.3f   %6.3f   %6.3f     (10th percentile and worst; two conventional frames 5 cm apart: %.3f)\n",
                s.ssim.median, s.ssim.p90, s.ssim.worst, s.ssimHeadMotionMedian);
    for (const std::string& miss : visitorGoalMisses(s)) std::printf("  goal missed: %s\n", miss.c_str());
}

void printViewMotion(const ViewMotionSummary& m) {
    std::printf("  crab      %5.1f deg %5.1f deg %5.1f deg  (view against the virtual walking direction: seen moving sideways)\n", m.crabMedian,
                m.crabP90, m.crabWorst);
    std::printf("  view turn %5.1f     %5.1f deg/m           (median / 90th percentile; %.0f %% of the metres within %.1f deg/m, "
                "Steinicke et al. 2010)\n",
                m.turnMedian, m.turnP90, 100 * m.turnUndetectedFraction, kUndetectedViewTurnDegreesPerMetre);
}

WalkRoute parseWalkRoute(const std::string& name) {
    if (name == "cover") return WalkRoute::Cover;
    if (name == "middle") return WalkRoute::Middle;
    throw UsageError("--route must be cover or middle, not '" + name + "'");
}

ViewYawFunction seenViewYaw(const services::RedirectionSession& session) {
    if (!session.settings().render.rigidView) return {};
    return [&session](int quad, glm::dvec2 position, double physicalYaw, const WalkingDirection& walking) {
        return session.viewYawDegrees(quad, position, physicalYaw, walking);
    };
}

void writeWalkthrough(const services::RedirectionSession& session, const std::string& out, size_t frameCount, int width, int height,
                      WalkRoute route, WalkVisitor visitor) {
    const std::vector<glm::dvec2> path = route == WalkRoute::Middle ? middleWalk(session.navmesh()) : coveringPath(session.navmesh());
    const WalkParameters& walk = session.settings().walk;
    const auto frames = visitor == WalkVisitor::Steered ? steerAlong(session.navmesh(), session.map(), path, walk.speed, walk.frameRate,
                                                                     seenViewYaw(session))
                                                        : walkPath(session.navmesh(), session.map(), path, walk.speed, walk.frameRate);
    if (frames.empty()) throw InputError(session.settings().source, "the walkthrough path is empty");
    std::filesystem::create_directories(out);
    std::vector<double> viewYaws;
    std::string csv = "frame,time_s,virtual_x,virtual_z,virtual_yaw_deg,physical_x,physical_z,physical_yaw_deg,quad,view_yaw_deg\n";
    for (size_t i = 0; i < frames.size(); ++i) {
        const WalkFrame& f = frames[i];
        char line[256];
        viewYaws.push_back(session.viewYawDegrees(f.quad, f.virtualPosition, f.physicalYawDegrees, f.walking));
        std::snprintf(line, sizeof line, "%zu,%.4f,%.5f,%.5f,%.3f,%.5f,%.5f,%.3f,%d,%.3f\n", i, f.time, f.virtualPosition.x, f.virtualPosition.y,
                      f.virtualYawDegrees, f.physicalPosition.x, f.physicalPosition.y, f.physicalYawDegrees, f.quad, viewYaws.back());
        csv += line;
    }
    writeFileAtomically(out + "/walk.csv", csv);
    const size_t count = std::min(frames.size(), frameCount);
    ProgressBar progress("frames");
    std::vector<VisitorFrameScore> scores;
    std::vector<double> headMotion;
    std::string visitorCsv = "frame,walk_frame,holes,ghosts,cut_off,faded,displaced,ssim,ssim_head_motion\n";
    const double fog = session.settings().render.fogGrey;
    for (size_t k = 0; k < count; ++k) {
        const size_t i = count == 1 ? 0 : k * (frames.size() - 1) / (count - 1);
        const WalkFrame& f = frames[i];
        services::RedirectionSession::VisitorFrames views;
        const VisitorFrameScore score = session.scoreVisitor(f, width, height, &views);
        scores.push_back(score);
        headMotion.push_back(session.headMotionSsim(f, views.drawn));
        const RenderedFrame other = session.redirected(f.physicalPosition, f.physicalYawDegrees, f.quad, f.virtualPosition, f.virtualYawDegrees, f.walking,
                                                       !session.settings().render.refinement, width, height);
        const ImageRGBA8 marks = services::visitorMarksImage(session, views);
        const ImageRGBA8 conventional = services::overFog(views.conventional.colour, fog), redirected = services::overFog(views.redirected.colour, fog),
                         second = services::overFog(other.colour, fog);
        const ImageRGBA8 tops = session.topViews(f.virtualPosition, f.physicalPosition, height);
        const bool refinedFirst = session.settings().render.refinement;
        const ImageRGBA8& refined = refinedFirst ? redirected : second;
        const ImageRGBA8& global = refinedFirst ? second : redirected;
        char name[64];
        std::snprintf(name, sizeof name, "/frame_%04zu.png", k);
        writePng(out + name, services::sideBySide({&conventional, &refined, &global, &marks, &tops}));
        char line[200];
        std::snprintf(line, sizeof line, "%zu,%zu,%.5f,%.5f,%.5f,%.5f,%.5f,%.4f,%.4f\n", k, i, score.holes, score.ghosts, score.cutOff,
                      score.faded, score.displaced, score.ssim, headMotion.back());
        visitorCsv += line;
        progress.update(k + 1, count);
    }
    progress.finish();
    writeFileAtomically(out + "/visitor.csv", visitorCsv);
    printVisitorSummary(summariseVisitorFrames(scores, headMotion), session.settings().render);
    if (session.settings().render.rigidView) printViewMotion(summariseViewMotion(frames, viewYaws));
    if (visitor == WalkVisitor::Steered) {
        const EvaluationParameters thresholds;  // Steinicke et al. 2010's (a package carries no project's)
        const SteeredWalkSummary steered = summariseSteeredWalk(frames, path, thresholds);
        std::printf("  steered: %.1f m in the scene for %.1f m in the room; %.1f %% of the room's metres with a gain in [%.2f, %.2f] "
                    "(median %.2f); off the route %.2f / %.2f / %.2f m (median / p90 / worst)%s\n",
                    steered.virtualLength, steered.physicalLength, 100.0 * steered.insideFraction, thresholds.gainLow,
                    thresholds.gainHigh, steered.gainMedian, steered.offRouteMedian, steered.offRouteP90,
                    steered.offRouteMax, steered.reachedEnd ? "" : "; the route's end was not reached (no farther along it for 20 s, or four times its walking time)");
        std::printf("walked %zu frames (%.1f s); wrote %zu of them and walk.csv to %s/\n", frames.size(), frames.back().time, count, out.c_str());
    } else {
        std::printf("walked %zu frames (%.1f s, %.1f m); wrote %zu of them and walk.csv to %s/\n", frames.size(), frames.back().time,
                    frames.back().time * session.settings().walk.speed, count, out.c_str());
    }
}

}  // namespace foldvr::cli
