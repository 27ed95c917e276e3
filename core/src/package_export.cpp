#include "foldvr/package_export.h"

#include <nlohmann/json.hpp>

#include "foldvr/atlas.h"
#include "foldvr/atomic_file.h"
#include "foldvr/bezier_map.h"
#include "foldvr/context.h"
#include "foldvr/derived_results.h"
#include "foldvr/errors.h"
#include "foldvr/feature_map_io.h"
#include "foldvr/fold_stage.h"
#include "foldvr/gltf_loader.h"
#include "foldvr/navmesh.h"
#include "foldvr/project.h"
#include "foldvr/redirection.h"
#include "foldvr/scene.h"

namespace foldvr {

Package buildPackage(const Project& project, Context& context) {
    const DerivedResults results(project);
    if (results.status(Stage::Bake) != ResultStatus::Fresh)
        throw InputError(results.pathOf("feature_map.bin"), std::string(toString(results.status(Stage::Bake))) +
                                                                " feature map: run foldvr bake " + project.file + " (or export --update)");
    if (results.status(Stage::Fold) != ResultStatus::Fresh)
        throw InputError(results.pathOf("fold.json"), std::string(toString(results.status(Stage::Fold))) +
                                                          " folding: run foldvr fold " + project.file + " (or export --update)");
    const Scene scene = loadGltf(project.scenePath(), context);
    const NavMesh navmesh = NavMesh::load(project.navmeshPath());
    const StoredFolding folding = loadFolding(results.folder(), navmesh);
    const BezierMap map(navmesh.quadMesh(), folding.vertices, folding.masses);
    AtlasOptions atlasOptions;
    atlasOptions.texelsPerMetre = project.bake.atlasTexelsPerMetre;
    const Atlas atlas = buildAtlas(scene, atlasOptions, context);
    const FeatureMapFile featureMap = loadFeatureMap(results.pathOf("feature_map.bin"));
    if (!matchesAtlas(featureMap, atlas))
        throw InputError(results.pathOf("feature_map.bin"), "does not match the scene's atlas: run foldvr bake --force " + project.file);

    Package p;
    p.info.render = project.render;
    p.info.space = project.space.corners();
    p.info.eyeHeight = project.bake.eyeHeight;
    p.info.walkSpeed = project.walk.speed;
    p.info.walkFrameRate = project.walk.frameRate;
    p.info.sceneFingerprint = sceneFingerprint(project.scenePath());
    p.info.navmeshFingerprint = fileFingerprint(project.navmeshPath());
    p.info.bakeFingerprint = results.storedFingerprint(Stage::Bake);
    p.info.foldFingerprint = results.storedFingerprint(Stage::Fold);
    p.mesh = navmesh.quadMesh();
    p.foldedVertices = folding.vertices;
    p.foldedMidpoints = folding.masses;
    p.featureBuffer = buildFeatureBuffer(scene, navmesh, map, atlas, featureMap.map, project.render, context);
    p.atlasPageSize = atlas.pageSize;
    p.atlasPageCount = atlas.pageCount;
    p.atlasTexelsPerMetre = atlas.texelsPerMetre;
    p.atlasF = featureMap.map.f;
    p.cornerAtlasUv = atlas.cornerUv;
    // A triangle's home: the quad nearest to its centroid, as the redirected scene's first copy of it.
    p.triangleHome.resize(scene.triangleCount());
    for (size_t t = 0; t < scene.triangleCount(); ++t) {
        glm::dvec2 c(0.0);
        for (int k = 0; k < 3; ++k) {
            const glm::vec3& v = scene.vertices[scene.indices[3 * t + size_t(k)]].position;
            c += glm::dvec2(v.x, v.z) / 3.0;
        }
        p.triangleHome[t] = map.nearestQuad(c);
    }
    p.manifest = packageManifest(project, p);
    return p;
}

std::string packageManifest(const Project& project, const Package& p) {
    using nlohmann::ordered_json;
    const ordered_json projectJson = ordered_json::parse(projectToJson(project));
    ordered_json m;
    m["format"] = "foldvr-package";
    m["format_version"] = kPackageFormatVersion;
    m["units"] = "metres";
    m["axes"] = "right-handed, +Y up; top view (x, z); yaw 0 looks along -Z, counter-clockwise from above";
    ordered_json space = projectJson.value("physical_space", ordered_json::object());
    ordered_json corners = ordered_json::array();
    for (const glm::dvec2& c : p.info.space) corners.push_back({c.x, c.y});
    space["corners"] = corners;
    m["physical_space"] = space;
    ordered_json parameters;
    for (const char* group : {"bake", "fold", "render", "walk", "evaluation"})
        if (projectJson.contains(group)) parameters[group] = projectJson[group];
    m["parameters"] = parameters;
    m["inputs"] = {{"scene", {{"path", project.scene}, {"fingerprint", p.info.sceneFingerprint}}},
                   {"navmesh", {{"path", project.navmesh}, {"fingerprint", p.info.navmeshFingerprint}}},
                   {"bake", {{"fingerprint", p.info.bakeFingerprint}}},
                   {"fold", {{"fingerprint", p.info.foldFingerprint}}}};
    m["contents"] = {{"navmesh", {{"vertices", p.mesh.vertexCount()}, {"quads", p.mesh.quadCount()}, {"interior_edges", p.mesh.interiorEdges().size()},
                                  {"floor_height", p.mesh.floorHeight()}}},
                     {"feature_buffer", {{"width", p.featureBuffer.width}, {"height", p.featureBuffer.height},
                                        {"texel_size", p.featureBuffer.texelSize},
                                        {"origin", {p.featureBuffer.origin.x, p.featureBuffer.origin.y}}}},
                     {"atlas", {{"pages", p.atlasPageCount}, {"page_size", p.atlasPageSize}, {"texels_per_metre", p.atlasTexelsPerMetre}}},
                     {"scene_triangles", p.triangleHome.size()}};
    return m.dump(2) + "\n";
}

size_t exportPackage(const Project& project, const std::string& path, Context& context) {
    const std::string bytes = encodePackage(buildPackage(project, context));
    writeFileAtomically(path, bytes);
    return bytes.size();
}

}  // namespace foldvr
