// foldvr bench bake PROJECT: Step 1's cost, stage by stage, without writing anything.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include <glm/geometric.hpp>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "foldvr/core/features/feature_bake.h"
#include "foldvr/core/features/feature_map_io.h"
#include "foldvr/core/fold/isometric_fold.h"
#include "foldvr/core/fold/mass_spring.h"
#include "foldvr/core/fold/sensitivity.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/baked_map.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/project/project_geometry.h"
#include "foldvr/core/redirection/walkthrough.h"
#include "foldvr/render/gl_context.h"
#include "foldvr/render/scene_view_source.h"
#include "foldvr/runtime/errors.h"
#include "foldvr/runtime/geodesic_quads.h"
#include "foldvr/runtime/home_choice.h"
#include "services/redirection_session.h"

namespace foldvr::cli {
namespace {

const char* kHelp =
    "usage: foldvr bench bake PROJECT [--viewpoints N]\n"
    "       foldvr bench fold PROJECT\n"
    "       foldvr bench preview PROJECT\n"
    "       foldvr bench tune PROJECT\n"
    "       foldvr bench render PROJECT [--frames N] [--size WxH]\n"
    "       foldvr bench viewport PROJECT [--frames N] [--size WxH]\n"
    "  Runs Step 1 at the project's settings without writing results and prints the time of each stage (atlas,\n"
    "  detail, render, salience, edges/lines/corners, projection, blur), the counts (viewpoints, views, texels,\n"
    "  triangles) and the peak resident memory. --viewpoints N bakes only the first N viewpoints and also prints\n"
    "  the extrapolated total for all of them.\n"
    "  bench fold: the sensitivity of all masses (Embree cube maps); the minimiser (what fold runs) with and\n"
    "  without feature guidance, and, for each k of the paper's stiffness set, its damped dynamics: time,\n"
    "  iterations and time per iteration, and the ratio of the sums, with the mass count; then the isometric\n"
    "  (SAM-style) baseline's solve with and without feature weights in the same run (Newton steps, time, energy\n"
    "  per area); needs a fresh bake.\n"
    "  bench preview: the redirected preview cold, from the project file to its first redirected frame at\n"
    "  1280x720, per stage (inputs, each stage of the redirected scene, the session's GL start, the frame);\n"
    "  needs a fresh bake and fold.\n"
    "  bench tune: the tune loop (a session of the project held in memory): a change of the weights (to a new f,\n"
    "  S_i and folding), of the sensitivity exponent a and of the room (to a new folding), each from the current\n"
    "  result, with what was recomputed and the guided run's figures beside the same project folded from M; needs\n"
    "  a bake that kept its terms (foldvr bake).\n"
    "  bench render: conventional against redirected frame time (with refinement, its per-frame top-view feature pass\n"
    "  TB included, and without) on the same N frames of the walkthrough (default 30 at 1280x720), interleaved, as\n"
    "  ratios, with the triangles drawn per frame; needs a fresh bake and fold.\n"
    "  bench viewport: the editor's 3D viewport, N views from its opening orbit and N at eye height along the mesh\n"
    "  (default 12, 1280x720), at full resolution and at the half it draws while the camera moves, with the\n"
    "  triangles left after view culling.\n";

double peakResidentMegabytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return double(usage.ru_maxrss) / 1024.0;  // Linux reports kilobytes
}

}  // namespace

