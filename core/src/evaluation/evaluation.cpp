#include "foldvr/core/evaluation/evaluation.h"

#include <filesystem>
#include <future>
#include <optional>

#include "foldvr/core/features/feature_bake.h"
#include "foldvr/core/fold/mass_spring.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/redirection/mesh_search_cache.h"
#include "foldvr/core/redirection/redirection.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {

std::vector<WalkFrame> sampleFrames(const std::vector<WalkFrame>& frames, size_t count) {
    if (frames.size() <= count) return frames;
    std::vector<WalkFrame> out;
    for (size_t k = 0; k < count; ++k) out.push_back(frames[count == 1 ? 0 : k * (frames.size() - 1) / (count - 1)]);
    return out;
}

namespace {

// A run measured up to the visitor's scores, which need GL on the caller's thread: every other figure, and the
// redirected scene the scores read.
struct PreparedRun {
    RunMetrics metrics;
    RedirectedScene redirected;
};

PreparedRun prepareRun(const Project& project, const Scene& scene, const NavMesh& navmesh, const Atlas& atlas,
                       const FeatureMap& featureMap, const MassSpringSystem& system, const std::vector<double>& sensitivity,
                       const Folding& run, const EvaluationOptions& options, Context& context) {
    if (options.viewFrames < 1 || options.viewFrames > 100000) throw InputError("evaluation options", "view frames must be 1 to 100000");
    PreparedRun prepared;
    RunMetrics& m = prepared.metrics;
    m.path = measurePathDistortion(system, run.pairAngleChange, run.springLengthRatio, sensitivity, project.evaluation,
                                   run.flippedQuads, run.degenerateQuads);
    m.deltaN = navMeshDistortion(navmesh, run.vertices);
    m.overlaps = measureFoldOverlaps(navmesh, run.vertices, project.render.geodesicRadius);
    context.progress("evaluate", 1, 4);
    const BezierMap map(navmesh.quadMesh(), run.vertices, run.masses);
    const std::vector<glm::dvec2> middle = middleWalk(navmesh);
    m.middleWalk = measureWalkGain(map, middle, project.evaluation);
    m.rigidViewMotion = rigidViewMotion(navmesh, map, walkPath(navmesh, map, middle, project.walk.speed, project.walk.frameRate));
    m.steeredWalk = steeredRigidViewWalk(navmesh, map, middle, project.walk, project.evaluation);
    m.coverWalk = measureWalkGain(map, coveringPath(navmesh), project.evaluation);
    // delta_g and the redirected scene read the same map and nothing of each other, so delta_g is measured on a
    // second thread while the scene is built: most of both is serial, and the machines this runs on have two cores
    // or more (docs/evaluation.md "Evaluate on two cores"). The map's shared searches are thread-safe (MeshSearchCache).
    std::future<SceneDistortion> deltaG = std::async(std::launch::async, [&] {
        return measureSceneDistortion(scene, bezierTriangleMap(map, options.blends.get()), atlas, featureMap.f,
                                      maxTessellationEdge(navmesh.quadMesh()));
    });
    context.throwIfCancelled();
    context.progress("evaluate", 2, 4);
    prepared.redirected = buildRedirectedScene(scene, navmesh, map, atlas, featureMap, project.render, context, options.blends.get());
    m.deltaG = deltaG.get();
    context.progress("evaluate", 3, 4);
    m.frames = sampleFrames(walkPath(navmesh, map, coveringPath(navmesh), project.walk.speed, project.walk.frameRate),
                            options.viewFrames);
    const ViewDistortionMeter meter(scene, atlas, featureMap.f, navmesh, prepared.redirected, project.render,
                                    navmesh.floorHeight() + project.bake.eyeHeight, options.view);
    m.deltaV = meter.measure(m.frames);
    return prepared;
}

RunMetrics finishRun(PreparedRun&& prepared, const Folding& run, const EvaluationOptions& options, Context& context) {
    RunMetrics m = std::move(prepared.metrics);
    if (options.scoreVisitor) {
        context.throwIfCancelled();
        VisitorScores scores = options.scoreVisitor(run, std::move(prepared.redirected), m.frames);
        m.visitor = std::move(scores.rendering);
        m.visitorPaperRendering = std::move(scores.paperRendering);
        m.visitorMappedRendering = std::move(scores.mappedRendering);
    }
    context.progress("evaluate", 4, 4);
    return m;
}

}  // namespace

RunMetrics evaluateRun(const Project& project, const Scene& scene, const NavMesh& navmesh, const Atlas& atlas,
                       const FeatureMap& featureMap, const MassSpringSystem& system, const std::vector<double>& sensitivity,
                       const Folding& run, const EvaluationOptions& options, Context& context) {
    return finishRun(prepareRun(project, scene, navmesh, atlas, featureMap, system, sensitivity, run, options, context), run, options,
                     context);
}

std::vector<RunMetrics> evaluateRuns(const Project& project, const Scene& scene, const NavMesh& navmesh, const Atlas& atlas,
                                     const FeatureMap& featureMap, const MassSpringSystem& system, const std::vector<RunRequest>& runs,
                                     Context& context) {
    const auto prepare = [&](size_t i, Context& c) {
        return prepareRun(project, scene, navmesh, atlas, featureMap, system, *runs[i].sensitivity, *runs[i].run, *runs[i].options, c);
    };
    std::vector<RunMetrics> out;
    out.reserve(runs.size());
    std::optional<PreparedRun> current;
    if (!runs.empty()) current = prepare(0, context);
    for (size_t i = 0; i < runs.size(); ++i) {
        // The next run's figures on a second thread (its messages to the caller's context, its progress not shown)
        // while this one's visitor scores are drawn here. A failure of either ends both: the next run is cancelled
        // and joined before this one's error leaves.
        ChildContext child(context);
        std::future<PreparedRun> next;
        if (i + 1 < runs.size()) next = std::async(std::launch::async, [&, i] { return prepare(i + 1, child); });
        try {
            out.push_back(finishRun(std::move(*current), *runs[i].run, *runs[i].options, context));
        } catch (...) {
            child.requestCancel();
            if (next.valid()) next.wait();
            throw;
        }
        if (next.valid()) current = next.get();
    }
    return out;
}

EvaluationResult evaluateFoldings(const Project& project, const Scene& scene, const NavMesh& navmesh, const Atlas& atlas,
                                  const FeatureMap& featureMap, const EvaluationFoldings& foldings,
                                  const EvaluationOptions& given, Context& context) {
    EvaluationOptions options = given;
    if (!options.blends) options.blends = std::make_shared<MeshSearchCache>();  // both runs fold one M
    const MassSpringSystem system = buildMassSpringSystem(navmesh);
    EvaluationResult r;
    r.name = project.file.empty() ? "project" : std::filesystem::path(project.file).stem().string();
    r.triangles = scene.triangleCount();
    r.quads = navmesh.faceCount();
    r.masses = system.massCount();
    r.springPairs = system.pairs.size();
    r.options = given;  // the caller's (a cache of its own stays with it)
    std::vector<RunMetrics> metrics = evaluateRuns(project, scene, navmesh, atlas, featureMap, system,
                                                   {{&foldings.withGuidance, &foldings.sensitivity, &options},
                                                    {&foldings.withoutGuidance, &foldings.sensitivity, &options}},
                                                   context);
    r.withGuidance = std::move(metrics[0]);
    r.withoutGuidance = std::move(metrics[1]);
    return r;
}

}  // namespace foldvr
