// foldvr simulate PROJECT --method s2c: the Steer-to-Center baseline walking the project's walkthrough path.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "foldvr/core/evaluation/steer_to_center.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/atomic_file.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/redirection/walkthrough.h"
#include "foldvr/core/scene/image.h"
#include "foldvr/runtime/errors.h"

namespace foldvr::cli {
namespace {

const char* kHelp =
    "usage: foldvr simulate PROJECT --method s2c [--out DIR]\n"
    "  Simulates Steer-to-Center redirected walking (a re-implementation with OpenRDW's defaults: rotation gains\n"
    "  0.49 / -0.2, curvature radius 7.5 m, 2:1-turn resets 0.5 m from the walls, translation not scaled) along the\n"
    "  walkthrough path of `foldvr walk` (every quad of the navigation mesh) in the project's physical space.\n"
    "  Prints resets per 100 m walked and the gains applied; --out DIR writes DIR/s2c.json and\n"
    "  DIR/s2c_trajectory.png (the physical trajectory in P, resets marked).\n";

}  // namespace

int runSimulate(int argc, char** argv) {
    const std::optional<Arguments> parsed =
        parseSubcommand(argc, argv, "simulate", "PROJECT", {{"method", true}, {"out", true}}, kHelp);
    if (!parsed) return 0;
    const Arguments& args = *parsed;
    const std::string method = args.value("method").value_or("s2c");
    if (method != "s2c") throw UsageError("--method must be s2c (Steer-to-Center), not '" + method + "'");
    const Project project = loadProject(args.positional()[0]);
    const NavMesh navmesh = NavMesh::load(project.navmeshPath());
    const SteerToCenterParameters parameters;
    SteerToCenterParameters stepped = parameters;
    stepped.stepLength = project.walk.speed / project.walk.frameRate;  // one simulated step per walkthrough frame
    const SteerToCenterResult r = simulateSteerToCenter(coveringPath(navmesh), project.space, stepped);
    std::printf("Steer-to-Center (re-implementation, OpenRDW defaults) in %.2f x %.2f m:\n", project.space.width,
                project.space.depth);
    std::printf("  walked %.1f m, %zu resets, %.2f resets per 100 m\n", r.virtualDistance, r.resetsAt.size(), r.resetsPer100m);
    std::printf("  rotation gain |g| mean %.3f, max %.3f; curvature mean %.4f 1/m, max %.4f 1/m; translation gain %.2f\n",
                r.rotationGainMean, r.rotationGainMax, r.curvatureMean, r.curvatureMax, r.translationGain);
    std::printf("  furthest outside P: %.3f m (reset buffer %.2f m)\n", r.maxOutside, parameters.resetBuffer);
    if (auto out = args.value("out")) {
        std::filesystem::create_directories(*out);
        const nlohmann::json doc = {{"format", "foldvr-s2c"},
                                    {"version", 1},
                                    {"walked_m", r.virtualDistance},
                                    {"resets", r.resetsAt.size()},
                                    {"resets_per_100m", r.resetsPer100m},
                                    {"rotation_gain_mean", r.rotationGainMean},
                                    {"rotation_gain_max", r.rotationGainMax},
                                    {"curvature_mean_per_m", r.curvatureMean},
                                    {"curvature_max_per_m", r.curvatureMax},
                                    {"translation_gain", r.translationGain},
                                    {"max_outside_m", r.maxOutside}};
        writeFileAtomically(*out + "/s2c.json", doc.dump(1) + "\n");
        writePng(*out + "/s2c_trajectory.png", steerToCenterTrajectoryImage(project.space, r, 720));
        std::printf("wrote %s/s2c.json and %s/s2c_trajectory.png\n", out->c_str(), out->c_str());
    }
    return 0;
}

}  // namespace foldvr::cli
