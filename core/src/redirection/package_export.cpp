#include "foldvr/core/redirection/package_export.h"

#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

#include "foldvr/core/project/atomic_file.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/redirection/home_candidates.h"
#include "foldvr/core/redirection/redirection.h"
#include "foldvr/core/redirection/redirection_inputs.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {

Package buildPackage(const Project& project, Context& context) {
    const RedirectionInputs in = loadRedirectionInputs(project, context);
    const Scene& scene = in.scene;
    const DerivedResults results(project);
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
    p.mesh = in.navmesh->quadMesh();
    p.foldedVertices = in.folding.vertices;
    p.foldedMidpoints = in.folding.masses;
    p.featureBuffer = buildFeatureBuffer(scene, *in.navmesh, in.atlas, in.featureMap.map, project.render, context);
    p.atlasPageSize = in.atlas.pageSize;
    p.atlasPageCount = in.atlas.pageCount;
    p.atlasTexelsPerMetre = in.atlas.texelsPerMetre;
    p.atlasF = in.featureMap.map.f;
    p.cornerAtlasUv = in.atlas.cornerUv;
    // A triangle's home: the quad nearest to its centroid, as the redirected scene's first copy of it; with homes
    // per frame, also its nearby homes that place it elsewhere, found per cell as the redirected scene's pieces get
    // theirs.
    std::vector<glm::dvec2> centroids(scene.triangleCount(), glm::dvec2(0.0));
    for (size_t t = 0; t < scene.triangleCount(); ++t)
        for (int k = 0; k < 3; ++k) {
            const glm::vec3& v = scene.vertices[scene.indices[3 * t + size_t(k)]].position;
            centroids[t] += glm::dvec2(v.x, v.z) / 3.0;
        }
    const QuadMesh& quads = in.navmesh->quadMesh();
    const double homeRadius = homeSearchRadius(quads, project.render);
    const NearbyHomeCells near = homeRadius <= 0.0 ? NearbyHomeCells{}
                                                   : NearbyHomeCells(*in.map, centroids, homeRadius, 0.5 * maxTessellationEdge(quads),
                                                                     [](size_t n, const std::function<void(size_t)>& fn) {
                                                                         for (size_t k = 0; k < n; ++k) fn(k);
                                                                     });
    p.triangleHome.resize(scene.triangleCount());
    for (size_t t = 0; t < scene.triangleCount(); ++t) {
        if ((t & 0xFFFF) == 0) context.throwIfCancelled();
        const glm::dvec2 c = centroids[t];
        p.triangleHome[t] = in.map->nearestQuad(c);
        if (homeRadius <= 0.0) continue;
        std::vector<int> homes{p.triangleHome[t]};
        addHomesThatPlaceElsewhere(*in.map, c, near.at(c), homes);
        if (homes.size() < 2) continue;
        HomeChoices& choices = p.homeChoices;
        for (const int h : homes) {
            choices.copy.push_back(std::uint32_t(t));
            choices.home.push_back(h);
            choices.offMesh.push_back(float(in.map->distanceTo(h, c)));
        }
        choices.start.push_back(std::uint32_t(choices.copy.size()));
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

size_t exportPackage(const Project& project, const ExportOptions& options, Context& context) {
    const std::string bytes = encodePackage(buildPackage(project, context));
    writeFileAtomically(options.path, bytes);
    return bytes.size();
}

}  // namespace foldvr
