// foldvr bench preview PROJECT: what the redirected preview costs cold, from the project file to its first redirected
// frame, per stage: the inputs (scene, navigation mesh, folding, map, atlas, feature map), the redirected scene
// (each of its progress stages), the GL start and upload, and the first frame of the walkthrough.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "cli/commands.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/redirection/redirection.h"
#include "foldvr/core/redirection/redirection_inputs.h"
#include "foldvr/core/redirection/walkthrough.h"
#include "foldvr/runtime/errors.h"
#include "services/redirection_session.h"

namespace foldvr::cli {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The stages of a long computation as its progress reports name them, with the time each ended (the last report of
// its name): the stages run one after another, so each one's share is the time since the previous one ended.
class StageClock : public Context {
public:
    explicit StageClock(Clock::time_point start) : start_(start) {}
    void log(LogLevel, const std::string&) override {}
    void progress(const std::string& stage, size_t, size_t) override {
        const double t = secondsSince(start_);
        if (stages_.empty() || stages_.back().first != stage) stages_.emplace_back(stage, t);
        else stages_.back().second = t;
    }
    void forget() { stages_.clear(); }  // the stages so far are accounted for elsewhere
    // (stage, seconds) in the order the stages first ran, the first measured from `since` seconds after the start;
    // a stage reported again after another (a stage in parts) adds up.
    std::vector<std::pair<std::string, double>> durations(double since) const {
        std::vector<std::pair<std::string, double>> out;
        for (const auto& [stage, end] : stages_) {
            auto it = std::find_if(out.begin(), out.end(), [&](const auto& o) { return o.first == stage; });
            if (it == out.end()) out.emplace_back(stage, end - since);
            else it->second += end - since;
            since = end;
        }
        return out;
    }

private:
    Clock::time_point start_;
    std::vector<std::pair<std::string, double>> stages_;
};

}  // namespace

int runBenchPreview(const std::string& projectPath) {
    // As the editor's preview runs: the session without the redirected scene, its first frame (the rigid view draws
    // the scene as it is), then the redirected scene built behind it and the first mapped frame.
    const Clock::time_point start = Clock::now();
    const Project project = loadProject(projectPath);
    StageClock clock(start);
    RedirectionInputs in = loadRedirectionInputs(project, clock);
    const double inputs = secondsSince(start);
    const services::SessionSettings settings{project.file, project.render, project.walk, project.bake.eyeHeight, project.space.corners()};
    services::RedirectionSession session(settings, std::move(in), services::RedirectionSession::Gl::OwnHeadless);
    const double gl = secondsSince(start);
    const auto frames = walkPath(session.navmesh(), session.map(), coveringPath(session.navmesh()), project.walk.speed,
                                 project.walk.frameRate);
    if (frames.empty()) throw InputError(projectPath, "the walkthrough path is empty");
    const WalkFrame& f = frames.front();
    auto firstFrame = [&] {
        session.redirected(f.physicalPosition, f.physicalYawDegrees, f.quad, f.virtualPosition, f.virtualYawDegrees, f.walking,
                           project.render.refinement, 1280, 720);
    };
    session.setRigidView(true);
    firstFrame();
    const double rigidFrame = secondsSince(start);
    clock.forget();
    session.setRedirectedScene(session.buildRedirectedScene(clock));
    const double built = secondsSince(start);
    session.setRigidView(false);
    firstFrame();
    const double total = secondsSince(start);
    std::printf("bench preview: %s (cold: the project file to its first redirected frame, 1280x720)\n", project.file.c_str());
    std::printf("  %-34s %8.2f s\n", "inputs (scene, mesh, folding, atlas)", inputs);
    std::printf("  %-34s %8.2f s\n", "session: GL start, upload", gl - inputs);
    std::printf("  %-34s %8.2f s\n", "walkthrough, first rigid frame", rigidFrame - gl);
    std::printf("  %-34s %8.2f s   <- the preview shows the rigid view%s\n", "first frame, rigid view", rigidFrame,
                project.render.rigidView ? " (the project's view)" : "");
    std::printf("  then, behind it, the redirected scene for the mapped view:\n");
    double since = rigidFrame;
    for (const auto& [stage, seconds] : clock.durations(rigidFrame)) {
        std::printf("  %-34s %8.2f s\n", stage.c_str(), seconds);
        since += seconds;
    }
    std::printf("  %-34s %8.2f s\n", "redirected scene, the rest", built - since);
    std::printf("  %-34s %8.2f s\n", "upload, first mapped frame", total - built);
    std::printf("  %-34s %8.2f s   <- the mapped view%s\n", "first frame, mapped", total, project.render.rigidView ? "" : " (the project's view)");
    return 0;
}

}  // namespace foldvr::cli
