// Export and play (issue 8): a package plays the walkthrough of the project it came from, maps its vertices as the
// project does, refuses a stale project, a scene it was not made for and a damaged file, and the C example runs
// on it with the runtime alone.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/cli_support.h"
#include "cli/corridor_project.h"
#include "foldvr/atlas.h"
#include "foldvr/context.h"
#include "foldvr/derived_results.h"
#include "foldvr/feature_map_io.h"
#include "foldvr/fold_stage.h"
#include "foldvr/gltf_loader.h"
#include "foldvr/image.h"
#include "foldvr/loaded_package.h"
#include "foldvr/navmesh.h"
#include "foldvr/project.h"
#include "foldvr/redirection.h"
#include "foldvr/redirection_inputs.h"

namespace fs = std::filesystem;
using foldvr::test::corridorProject;
using foldvr::test::runFoldvr;

namespace foldvr {
namespace {

// The redirected scene as `foldvr walk` builds it from the project's derived results.
RedirectedScene projectRedirectedScene(const std::string& projectPath, Context& context) {
    const Project project = loadProject(projectPath);
    const RedirectionInputs in = loadRedirectionInputs(project, context);
    return buildRedirectedScene(in.scene, *in.navmesh, *in.map, in.atlas, in.featureMap.map, project.render, context);
}

double maxChannelDifference(const ImageRGBA8& a, const ImageRGBA8& b) {
    if (a.width != b.width || a.height != b.height) return 1e9;
    int worst = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i) worst = std::max(worst, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
    return worst;
}

TEST(CliPackage, ExportThenPlayReproducesTheWalkAndItsMappedVertices) {
    const fs::path dir = test::scratchDir();
    const std::string project = corridorProject(dir, "4x4");
    ASSERT_EQ(runFoldvr("bake " + project).exitCode, 0);
    ASSERT_EQ(runFoldvr("fold " + project).exitCode, 0);
    auto r = runFoldvr("walk " + project + " --out " + (dir / "walk").string() + " --frames 3 --size 64x48");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string package = (dir / "corridor.fvrpkg").string();
    r = runFoldvr("export " + project + " --out " + package);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("exported"), std::string::npos) << r.output;

    // The package alone (and the scene's geometry) plays the same walkthrough.
    r = runFoldvr("play " + package + " --scene " + test::sample("scene.gltf") + " --out " + (dir / "play").string() +
                  " --frames 3 --size 64x48");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(test::readFile(dir / "play" / "walk.csv"), test::readFile(dir / "walk" / "walk.csv"));
    for (const char* frame : {"frame_0000.png", "frame_0001.png", "frame_0002.png"})
        EXPECT_LE(maxChannelDifference(readPng((dir / "play" / frame).string()), readPng((dir / "walk" / frame).string())), 2) << frame;

    // Mapped vertices: the package's redirected scene, and the runtime's per-vertex preparation, match the project's.
    RecordingContext context;
    const RedirectedScene fromProject = projectRedirectedScene(project, context);
    const LoadedPackage loaded = LoadedPackage::open(package);
    const Scene scene = loadGltf(test::sample("scene.gltf"), context);
    const RedirectedScene fromPackage =
        buildRedirectedScene(scene, loaded.mesh(), loaded.map(), loaded.package().featureBuffer, loaded.render(), context);
    ASSERT_EQ(fromPackage.vertices.size(), fromProject.vertices.size());
    ASSERT_GT(fromProject.vertices.size(), 1000u);
    double worst = 0.0;
    for (size_t i = 0; i < fromProject.vertices.size(); ++i) {
        const RedirectedVertex &a = fromProject.vertices[i], &b = fromPackage.vertices[i];
        worst = std::max({worst, double(glm::length(a.mapped - b.mapped)), double(glm::length(a.localMaxMapped - b.localMaxMapped)),
                          double(glm::length(a.jacobian - b.jacobian))});
    }
    EXPECT_LE(worst, 1e-5);
    double worstPrepared = 0.0;
    for (const RedirectedBatch& batch : fromProject.batches)
        for (std::uint32_t i = batch.firstVertex; i < batch.firstVertex + batch.vertexCount; i += 7) {
            const RedirectedVertex& a = fromProject.vertices[i];
            const RedirectedVertex b = loaded.prepareVertex(a.position, a.uv, batch.homeQuad);
            worstPrepared = std::max({worstPrepared, double(glm::length(a.mapped - b.mapped)),
                                      double(glm::length(a.localMaxMapped - b.localMaxMapped)), double(glm::length(a.jacobian - b.jacobian))});
        }
    EXPECT_LE(worstPrepared, 1e-5);

