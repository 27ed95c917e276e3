#include "foldvr/core/evaluation/evaluation.h"

#include <filesystem>
#include <future>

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

RunMetrics evaluateRun(const Project& project, const Scene& scene, const NavMesh& navmesh, const Atlas& atlas,
                       const FeatureMap& featureMap, const MassSpringSystem& system, const std::vector<double>& sensitivity,
                       const Folding& run, const EvaluationOptions& options, Context& context) {
    if (options.viewFrames < 1 || options.viewFrames > 100000) throw InputError("evaluation options", "view frames must be 1 to 100000");
    RunMetrics m;
    m.path = measurePathDistortion(system, run.pairAngleChange, run.springLengthRatio, sensitivity, project.evaluation,
                                   run.flippedQuads, run.degenerateQuads);
    m.deltaN = navMeshDistortion(navmesh, run.vertices);
    m.overlaps = measureFoldOverlaps(navmesh, run.vertices, project.render.geodesicRadius);
    context.progress("evaluate", 1, 4);
    const BezierMap map(navmesh.quadMesh(), run.vertices, run.masses);
    const std::vector<glm::dvec2> middle = middleWalk(navmesh);
    m.middleWalk = measureWalkGain(map, middle, project.evaluation);
    m.rigidViewMotion = rigidViewMotion(navmesh, map, walkPath(navmesh, map, middle, project.walk.speed, project.walk.frameRate));
    m.coverWalk = measureWalkGain(map, coveringPath(navmesh), project.evaluation);
    // delta_g and the redirected scene read the same map and nothing of each other, so delta_g is measured on a
    // second thread while the scene is built: most of both is serial, and the machines this runs on have two cores
    // or more (docs/evaluation.md "Several starts"). The map's shared searches are thread-safe (MeshSearchCache).
    std::future<SceneDistortion> deltaG = std::async(std::launch::async, [&] {
        return measureSceneDistortion(scene, bezierTriangleMap(map, options.blends.get()), atlas, featureMap.f,
                                      maxTessellationEdge(navmesh.quadMesh()));
    });
    context.throwIfCancelled();
    context.progress("evaluate", 2, 4);
    RedirectedScene redirected = buildRedirectedScene(scene, navmesh, map, atlas, featureMap, project.render, context, options.blends.get());
    m.deltaG = deltaG.get();
    context.progress("evaluate", 3, 4);
    m.frames = sampleFrames(walkPath(navmesh, map, coveringPath(navmesh), project.walk.speed, project.walk.frameRate),
                            options.viewFrames);
    const ViewDistortionMeter meter(scene, atlas, featureMap.f, navmesh, redirected, project.render,
                                    navmesh.floorHeight() + project.bake.eyeHeight, options.view);
    m.deltaV = meter.measure(m.frames);
    if (options.scoreVisitor) {
        context.throwIfCancelled();
        VisitorScores scores = options.scoreVisitor(run, std::move(redirected), m.frames);  // the meter is done with it
        m.visitor = std::move(scores.rendering);
        m.visitorPaperRendering = std::move(scores.paperRendering);
        m.visitorMappedRendering = std::move(scores.mappedRendering);
    }
    context.progress("evaluate", 4, 4);
    return m;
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
    r.withGuidance = evaluateRun(project, scene, navmesh, atlas, featureMap, system, foldings.sensitivity, foldings.withGuidance, options, context);
    r.withoutGuidance = evaluateRun(project, scene, navmesh, atlas, featureMap, system, foldings.sensitivity, foldings.withoutGuidance, options, context);
    return r;
}

}  // namespace foldvr
