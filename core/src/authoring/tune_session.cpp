// The tune loop (tune_session.h).
#include "foldvr/core/authoring/tune_session.h"

#include <chrono>

#include <nlohmann/json.hpp>

#include "foldvr/core/features/feature_map_io.h"
#include "foldvr/core/features/feature_terms.h"
#include "foldvr/core/fold/sensitivity.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/scene/gltf_loader.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

using nlohmann::json;

// The bake settings f is combined with (feature_terms.h): the rest fix the layers and the viewpoints.
constexpr const char* kCombinationKeys[] = {"salience_weight", "salience_offset", "edge_weight", "line_weight", "corner_weight", "detail_weight", "blur_sigma"};

json withoutKeys(json j, std::initializer_list<const char*> keys) {
    for (const char* key : keys) j.erase(key);
    return j;
}

json bakeLayers(const json& project) {
    json bake = project["bake"];
    for (const char* key : kCombinationKeys) bake.erase(key);
    return bake;
}

}  // namespace

struct TuneSession::Loaded {
    Scene scene;
    NavMesh navmesh;
    std::unique_ptr<FeatureBaker> baker;  // the atlas, g and the kept terms
    std::unique_ptr<SceneRayCaster> caster;
};

TuneSession::TuneSession(const Project& project, Context& context) : project_(project) {
    const DerivedResults results(project);
    const std::string termsPath = results.pathOf("feature_terms.bin");
    FeatureTerms terms = loadFeatureTerms(termsPath);
    if (terms.layerFingerprint != layerFingerprint(project))
        throw InputError(termsPath, "made from another scene or other layer settings: run foldvr bake " + project.file);
    GltfLoadOptions geometryOnly;
    geometryOnly.loadImages = false;  // the bake's terms and the ray caster need the triangles only
    loaded_ = std::make_unique<Loaded>(Loaded{loadGltf(project.scenePath(), context, geometryOnly), NavMesh::load(project.navmeshPath()), {}, {}});
    loaded_->baker = std::make_unique<FeatureBaker>(loaded_->scene, loaded_->navmesh, project.bake, context, &terms);
    if (!loaded_->baker->finished())
        throw InputError(termsPath, "holds other viewpoints than the navigation mesh's: run foldvr bake " + project.file);
    map_ = loaded_->baker->combine(loaded_->baker->terms(), project.bake);
    // The session's ray caster casts the first S_i too, so that the scene's BVH is built once.
    loaded_->caster = std::make_unique<SceneRayCaster>(loaded_->scene);
    SensitivityOptions options;
    options.resolution = project.fold.sensitivityResolution;
    const std::vector<double> sensitivity =
        computeSensitivity(*loaded_->caster, loaded_->baker->atlas(), map_.f,
                           sensitivityEyes(buildMassSpringSystem(loaded_->navmesh), loaded_->navmesh, project), options, context);
    result_ = runFoldStage(project, loaded_->scene, loaded_->navmesh, loaded_->baker->atlas(), map_, /*featureGuidance=*/true, context,
                           projectFoldMethod(project.fold), &sensitivity);
}

TuneSession::~TuneSession() = default;

TuneSession::Update TuneSession::retune(const Project& edited, Context& context) {
    const auto start = Clock::now();
    const json before = json::parse(projectToJson(project_)), after = json::parse(projectToJson(edited));
    if (edited.scenePath() != project_.scenePath() || edited.navmeshPath() != project_.navmeshPath() ||
        bakeLayers(before) != bakeLayers(after))
        throw InputError(edited.file, "the scene, the navigation mesh or a layer setting changed: bake again (foldvr bake)");
    Update u;
    u.recombined = before["bake"] != after["bake"];
    const bool foldChanged = before["fold"] != after["fold"];
    const bool onlyExponent = foldChanged && withoutKeys(before["fold"], {"sensitivity_exponent"}) == withoutKeys(after["fold"], {"sensitivity_exponent"});
    const bool roomChanged = before["physical_space"] != after["physical_space"];
    u.guided = u.recombined || foldChanged || roomChanged;
    u.unguided = (foldChanged && !onlyExponent) || roomChanged;

    FeatureMap map = map_;
    std::vector<double> sensitivity = result_.sensitivity;
    if (u.recombined) {
        const auto t = Clock::now();
        map = loaded_->baker->combine(loaded_->baker->terms(), edited.bake);
        u.combineSeconds = secondsSince(t);
    }
    // S_i reads f and is cast at the sensitivity resolution: again when either changed.
    u.sensitivity = u.recombined || edited.fold.sensitivityResolution != project_.fold.sensitivityResolution;
    if (u.sensitivity) {
        const auto t = Clock::now();
        SensitivityOptions options;
        options.resolution = edited.fold.sensitivityResolution;
        sensitivity = computeSensitivity(*loaded_->caster, loaded_->baker->atlas(), map.f,
                                         sensitivityEyes(result_.system, loaded_->navmesh, edited), options, context);
        u.sensitivitySeconds = secondsSince(t);
    }
    const auto t = Clock::now();
    FoldStageResult result = refoldStage(edited, loaded_->navmesh, result_, std::move(sensitivity), u.guided, u.unguided, context);
    if (u.sensitivity) result.sensitivitySeconds = u.sensitivitySeconds;
    u.foldSeconds = secondsSince(t);
    // Nothing above changed the session: a cancel anywhere leaves it as it was.
    project_ = edited;
    map_ = std::move(map);
    result_ = std::move(result);
    u.totalSeconds = secondsSince(start);
    return u;
}

void TuneSession::restore(Snapshot snapshot) {
    project_ = std::move(snapshot.project);
    map_ = std::move(snapshot.map);
    result_ = std::move(snapshot.result);
}

void TuneSession::save() const {
    const DerivedResults results(project_);
    results.ensureFolder();
    saveFeatureMap(results.pathOf("feature_map.bin"), loaded_->baker->atlas(), map_);
    results.markFresh(Stage::Bake);
    if (result_.chosen().report.fitted) {
        saveFoldResult(results.folder(), loaded_->navmesh, result_);
        results.markFresh(Stage::Fold);
    }
}

}  // namespace foldvr