    // The manifest names the format, the units and every input's fingerprint.
    const nlohmann::json manifest = nlohmann::json::parse(loaded.package().manifest);
    EXPECT_EQ(manifest["format_version"], kPackageFormatVersion);
    EXPECT_EQ(manifest["units"], "metres");
    EXPECT_EQ(manifest["inputs"]["scene"]["fingerprint"], sceneFingerprint(test::sample("scene.gltf")));
    EXPECT_EQ(manifest["parameters"]["render"]["s_max"], loadProject(project).render.sMax);

    // The C example plays it with the runtime library alone.
    r = test::runCommand(std::string(FOLDVR_MINIMAL_PLAYER) + " " + package);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("frame 9: physical"), std::string::npos) << r.output;
    const auto symbols = test::runCommand("nm -C " + std::string(FOLDVR_MINIMAL_PLAYER));
    ASSERT_EQ(symbols.exitCode, 0) << "nm is part of binutils";
    for (const char* library : {"OpenMesh::", "CGAL::", "cv::", "ImGui", "tinygltf::", "nlohmann::"})
        EXPECT_EQ(symbols.output.find(library), std::string::npos) << library << " is linked into the C example";

    // A scene it was not exported from, and damaged packages, are refused with a message; nothing crashes.
    r = runFoldvr("play " + package + " --scene " + test::dataPath("gltf/two_cubes_and_triangle.gltf").string() + " --out " +
                  (dir / "other").string());
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("is not the scene " + package + " was exported from"), std::string::npos) << r.output;
    const std::string bytes = test::readFile(package);
    test::writeFile(dir / "cut.fvrpkg", bytes.substr(0, bytes.size() - 1000));
    r = runFoldvr("play " + (dir / "cut.fvrpkg").string() + " --scene " + test::sample("scene.gltf") + " --out " + (dir / "cut").string());
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("cut.fvrpkg"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;
    std::string flipped = bytes;
    flipped[bytes.size() / 2] = char(flipped[bytes.size() / 2] ^ 1);
    test::writeFile(dir / "flipped.fvrpkg", flipped);
    r = runFoldvr("play " + (dir / "flipped.fvrpkg").string() + " --scene " + test::sample("scene.gltf") + " --out " + (dir / "f").string());
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("checksum does not match"), std::string::npos) << r.output;
}

TEST(CliPackage, ExportRefusesStaleResultsAndUpdatesThemOnRequest) {
    const fs::path dir = test::scratchDir();
    const std::string project = corridorProject(dir, "4x4");
    const std::string package = (dir / "p.fvrpkg").string();
    auto r = runFoldvr("export " + project + " --out " + package);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("run foldvr bake"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(package));
    ASSERT_EQ(runFoldvr("bake " + project).exitCode, 0);
    r = runFoldvr("export " + project + " --out " + package);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("run foldvr fold"), std::string::npos) << r.output;
    r = runFoldvr("export " + project + " --update --out " + package);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(package));
    // A changed fold parameter makes the folding stale again: refused, the package on disk stays as it was.
    nlohmann::json j = nlohmann::json::parse(test::readFile(project));
    j["fold"]["boundary_gain"] = j["fold"]["boundary_gain"].get<double>() + 1.0;
    test::writeFile(project, j.dump(2));
    const std::string before = test::readFile(package);
    r = runFoldvr("export " + project + " --out " + package);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("stale folding"), std::string::npos) << r.output;
    EXPECT_EQ(test::readFile(package), before);
}

}  // namespace
}  // namespace foldvr