int runBenchFold(const std::string& projectPath) {
    const Project project = loadProject(projectPath);
    ConsoleContext context;
    const BakedProject in = loadBakedProject(project, context, SceneTextures::Skip);
    const Scene& scene = in.geometry.scene;
    const NavMesh& navmesh = in.geometry.navmesh;
    const Atlas& atlas = in.baked.atlas;
    const FeatureMapFile& map = in.baked.file;
    MassSpringSystem system = buildMassSpringSystem(navmesh);
    const std::vector<glm::dvec3> eyes = sensitivityEyes(system, navmesh, project);
    SensitivityOptions options;
    options.resolution = project.fold.sensitivityResolution;
    auto start = std::chrono::steady_clock::now();
    const std::vector<double> sensitivity = computeSensitivity(scene, atlas, map.map.f, eyes, options, context);
    const double sensitivitySeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    system.levels = sensitivityLevels(sensitivity);
    std::printf("bench fold: %s\n  %zu triangles, %zu quads, %zu masses, %zu springs, %zu spring pairs\n", project.file.c_str(),
                scene.triangleCount(), navmesh.faceCount(), system.massCount(), system.springs.size(), system.pairs.size());
    std::printf("  sensitivity: %.2f s for %zu masses at %d^2 x 6 (%.2f ms per mass)\n", sensitivitySeconds, eyes.size(),
                options.resolution, 1000.0 * sensitivitySeconds / double(std::max<size_t>(1, eyes.size())));
    // The minimiser (what fold runs), with and without feature guidance, then the paper's damped motion for every k
    // of its set: old against new in the same run.
    const auto solve = [&](FoldSolver& solver) {
        const auto t0 = std::chrono::steady_clock::now();
        while (!solver.finished()) solver.step();
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    const auto row = [](const char* label, bool guided, double k, const FoldSolver& solver, double seconds) {
        std::printf("  %-10s %-10s k %-5.3g %s  %6zu iterations  %8.3f s  %8.3f ms/iteration\n", label,
                    guided ? "with FG" : "without FG", k, solver.converged() ? "fitted    " : "not fitted", solver.iterations(),
                    seconds, 1000.0 * seconds / double(std::max<size_t>(1, solver.iterations())));
    };
    double minimiserTotal = 0.0, dynamicsTotal = 0.0;
    for (bool guided : {true, false}) {
        MassSpringSystem s = system;
        if (!guided) std::fill(s.levels.begin(), s.levels.end(), 0);
        FoldSolver solver(s, project.space, project.fold, kFoldStiffness);
        const double seconds = solve(solver);
        minimiserTotal += seconds;
        row("minimiser", guided, kFoldStiffness, solver, seconds);
        if (guided) {
            // The minimiser's steps do not depend on k: the paper's other values give the same folding.
            double largest = 0.0;
            for (double k : kPaperStiffnessSet) {
                if (k == kFoldStiffness) continue;
                FoldSolver other(s, project.space, project.fold, k);
                solve(other);
                for (size_t i = 0; i < s.massCount(); ++i)
                    largest = std::max(largest, glm::length(other.positions()[i] - solver.positions()[i]));
            }
            std::printf("  minimiser with FG at the paper's other k (0.5, 2, 4): masses at most %.3g m from k 1's\n", largest);
        }
    }
    for (bool guided : {true, false}) {
        MassSpringSystem s = system;
        if (!guided) std::fill(s.levels.begin(), s.levels.end(), 0);
        for (double k : kPaperStiffnessSet) {
            FoldSolver solver(s, project.space, project.fold, k, FoldDynamics{});
            const double seconds = solve(solver);
            dynamicsTotal += seconds;
            row("dynamics", guided, k, solver, seconds);
        }
    }
    std::printf("  minimiser, with and without FG: %.3f s; the paper's dynamics, all 4 stiffness values, with and without FG: "
                "%.3f s (%.1fx)\n", minimiserTotal, dynamicsTotal, dynamicsTotal / std::max(1e-9, minimiserTotal));
    // The isometric baseline on the same mesh and P, with the weights the fold stage gives it.
    double isometricTotal = 0.0;
    for (bool guided : {true, false}) {
        const std::vector<double> weights = guided ? featureTriangleWeights(navmesh, system.levels, project.fold.sensitivityExponent) : std::vector<double>{};
        start = std::chrono::steady_clock::now();
        const IsometricFoldResult iso = foldIsometric(navmesh, project.space, weights, IsometricFoldOptions{}, context);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        isometricTotal += seconds;
        std::printf("  isometric %-10s %s  %6zu Newton steps  %8.3f s  %8.3f ms/step  energy/area %.4f\n",
                    guided ? "with FG" : "without FG", iso.converged ? "converged " : "stopped   ", iso.iterations, seconds,
                    1000.0 * seconds / double(std::max<size_t>(1, iso.iterations)), iso.distortionPerArea);
    }
    std::printf("  isometric solver, with and without FG: %.3f s\n", isometricTotal);
    std::printf("  peak resident memory %.1f MB\n", peakResidentMegabytes());
    return 0;
}

// Conventional against redirected frames along the project's walkthrough, on the same frames, in one run.
int runBenchRender(const std::string& projectPath, size_t frameCount, int width, int height) {
    ConsoleContext context;
    auto start = std::chrono::steady_clock::now();
    services::RedirectionSession session(projectPath, context);
    const double setupSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto frames = walkPath(session.navmesh(), session.map(), coveringPath(session.navmesh()), session.settings().walk.speed,
                                 session.settings().walk.frameRate);
    if (frames.empty()) throw InputError(projectPath, "the walkthrough path is empty");
    const size_t count = std::min(frames.size(), frameCount);
    const bool rigidView = session.settings().render.rigidView;
    struct Column {
        double seconds = 0.0, triangles = 0.0, featurePass = 0.0, texels = 0.0;
        void add(double s, const services::RedirectionSession::FrameStatistics& f) {
            seconds += s, triangles += double(f.triangles), featurePass += f.featurePassSeconds, texels += f.featureTexels;
        }
    } conventional, rigid, refined, global, paper;
    const auto timed = [&](Column& column, const auto& draw) {
        const auto t = std::chrono::steady_clock::now();
        draw();  // renders and reads the frame back: the whole frame's cost, TB pass included where there is one
        column.add(std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count(), session.lastFrame());
    };
    for (size_t k = 0; k < count; ++k) {
        const WalkFrame& f = frames[count == 1 ? 0 : k * (frames.size() - 1) / (count - 1)];
        // Interleaved, so that load changes on this shared machine hit all five alike.
        timed(conventional, [&] { session.conventional(f.virtualPosition, f.virtualYawDegrees, width, height); });
        // The rigid view (docs/method.md "The rigid view"), then the mapped renderings.
        session.setRigidView(true);
        timed(rigid, [&] {
            session.redirected(f.physicalPosition, f.physicalYawDegrees, f.quad, f.virtualPosition, f.virtualYawDegrees, f.walking, false, width, height);
        });
        session.setRigidView(false);
        timed(refined, [&] {
            session.redirected(f.physicalPosition, f.physicalYawDegrees, f.quad, f.virtualPosition, f.virtualYawDegrees, f.walking, true, width, height);
        });
        timed(global, [&] {
            session.redirected(f.physicalPosition, f.physicalYawDegrees, f.quad, f.virtualPosition, f.virtualYawDegrees, f.walking, false, width, height);
        });
        // The paper's rendering (every face within the radius, depth in P): what the project's choice of which faces
        // a pixel shows costs (docs/method.md "Which faces a pixel shows").
        const RenderParameters& render = session.settings().render;
        const bool occlusion = render.occlusionAlongMesh, shown = render.shownFacesOnly, homes = render.homesPerFrame;
        session.setVisibility(false, false, false);
        timed(paper, [&] {
            session.redirected(f.physicalPosition, f.physicalYawDegrees, f.quad, f.virtualPosition, f.virtualYawDegrees, f.walking, true, width, height);
        });
        session.setVisibility(occlusion, shown, homes);
    }
    session.setRigidView(rigidView);
    const double n = double(count);
    const RedirectedScene& rs = session.redirectedScene();
    std::printf("bench render: %s\n  OpenGL: %s\n", session.settings().source.c_str(), GlContext::describeCurrent().c_str());
    std::printf("  %zu frames at %dx%d along the walkthrough (setup %.2f s: scene, map, redirected scene, GL)\n", count, width,
                height, setupSeconds);
    std::printf("  scene %zu triangles; redirected scene %zu after cutting top-view edges over %.2f m, %zu vertex copies drawn "
                "(%zu faces copied), geodesic radius %.1f m\n",
                rs.sceneTriangles, rs.tessellatedTriangles, rs.maxEdgeLength, rs.vertices.size() / 3, rs.copiedFaces,
                session.settings().render.geodesicRadius);
    const auto row = [&](const char* name, const Column& c) {
        std::printf("  %-34s %8.2f ms/frame  %5.2fx conventional  %9.0f triangles/frame\n", name, 1000.0 * c.seconds / n,
                    c.seconds / conventional.seconds, c.triangles / n);
    };
    row("conventional", conventional);
    row(rigidView ? "rigid view (the project's)" : "rigid view", rigid);  // the conventional frame, turned
    row("mapped, refinement (with TB)", refined);
    row("mapped, global only", global);
    row("mapped, refinement, paper's", paper);
    const RenderParameters& render = session.settings().render;
    std::printf("  mapped: which faces a pixel shows (occlusion along M %s, shown faces only %s, homes per frame %s): %.2fx the paper's "
                "rendering\n", render.occlusionAlongMesh ? "on" : "off", render.shownFacesOnly ? "on" : "off",
                render.homesPerFrame ? "on" : "off", refined.seconds / paper.seconds);
    std::printf("  per-frame top-view feature pass (TB around the user, CPU + upload, inside the refined time): %.2f ms/frame, "
                "%.0f texels\n", 1000.0 * refined.featurePass / n, refined.texels / n);
    if (rs.homeChoices.groups() > 0) {
        // The CPU half of the homes chosen per frame (docs/method.md "Homes chosen per frame"), as placeUser runs it.
        const QuadMesh& mesh = session.navmesh().quadMesh();
        double seconds = 0.0;
        std::vector<std::uint32_t> bits;
        for (size_t k = 0; k < count; ++k) {
            const WalkFrame& f = frames[count == 1 ? 0 : k * (frames.size() - 1) / (count - 1)];
            const auto t = std::chrono::steady_clock::now();
            chooseHomes(rs.homeChoices, homeDistancesAround(mesh, std::max(f.quad, 0), f.virtualPosition, render.geodesicRadius),
                        rs.vertices.size() / 3, bits);
            seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
        }
        std::printf("  homes chosen per frame (CPU, inside the redirected times): %.2f ms/frame for %zu faces with a choice\n",
                    1000.0 * seconds / n, rs.homeChoices.groups());
    }
    return 0;
}

int runBench(int argc, char** argv) {
    const std::optional<Arguments> parsed = parseSubcommand(argc, argv, "bench", "arguments, KIND (bake|fold|preview|render|tune|viewport) and PROJECT",
                                                            {{"viewpoints", true}, {"frames", true}, {"size", true}}, kHelp, PositionalCount{2, 2});
    if (!parsed) return 0;
    const Arguments& args = *parsed;
    if (args.positional().size() == 2 && args.positional()[0] == "fold") return runBenchFold(args.positional()[1]);
    if (args.positional().size() == 2 && args.positional()[0] == "preview") return runBenchPreview(args.positional()[1]);
    if (args.positional().size() == 2 && args.positional()[0] == "tune") return runBenchTune(args.positional()[1]);
    if (args.positional().size() == 2 && args.positional()[0] == "render") {
        const auto [w, h] = args.size("size").value_or(std::make_pair(1280, 720));
        const double frames = args.number("frames").value_or(30);
        if (frames < 1) throw UsageError("--frames must be at least 1");
        return runBenchRender(args.positional()[1], size_t(frames), w, h);
    }
    if (args.positional().size() == 2 && args.positional()[0] == "viewport") {
        const auto [w, h] = args.size("size").value_or(std::make_pair(1280, 720));
        const double frames = args.number("frames").value_or(12);
        if (frames < 1) throw UsageError("--frames must be at least 1");
        return runBenchViewport(args.positional()[1], size_t(frames), w, h);
    }
    if (args.positional().size() != 2 || args.positional()[0] != "bake") throw UsageError("usage: foldvr bench bake|fold|preview|render|tune|viewport PROJECT");
    const auto start = std::chrono::steady_clock::now();
    const Project project = loadProject(args.positional()[1]);
    ConsoleContext context;
    const ProjectGeometry geometry = loadProjectGeometry(project, context);
    const Scene& scene = geometry.scene;
    const NavMesh& navmesh = geometry.navmesh;
    const double loadSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    auto gl = createHeadlessContext();
    const SceneGpu gpu(scene);
    const SceneRenderer renderer;
    SceneViewSource source(gpu, renderer);
    FeatureBaker baker(scene, navmesh, project.bake, context);
    const size_t all = baker.viewpoints().size();
    size_t limit = all;
    if (auto n = args.number("viewpoints")) {
        if (*n < 1) throw UsageError("--viewpoints must be at least 1");
        limit = std::min(all, size_t(*n));
    }
    const auto bakeStart = std::chrono::steady_clock::now();
    for (size_t i = 0; i < limit; ++i) baker.step(source);
    baker.waitForPending();
    const double stepSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - bakeStart).count();
    if (baker.finished()) baker.finish();
    const BakeTimings& t = baker.timings();

    std::printf("bench bake: %s\n", project.file.c_str());
    std::printf("  OpenGL: %s\n", GlContext::describeCurrent().c_str());
    std::printf("  triangles %zu, atlas texels %zu (%d page(s) of %d^2, %zu charts), viewpoints %zu (baked %zu), views %zu at %d px\n",
                scene.triangleCount(), size_t(baker.atlas().usedTexels), baker.atlas().pageCount, baker.atlas().pageSize,
                size_t(baker.atlas().chartCount), all, limit, limit * 6, project.bake.viewResolution);
    const double perViewpoint = stepSeconds / double(limit);
    const struct { const char* name; double seconds; } stages[] = {
        {"load scene + navmesh", loadSeconds}, {"atlas", t.atlas}, {"geometric detail", t.detail},
        {"render", t.render}, {"salience", t.salience}, {"edges/lines/corners", t.edgesLinesCorners},
        {"projection", t.projection}, {"blur", t.blur}};
    double total = 0;
    for (const auto& s : stages) total += s.seconds;
    for (const auto& s : stages) std::printf("  %-22s %8.2f s  %5.1f %%\n", s.name, s.seconds, total > 0 ? 100.0 * s.seconds / total : 0.0);
    // Salience and edges/lines/corners run on several threads: their seconds are summed over threads.
    const double wall = loadSeconds + t.atlas + t.detail + stepSeconds + t.blur;
    std::printf("  %-22s %8.2f s  (salience and edges/lines/corners summed over threads)\n", "stages summed", total);
    std::printf("  %-22s %8.2f s\n", "wall time", wall);
    std::printf("  per viewpoint          %8.1f ms (%.1f ms per view)\n", perViewpoint * 1000.0, perViewpoint * 1000.0 / 6.0);
    if (limit < all)
        std::printf("  extrapolated wall time for all %zu viewpoints: %.1f s\n", all, wall - stepSeconds + perViewpoint * double(all));
    std::printf("  peak resident memory   %8.1f MB\n", peakResidentMegabytes());
    return 0;
}

}  // namespace foldvr::cli
